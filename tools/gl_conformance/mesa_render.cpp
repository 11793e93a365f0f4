// SPDX-License-Identifier: MIT
// tools/gl_conformance/mesa_render.cpp — see mesa_render.hpp.
#include "mesa_render.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "host_math.hpp"

namespace fixshade::gl {

using fixshade::host::LightD;
using fixshade::host::LightKind;
using fixshade::host::M4;
using fixshade::host::MeshD;
using fixshade::host::SceneD;
using fixshade::host::Shading;
using fixshade::host::V3;

MesaContext::~MesaContext() {
  if (ctx_ == nullptr) return;
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

uint16_t rgb565_of_rgb8(uint8_t r, uint8_t g, uint8_t b) {
  // round(31·c/255) = floor((62·c + 255)/510), and likewise for 63.
  const unsigned r5 = (62u * r + 255u) / 510u, g6 = (126u * g + 255u) / 510u, b5 = (62u * b + 255u) / 510u;
  return static_cast<uint16_t>(r5 << 11 | g6 << 5 | b5);
}

bool MesaContext::open(int width, int height, MesaFormat format, std::string* error) {
  if (ctx_ != nullptr) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
    ctx_ = nullptr;
  }
  const bool rgb565 = format == MesaFormat::kRgb565;
  OSMesaContext c = OSMesaCreateContextExt(rgb565 ? OSMESA_RGB_565 : OSMESA_RGBA, 24, 0, 0, nullptr);
  if (c == nullptr) {
    *error =
        std::string("OSMesaCreateContextExt(") + (rgb565 ? "OSMESA_RGB_565" : "OSMESA_RGBA") + ", depth 24) failed";
    return false;
  }
  ctx_ = c;
  width_ = width;
  height_ = height;
  format_ = format;
  buffer_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * (rgb565 ? 2 : 4), 0);
  if (!OSMesaMakeCurrent(c, buffer_.data(), rgb565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE, width, height)) {
    *error = "OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" + std::to_string(height) + " buffer";
    return false;
  }
  return true;
}

std::string MesaContext::renderer() const {
  const auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

std::string gl_incompatibility(const SceneD& scene) {
  if (!scene.camera.orthographic)
    return "camera: perspective (GL interpolates colour perspective-correctly, fixshade screen-linearly; "
           "give ortho_half_width)";
  if (!scene.blinn) return "specular: \"phong\" (GL 1.x fixed function has only Blinn-Phong, (n.h)^s)";
  if (scene.shading == Shading::kPhong) return "shading: phong (GL 1.x fixed function lights per vertex only)";
  if (scene.dither) return "dither: true (GL's dither pattern is the implementation's own)";
  if (scene.lights.size() > 8) return "more than 8 lights (GL guarantees 8)";
  for (const MeshD& m : scene.meshes)
    if (m.material.shininess > 128)
      return "meshes '" + m.name + "': shininess " + std::to_string(m.material.shininess) + " > 128 (GL's limit)";
  return "";
}

namespace {

// GL wants column-major matrices; M4 is row-major.
void to_gl(const M4& m, GLdouble out[16]) {
  for (size_t r = 0; r < 4; ++r)
    for (size_t c = 0; c < 4; ++c) out[c * 4 + r] = m[r][c];
}

void colour4(V3 c, GLfloat out[4]) {
  out[0] = static_cast<GLfloat>(c.x);
  out[1] = static_cast<GLfloat>(c.y);
  out[2] = static_cast<GLfloat>(c.z);
  out[3] = 1.0f;
}

bool gl_ok(const char* where, std::string* error) {
  const GLenum e = glGetError();
  if (e == GL_NO_ERROR) return true;
  *error = std::string(where) + ": GL error 0x" + [e] {
    char b[16];
    std::snprintf(b, sizeof b, "%04x", static_cast<unsigned>(e));
    return std::string(b);
  }();
  return false;
}

void set_lights(const SceneD& s) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();  // the snapped lights are in eye space already
  GLfloat a[4];
  colour4(s.global_ambient, a);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  for (GLenum i = 0; i < 8; ++i) glDisable(GL_LIGHT0 + i);
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const LightD& L = s.lights[i];
    const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
    glEnable(id);
    GLfloat c[4];
    colour4(L.ambient, c);
    glLightfv(id, GL_AMBIENT, c);
    colour4(L.diffuse, c);
    glLightfv(id, GL_DIFFUSE, c);
    colour4(L.specular, c);
    glLightfv(id, GL_SPECULAR, c);
    GLfloat p[4];
    if (L.kind == LightKind::kDirectional) {
      p[0] = static_cast<GLfloat>(L.direction.x);
      p[1] = static_cast<GLfloat>(L.direction.y);
      p[2] = static_cast<GLfloat>(L.direction.z);
      p[3] = 0.0f;
    } else {
      p[0] = static_cast<GLfloat>(L.position.x);
      p[1] = static_cast<GLfloat>(L.position.y);
      p[2] = static_cast<GLfloat>(L.position.z);
      p[3] = 1.0f;
    }
    glLightfv(id, GL_POSITION, p);
    glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<GLfloat>(L.kc));
    glLightf(id, GL_LINEAR_ATTENUATION, static_cast<GLfloat>(L.kl));
    glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<GLfloat>(L.kq));
    if (L.kind == LightKind::kSpot) {
      const GLfloat d[3] = {static_cast<GLfloat>(L.spot_direction.x), static_cast<GLfloat>(L.spot_direction.y),
                            static_cast<GLfloat>(L.spot_direction.z)};
      glLightfv(id, GL_SPOT_DIRECTION, d);
      glLightf(id, GL_SPOT_CUTOFF, static_cast<GLfloat>(L.spot_cutoff_deg));
      glLightf(id, GL_SPOT_EXPONENT, static_cast<GLfloat>(L.spot_exponent));
    } else {
      glLightf(id, GL_SPOT_CUTOFF, 180.0f);
      glLightf(id, GL_SPOT_EXPONENT, 0.0f);
    }
  }
}

void set_material(const MeshD& m) {
  GLfloat c[4];
  colour4(m.material.ambient, c);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, c);
  colour4(m.material.diffuse, c);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c);
  colour4(m.material.specular, c);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c);
  colour4(m.material.emission, c);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, c);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<GLfloat>(m.material.shininess));
}

void set_projection(const SceneD& s) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double hw = s.camera.ortho_half_width;
  const double hh = hw * s.height / s.width;
  glOrtho(-hw, hw, -hh, hh, s.camera.near, s.camera.far);
}

void set_modelview(const M4& view, const MeshD& m) {
  GLdouble g[16];
  glMatrixMode(GL_MODELVIEW);
  to_gl(view, g);
  glLoadMatrixd(g);
  to_gl(m.model, g);
  glMultMatrixd(g);
}

V3 vertex(const MeshD& m, uint32_t k) {
  return m.positions[k];
}

void common_state(const SceneD& s) {
  glViewport(0, 0, s.width, s.height);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  if (s.cull_back)
    glEnable(GL_CULL_FACE);
  else
    glDisable(GL_CULL_FACE);
  glPointSize(1.0f);
  glDisable(GL_POINT_SMOOTH);
}

void clear(const SceneD& s) {
  const float r = static_cast<float>((s.clear_color >> 11) & 31u) / 31.0f;
  const float g = static_cast<float>((s.clear_color >> 5) & 63u) / 63.0f;
  const float b = static_cast<float>(s.clear_color & 31u) / 31.0f;
  glClearColor(r, g, b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// A colour as an integer code the buffer stores exactly: 24-bit 0xRRGGBB in RGBA8, the
// RGB565 word in RGB565.
void set_colour_code(MesaFormat f, uint32_t code) {
  if (f == MesaFormat::kRgba8) {
    glColor4ub(static_cast<GLubyte>(code >> 16), static_cast<GLubyte>(code >> 8), static_cast<GLubyte>(code), 255);
  } else {
    // k/31 as a float times 31 is within an ulp of k: the unorm conversion returns k.
    glColor4f(static_cast<GLfloat>((code >> 11) & 31u) / 31.0f, static_cast<GLfloat>((code >> 5) & 63u) / 63.0f,
              static_cast<GLfloat>(code & 31u) / 31.0f, 1.0f);
  }
}

// The colour buffer as codes (see set_colour_code), in GL's row order (bottom row first).
std::vector<uint32_t> read_codes(MesaFormat f, int w, int h) {
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  std::vector<uint32_t> codes(n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (f == MesaFormat::kRgba8) {
    std::vector<uint8_t> px(4 * n);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    for (size_t p = 0; p < n; ++p) codes[p] = uint32_t{px[4 * p]} << 16 | uint32_t{px[4 * p + 1]} << 8 | px[4 * p + 2];
  } else {
    std::vector<uint16_t> px(n);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px.data());
    for (size_t p = 0; p < n; ++p) codes[p] = px[p];
  }
  return codes;
}

// The same, top row first.
std::vector<uint32_t> read_codes_top_down(MesaFormat f, int w, int h) {
  const std::vector<uint32_t> c = read_codes(f, w, h);
  std::vector<uint32_t> flipped(c.size());
  const size_t row = static_cast<size_t>(w);
  for (int y = 0; y < h; ++y)
    std::copy_n(c.data() + static_cast<size_t>(h - 1 - y) * row, row, flipped.data() + static_cast<size_t>(y) * row);
  return flipped;
}

std::vector<uint32_t> read_depth(int w, int h) {
  std::vector<uint32_t> d(static_cast<size_t>(w) * static_cast<size_t>(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d.data());
  return d;
}

// Flat shading: per triangle, the colour (as a code, set_colour_code) Mesa lights at its
// centroid with its face normal (see mesa_render.hpp), indexed by the scene-wide triangle
// index. False with *error on a GL error.
bool flat_colours(MesaFormat f, const SceneD& s, const M4& view, std::vector<uint32_t>* out, std::string* error) {
  const size_t per_batch = static_cast<size_t>(s.width) * static_cast<size_t>(s.height);
  std::vector<uint32_t>& colours = *out;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  set_lights(s);
  // Flatten the triangle list once: (mesh, first index).
  std::vector<std::pair<size_t, size_t>> tris;
  for (size_t mi = 0; mi < s.meshes.size(); ++mi)
    for (size_t k = 0; k + 2 < s.meshes[mi].indices.size(); k += 3) tris.emplace_back(mi, k);
  colours.resize(tris.size());
  for (size_t first = 0; first < tris.size(); first += per_batch) {
    const size_t n = std::min(per_batch, tris.size() - first);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    size_t current_mesh = SIZE_MAX;
    for (size_t j = 0; j < n; ++j) {
      const auto [mi, k] = tris[first + j];
      const MeshD& m = s.meshes[mi];
      if (mi != current_mesh) {
        set_modelview(view, m);
        set_material(m);
        current_mesh = mi;
      }
      const V3 a = vertex(m, m.indices[k]), b = vertex(m, m.indices[k + 1]), c = vertex(m, m.indices[k + 2]);
      const V3 centre = (1.0 / 3.0) * (a + b + c);
      const V3 face = fixshade::host::cross(b - a, c - a);
      // Pixel j of the batch (GL rows from the bottom): the projection sends every eye
      // point to that pixel's centre.
      const int px = static_cast<int>(j % static_cast<size_t>(s.width));
      const int py = static_cast<int>(j / static_cast<size_t>(s.width));
      GLdouble p[16] = {};
      p[12] = (2.0 * (px + 0.5)) / s.width - 1.0;
      p[13] = (2.0 * (py + 0.5)) / s.height - 1.0;
      p[15] = 1.0;
      glMatrixMode(GL_PROJECTION);
      glLoadMatrixd(p);
      glBegin(GL_POINTS);
      glNormal3d(face.x, face.y, face.z);
      glVertex3d(centre.x, centre.y, centre.z);
      glEnd();
    }
    if (!gl_ok("flat lighting points", error)) return false;
    const std::vector<uint32_t> px = read_codes(f, s.width, s.height);
    std::copy_n(px.begin(), n, colours.begin() + static_cast<std::ptrdiff_t>(first));
  }
  return true;
}

// Draws every triangle of the scene. lit: GL lighting per vertex (Gouraud); otherwise each
// triangle gets colour_of(scene-wide index) as an unlit flat colour.
template <typename ColourOf>
void draw_triangles(MesaFormat f, const SceneD& s, const M4& view, bool lit, ColourOf colour_of) {
  glEnable(GL_DEPTH_TEST);
  set_projection(s);
  if (lit) {
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    set_lights(s);
  } else {
    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
  }
  uint32_t t = 0;
  for (const MeshD& m : s.meshes) {
    set_modelview(view, m);
    if (lit) set_material(m);
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k + 2 < m.indices.size(); k += 3, ++t) {
      if (!lit) set_colour_code(f, colour_of(t));
      for (size_t j = 0; j < 3; ++j) {
        const uint32_t i = m.indices[k + j];
        if (lit) glNormal3d(m.normals[i].x, m.normals[i].y, m.normals[i].z);
        const V3 p = vertex(m, i);
        glVertex3d(p.x, p.y, p.z);
      }
    }
    glEnd();
  }
}

}  // namespace

bool render_mesa(MesaContext& ctx, const SceneD& s, MesaFrame* out, std::string* error) {
  if (ctx.width() != s.width || ctx.height() != s.height) {
    *error = "the GL context is not the scene's size";
    return false;
  }
  const std::string why = gl_incompatibility(s);
  if (!why.empty()) {
    *error = s.source_path + ": not drawable by GL fixed function as fixshade draws it: " + why;
    return false;
  }
  M4 view;
  if (!fixshade::host::m4_look_at(s.camera.eye, s.camera.target, s.camera.up, &view)) {
    *error = s.source_path + ": degenerate camera";
    return false;
  }
  size_t triangles = 0;
  for (const MeshD& m : s.meshes) {
    triangles += m.indices.size() / 3;
    if (m.normals.size() != m.positions.size()) {
      *error = s.source_path + ": mesh '" + m.name + "' has no per-vertex normals";
      return false;
    }
  }
  const MesaFormat f = ctx.format();
  const size_t max_triangles = f == MesaFormat::kRgba8 ? (1u << 24) - 1 : (1u << 16) - 1;
  if (triangles > max_triangles) {
    *error =
        s.source_path + ": more triangles than the index pass can tell apart (" + std::to_string(max_triangles) + ")";
    return false;
  }
  common_state(s);
  while (glGetError() != GL_NO_ERROR) {
  }

  // The shaded frame.
  std::vector<uint32_t> flat;
  if (s.shading == Shading::kFlat) {
    if (!flat_colours(f, s, view, &flat, error)) return false;
  }
  clear(s);
  if (s.shading == Shading::kFlat)
    draw_triangles(f, s, view, false, [&](uint32_t t) { return flat[t]; });
  else
    draw_triangles(f, s, view, true, [](uint32_t) { return 0u; });
  if (!gl_ok("shaded pass", error)) return false;
  const std::vector<uint32_t> colour = read_codes_top_down(f, s.width, s.height);
  const std::vector<uint32_t> depth_shaded = read_depth(s.width, s.height);

  // The triangle-index pass: same geometry, same depth test.
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_triangles(f, s, view, false, [](uint32_t t) { return t + 1; });
  if (!gl_ok("triangle-index pass", error)) return false;
  const std::vector<uint32_t> ids = read_codes_top_down(f, s.width, s.height);
  const std::vector<uint32_t> depth_ids = read_depth(s.width, s.height);
  if (depth_ids != depth_shaded) {
    *error = s.source_path + ": Mesa's triangle-index pass kept other depths than its shaded pass";
    return false;
  }

  const size_t n = static_cast<size_t>(s.width) * static_cast<size_t>(s.height);
  out->width = s.width;
  out->height = s.height;
  out->rgb565.resize(n);
  out->rgb8.assign(f == MesaFormat::kRgba8 ? 3 * n : 0, 0);
  out->triangle.resize(n);
  for (size_t p = 0; p < n; ++p) {
    const uint32_t c = colour[p];
    if (f == MesaFormat::kRgba8) {
      const auto r = static_cast<uint8_t>(c >> 16), g = static_cast<uint8_t>(c >> 8), b = static_cast<uint8_t>(c);
      out->rgb8[3 * p] = r;
      out->rgb8[3 * p + 1] = g;
      out->rgb8[3 * p + 2] = b;
      out->rgb565[p] = rgb565_of_rgb8(r, g, b);
    } else {
      out->rgb565[p] = static_cast<uint16_t>(c);
    }
    const uint32_t id = ids[p];
    if (id > triangles) {
      *error = s.source_path + ": Mesa's triangle-index pass wrote an index beyond the scene's triangles";
      return false;
    }
    out->triangle[p] = id;
  }
  return true;
}

}  // namespace fixshade::gl
