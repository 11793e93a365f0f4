// SPDX-License-Identifier: MIT
// host_sim/reference.cpp — see reference.hpp.
#include "reference.hpp"

#include <algorithm>
#include <cmath>

#include "host_math.hpp"
#include "ref_lighting.hpp"
#include "ref_texture.hpp"

namespace fixshade::host {

int64_t signed_area2(const int64_t x[3], const int64_t y[3]) {
  return (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
}

bool covers_exact(const int64_t xin[3], const int64_t yin[3], int64_t cx, int64_t cy) {
  int64_t x[3] = {xin[0], xin[1], xin[2]}, y[3] = {yin[0], yin[1], yin[2]};
  const int64_t a2 = signed_area2(x, y);
  if (a2 == 0) return false;
  if (a2 < 0) {
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int64_t dx = x[j] - x[i], dy = y[j] - y[i];
    const int64_t e = dx * (cy - y[i]) - dy * (cx - x[i]);
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    if (!(e > 0 || (e == 0 && top_left))) return false;
  }
  return true;
}

int bayer4(int px, int py) {
  static constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return kBayer[py & 3][px & 3];
}

unsigned quantize_channel(double v, unsigned max_value) {
  const double c = std::clamp(v, 0.0, 1.0);
  const double q = std::floor(c * max_value + 0.5);
  return static_cast<unsigned>(std::clamp(q, 0.0, static_cast<double>(max_value)));
}

unsigned quantize_channel_dither(double v, unsigned max_value, int bayer) {
  const double c = std::clamp(v, 0.0, 1.0);
  const double q = std::floor(c * max_value + (bayer + 0.5) / 16.0);
  return static_cast<unsigned>(std::clamp(q, 0.0, static_cast<double>(max_value)));
}

namespace {

struct Rgbd {
  double r = 0, g = 0, b = 0;
};

Rgbd operator*(double s, Rgbd c) {
  return {s * c.r, s * c.g, s * c.b};
}
Rgbd operator+(Rgbd a, Rgbd c) {
  return {a.r + c.r, a.g + c.g, a.b + c.b};
}

Rgbd to_rgbd(V3 c) {
  return {c.x, c.y, c.z};
}

uint16_t rgb565(Rgbd c) {
  return static_cast<uint16_t>(quantize_channel(c.r, 31) << 11 | quantize_channel(c.g, 63) << 5 |
                               quantize_channel(c.b, 31));
}

}  // namespace

LightD light_to_eye(const LightD& l, const M4& view) {
  if (l.view_space) return l;
  LightD e = l;
  e.view_space = true;
  e.position = transform_point(view, l.position);
  e.direction = normalize(transform_dir(view, l.direction));
  e.spot_direction = normalize(transform_dir(view, l.spot_direction));
  e.edge_u = transform_dir(view, l.edge_u);
  e.edge_v = transform_dir(view, l.edge_v);
  return e;
}

bool reference_camera(const SceneD& scene, const ReferenceOptions& options, M4* view, M4* proj) {
  if (options.view != nullptr)
    *view = *options.view;
  else if (!m4_look_at(scene.camera.eye, scene.camera.target, scene.camera.up, view))
    return false;
  const CameraD& cam = scene.camera;
  const int w = scene.width, h = scene.height;
  *proj = options.projection != nullptr ? *options.projection
          : cam.orthographic ? m4_orthographic(cam.ortho_half_width, cam.ortho_half_width * h / w, cam.near, cam.far)
                             : m4_perspective(cam.fov_x_deg, w, h, cam.near, cam.far);
  return true;
}

bool render_reference(const SceneD& scene, const TraceLog& traces, ReferenceFrame* out, std::string* error,
                      const ReferenceOptions& options) {
  auto fail = [&](const std::string& what) {
    if (error) *error = scene.source_path + ": reference: " + what;
    return false;
  };
  if (traces.size() != scene.meshes.size()) return fail("trace has a different number of meshes than the scene");
  const int w = scene.width, h = scene.height;
  if (w < 1 || h < 1) return fail("empty frame");
  M4 view, proj;
  if (!reference_camera(scene, options, &view, &proj)) return fail("degenerate camera");
  std::vector<LightD> eye_lights;
  for (const LightD& l : scene.lights) eye_lights.push_back(light_to_eye(l, view));

  ReferenceFrame& f = *out;
  f = ReferenceFrame{};
  f.width = w;
  f.height = h;
  const size_t npix = static_cast<size_t>(w) * static_cast<size_t>(h);
  f.color.assign(npix, scene.clear_color);
  f.color_undithered.assign(npix, scene.clear_color);
  f.depth.assign(npix, 0xFFFF);
  f.written.assign(npix, 0);
  f.depth_exact.assign(npix, 65535.0);
  f.ill_conditioned.assign(npix, 0);
  const double tie_tol = options.depth_tie_tolerance, edge_tol = options.discontinuity_tolerance;
  f.exact.resize(npix * 3);
  for (size_t i = 0; i < npix; ++i) {
    f.exact[3 * i] = (scene.clear_color >> 11 & 31) / 31.0;
    f.exact[3 * i + 1] = (scene.clear_color >> 5 & 63) / 63.0;
    f.exact[3 * i + 2] = (scene.clear_color & 31) / 31.0;
  }
  f.coverage.assign(npix, 0);
  std::vector<uint8_t> cov(npix, 0);  // the mesh being drawn; folded into f.coverage after it
  if (options.ideal_textures)
    for (const MeshD& m : scene.meshes)
      if (m.texture >= 0) f.ideal_color.assign(npix, scene.clear_color);

  double geom_sum = 0;
  f.features.assign(scene.meshes.size(), 0);
  f.formed_normals.assign(scene.meshes.size(), 0);
  f.formed_positions.assign(scene.meshes.size(), 0);
  for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const MeshD& mesh = scene.meshes[mi];
    // What this draw's lighting needs (ref_lighting.hpp).
    const RefLighting lit = ref_lighting(scene, eye_lights, mesh.material);
    const FeatureMask lit_features = ref_lighting_features(lit);
    const bool want_normals = ref_needs_normal(lit);
    const bool want_position = ref_needs_position(lit);
    const TextureD* tex = nullptr;
    if (mesh.texture >= 0) {
      if (static_cast<size_t>(mesh.texture) >= scene.textures.size() || mesh.texcoords.size() != mesh.positions.size())
        return fail("mesh " + mesh.name + " names a missing texture or lacks texture coordinates");
      tex = &scene.textures[static_cast<size_t>(mesh.texture)];
    }
    const bool replace = tex != nullptr && mesh.texture_function == fixshade::TextureFunction::kReplace;
    const bool constant = replace || (!want_normals && !want_position);  // one lit colour for the mesh
    const bool want_edges = (lit_features & (feature::kSpecular | feature::kSpotLight | feature::kShadow)) != 0;
    const Shading mode = scene.shading;
    f.features[mi] = ref_draw_features(scene, mesh, lit_features);
    f.formed_normals[mi] = want_normals;
    f.formed_positions[mi] = want_position;
    const Rgbd constant_colour = replace ? Rgbd{1, 1, 1} : constant ? to_rgbd(ref_shade(lit, {}, {})) : Rgbd{};

    const M4 mv = view * mesh.model;
    const size_t nv = mesh.positions.size();
    const bool has_normals = mesh.normals.size() == nv && nv > 0;
    const bool vertex_normals = has_normals && want_normals;
    const M4 nm = vertex_normals ? normal_matrix(mv) : M4{};
    std::vector<V3> pe(nv), ne(vertex_normals ? nv : 0);
    std::vector<std::array<double, 4>> clip(nv);
    for (size_t v = 0; v < nv; ++v) {
      pe[v] = transform_point(mv, mesh.positions[v]);
      transform_point4(proj, pe[v], clip[v].data());
      if (vertex_normals) ne[v] = normalize(transform_dir(nm, mesh.normals[v]));
    }
    // Which per-vertex attributes the pixels interpolate.
    const bool lerp_colour = mode == Shading::kGouraud && !constant;
    const bool lerp_normal = mode == Shading::kPhong && want_normals;
    const bool lerp_position = mode == Shading::kPhong && want_position && !constant;
    const size_t ntri = mesh.indices.size() / 3;
    for (const TracedTriangle& t : traces[mi]) {
      if (t.source_triangle >= ntri) return fail("traced triangle index out of range in mesh " + mesh.name);
      size_t s[3];
      for (int j = 0; j < 3; ++j) {
        s[j] = t.source_vertex[j];
        if (s[j] >= nv) return fail("traced vertex index out of range in mesh " + mesh.name);
      }
      // The face normal in the mesh's own winding (the trace may list the vertices in
      // another order; its weights refer to source_vertex).
      size_t o[3];
      for (int j = 0; j < 3; ++j) o[j] = mesh.indices[3 * t.source_triangle + static_cast<size_t>(j)];
      for (int j = 0; j < 3; ++j)
        if (s[j] != o[0] && s[j] != o[1] && s[j] != o[2])
          return fail("traced vertices are not those of the source triangle in mesh " + mesh.name);
      ++f.triangles;
      const V3 fn = want_normals ? normalize(cross(pe[o[1]] - pe[o[0]], pe[o[2]] - pe[o[0]])) : V3{};
      V3 nsrc[3];
      if (want_normals)
        for (int j = 0; j < 3; ++j) nsrc[j] = has_normals ? ne[s[j]] : fn;
      Rgbd flat{}, col_src[3]{};
      bool tri_edge = false;  // a per-face or per-vertex evaluation near a lighting discontinuity
      if (mode == Shading::kFlat) {
        if (constant) {  // (replace included: the texel is the colour)
          flat = constant_colour;
        } else {
          const V3 centre = (1.0 / 3.0) * (pe[s[0]] + pe[s[1]] + pe[s[2]]);
          flat = to_rgbd(ref_shade(lit, centre, fn));
          tri_edge = want_edges && ref_near_lighting_edge(lit, centre, fn, edge_tol);
        }
      } else if (mode == Shading::kGouraud && !constant) {
        for (int j = 0; j < 3; ++j) {
          col_src[j] = to_rgbd(ref_shade(lit, pe[s[j]], nsrc[j]));
          tri_edge = tri_edge || (want_edges && ref_near_lighting_edge(lit, pe[s[j]], nsrc[j], edge_tol));
        }
      }
      // The traced vertices, rebuilt in double from the source vertices and the Q2.30 weights.
      double depth_k[3], inv_w[3], st_k[3][2] = {};
      V3 pos_k[3], nrm_k[3];
      Rgbd col_k[3];
      int64_t xs[3], ys[3];
      for (int k = 0; k < 3; ++k) {
        double c4[4] = {0, 0, 0, 0};
        V3 p{}, n{};
        Rgbd c{};
        for (int j = 0; j < 3; ++j) {
          const double wgt = t.bary_q30[k][j] / 1073741824.0;
          for (size_t q = 0; q < 4; ++q) c4[q] += wgt * clip[s[j]][q];
          if (lerp_position) p = p + wgt * pe[s[j]];
          if (lerp_normal) n = n + wgt * nsrc[j];
          if (lerp_colour) c = c + wgt * col_src[j];
          if (tex != nullptr)
            for (int q = 0; q < 2; ++q) st_k[k][q] += wgt * mesh.texcoords[s[j]][static_cast<size_t>(q)];
        }
        pos_k[k] = p;
        nrm_k[k] = n;
        col_k[k] = c;
        depth_k[k] = (c4[2] / c4[3] + 1.0) * 0.5 * 65535.0;
        inv_w[k] = 1.0 / c4[3];
        const double sx = (c4[0] / c4[3] + 1.0) * 0.5 * w * fixshade::scanline::kSubpixel;
        const double sy = (1.0 - c4[1] / c4[3]) * 0.5 * h * fixshade::scanline::kSubpixel;
        const double ge = std::hypot(sx - t.x[k], sy - t.y[k]);
        f.max_geometry_error_subpx = std::max(f.max_geometry_error_subpx, ge);
        geom_sum += ge;
        ++f.traced_vertices;
        xs[k] = t.x[k];
        ys[k] = t.y[k];
      }
      const bool per_pixel_weights = lerp_colour || lerp_normal || lerp_position;
      // One colour for the whole triangle (flat, or nothing varies, and no texture): quantised once.
      const bool one_colour = (mode == Shading::kFlat || constant) && tex == nullptr;
      // Textures: the perspective-correct texture coordinates at any screen point (pixels), from
      // the affine barycentrics λ(x, y) of the traced vertices and their 1/w, and their
      // derivatives; the mipmap level is chosen per span (at each row's first covered pixel).
      const double X[3] = {static_cast<double>(t.x[0]) / fixshade::scanline::kSubpixel,
                           static_cast<double>(t.x[1]) / fixshade::scanline::kSubpixel,
                           static_cast<double>(t.x[2]) / fixshade::scanline::kSubpixel};
      const double Y[3] = {static_cast<double>(t.y[0]) / fixshade::scanline::kSubpixel,
                           static_cast<double>(t.y[1]) / fixshade::scanline::kSubpixel,
                           static_cast<double>(t.y[2]) / fixshade::scanline::kSubpixel};
      const double det = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
      const auto lambda = [&](double x, double y, double* l) {
        l[1] = ((x - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (y - Y[0])) / det;
        l[2] = ((X[1] - X[0]) * (y - Y[0]) - (x - X[0]) * (Y[1] - Y[0])) / det;
        l[0] = 1 - l[1] - l[2];
      };
      const double dl_dx[3] = {-((Y[2] - Y[0]) - (Y[1] - Y[0])) / det, (Y[2] - Y[0]) / det, -(Y[1] - Y[0]) / det};
      const double dl_dy[3] = {-((X[1] - X[0]) - (X[2] - X[0])) / det, -(X[2] - X[0]) / det, (X[1] - X[0]) / det};
      const auto tex_st = [&](double x, double y, double* ss, double* tt) {
        double l[3];
        lambda(x, y, l);
        double q = 0, a = 0, b = 0;
        for (int k = 0; k < 3; ++k)
          q += l[k] * inv_w[k], a += l[k] * inv_w[k] * st_k[k][0], b += l[k] * inv_w[k] * st_k[k][1];
        *ss = a / q;
        *tt = b / q;
      };
      // ρ at (x, y): the largest of |∂u/∂x|, |∂u/∂y|, |∂v/∂x|, |∂v/∂y| in level-0 texels.
      const auto tex_rho = [&](double x, double y) {
        double l[3];
        lambda(x, y, l);
        double q = 0, a = 0, b = 0, qx = 0, qy = 0, ax = 0, ay = 0, bx = 0, by = 0;
        for (int k = 0; k < 3; ++k) {
          q += l[k] * inv_w[k], a += l[k] * inv_w[k] * st_k[k][0], b += l[k] * inv_w[k] * st_k[k][1];
          qx += dl_dx[k] * inv_w[k], ax += dl_dx[k] * inv_w[k] * st_k[k][0], bx += dl_dx[k] * inv_w[k] * st_k[k][1];
          qy += dl_dy[k] * inv_w[k], ay += dl_dy[k] * inv_w[k] * st_k[k][0], by += dl_dy[k] * inv_w[k] * st_k[k][1];
        }
        const double w0 = tex->levels[0].width, h0 = tex->levels[0].height;
        const double d[4] = {w0 * (ax * q - a * qx) / (q * q), w0 * (ay * q - a * qy) / (q * q),
                             h0 * (bx * q - b * qx) / (q * q), h0 * (by * q - b * qy) / (q * q)};
        double r = 0;
        for (double v : d) r = std::max(r, std::fabs(v));
        return r;
      };
      int span_row = -1, span_level = 0;
      bool span_edge = false;
      double span_rho = 0;
      const Rgbd tri_colour = mode == Shading::kFlat ? flat : constant_colour;
      const uint16_t tri_565 = one_colour ? rgb565(tri_colour) : uint16_t{0};
      rasterize_exact(xs, ys, w, h, [&](int px, int py, const double* ls) {
        const size_t i = static_cast<size_t>(py) * static_cast<size_t>(w) + static_cast<size_t>(px);
        if (cov[i] < 255) ++cov[i];
        if (tex != nullptr && py != span_row) {  // a new span: its level from ρ at its first pixel
          span_row = py;
          span_rho = tex_rho(px + 0.5, py + 0.5);
          span_level = ref_mip_level(*tex, span_rho);
          span_edge = false;
          if (tex->levels.size() > 1 && span_rho > 0) {
            const double l = std::log2(span_rho) - 0.5;  // level boundaries at integers
            span_edge = std::fabs(l - std::round(l)) < options.mip_edge_tolerance && l > -0.5;
          }
        }
        const double d = ls[0] * depth_k[0] + ls[1] * depth_k[1] + ls[2] * depth_k[2];
        const uint16_t dz = static_cast<uint16_t>(std::clamp(std::floor(d + 0.5), 0.0, 65535.0));
        const bool tie = std::fabs(d - f.depth_exact[i]) <= tie_tol;
        if (!(dz < f.depth[i])) {
          if (tie) f.ill_conditioned[i] |= kDepthTie;
          return;
        }
        f.depth[i] = dz;
        f.depth_exact[i] = d;
        f.written[i] = 1;
        f.ill_conditioned[i] = static_cast<uint8_t>((tie ? kDepthTie : 0) | (tri_edge ? kLightingEdge : 0));
        double l[3] = {ls[0], ls[1], ls[2]};
        if (options.perspective_correct && per_pixel_weights) {
          const double q = ls[0] * inv_w[0] + ls[1] * inv_w[1] + ls[2] * inv_w[2];
          for (int k = 0; k < 3; ++k) l[k] = ls[k] * inv_w[k] / q;
        }
        Rgbd c;
        if (one_colour) {
          c = tri_colour;
        } else if (mode == Shading::kFlat) {
          c = flat;
        } else if (mode == Shading::kGouraud) {
          c = l[0] * col_k[0] + l[1] * col_k[1] + l[2] * col_k[2];
        } else {
          V3 nn{}, p{};
          if (lerp_normal) {
            const V3 n = l[0] * nrm_k[0] + l[1] * nrm_k[1] + l[2] * nrm_k[2];
            nn = dot(n, n) < 1e-4 ? fn : normalize(n);
          }
          if (lerp_position) p = l[0] * pos_k[0] + l[1] * pos_k[1] + l[2] * pos_k[2];
          c = to_rgbd(ref_shade(lit, p, nn));
          if (want_edges && ref_near_lighting_edge(lit, p, nn, edge_tol)) f.ill_conditioned[i] |= kLightingEdge;
        }
        if (tex != nullptr) {
          double ss = 0, tt = 0;
          tex_st(px + 0.5, py + 0.5, &ss, &tt);
          const TextureD::Level& lv = tex->levels[static_cast<size_t>(span_level)];
          const bool bil = tex->filter == fixshade::TextureFilter::kBilinear;
          const double step = bil ? 32 : 1;
          const double uu = (ss * lv.width - (bil ? 0.5 : 0)) * step, vv = (tt * lv.height - (bil ? 0.5 : 0)) * step;
          const double tol = options.texel_edge_tolerance;  // in units of the step
          const auto near_edge = [tol](double a) { return std::fabs(a - std::round(a)) < tol; };
          if (span_edge || near_edge(uu) || near_edge(vv)) f.ill_conditioned[i] |= kTexelEdge;
          const TexRgb tc = ref_sample(*tex, span_level, ss, tt);
          if (!f.ideal_color.empty()) {
            const TexRgb ic = ref_ideal(*tex, px, py, span_rho, tex_st);
            f.ideal_color[i] = rgb565(Rgbd{c.r * ic.r, c.g * ic.g, c.b * ic.b});
          }
          c = Rgbd{c.r * tc.r, c.g * tc.g, c.b * tc.b};
        }
        f.exact[3 * i] = c.r;
        f.exact[3 * i + 1] = c.g;
        f.exact[3 * i + 2] = c.b;
        f.color_undithered[i] = one_colour ? tri_565 : rgb565(c);
        if (!f.ideal_color.empty() && tex == nullptr) f.ideal_color[i] = f.color_undithered[i];
        if (scene.dither) {
          const int b = bayer4(px, py);
          f.color[i] =
              static_cast<uint16_t>(quantize_channel_dither(c.r, 31, b) << 11 |
                                    quantize_channel_dither(c.g, 63, b) << 5 | quantize_channel_dither(c.b, 31, b));
        } else {
          f.color[i] = f.color_undithered[i];
        }
      });
    }
    for (size_t i = 0; i < npix; ++i)
      if (cov[i] != 0) {
        f.coverage[i] += coverage_digest_term(mi, cov[i]);
        cov[i] = 0;
      }
  }
  for (size_t i = 0; i < npix; ++i) {
    if (f.ill_conditioned[i] & kDepthTie)
      ++f.depth_tie_pixels;
    else if (f.ill_conditioned[i] & kLightingEdge)
      ++f.lighting_edge_pixels;
    else if (f.ill_conditioned[i] & kTexelEdge)
      ++f.texel_edge_pixels;
  }
  if (f.traced_vertices > 0) f.mean_geometry_error_subpx = geom_sum / static_cast<double>(f.traced_vertices);
  return true;
}

}  // namespace fixshade::host
