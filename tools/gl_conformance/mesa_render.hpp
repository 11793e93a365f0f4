// SPDX-License-Identifier: MIT
// tools/gl_conformance/mesa_render.hpp — a scene drawn by Mesa's software OpenGL (OSMesa),
// legacy fixed-function pipeline, as a GL 1.x program would draw it.
//
// The input is FixedScene::snapped: every value is the double the library's fixed value
// represents (lights already in eye space), so Mesa starts from exactly what fixshade
// starts from and only the arithmetic differs. The GL calls are the textbook ones:
//   projection  glOrtho(−w, w, −w·H/W, w·H/W, near, far)
//   modelview   glLoadMatrixd(look-at of the snapped eye/target/up) · glMultMatrixd(model)
//   lights      glLightfv with the modelview at identity (eye-space positions, directions
//               as w = 0 positions, GL_SPOT_DIRECTION/CUTOFF/EXPONENT, the three
//               attenuation factors), glLightModelfv(GL_LIGHT_MODEL_AMBIENT),
//               glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER), GL_NORMALIZE
//   material    glMaterialfv(GL_FRONT_AND_BACK, …) per mesh, GL_SHININESS ≤ 128
//   geometry    glBegin(GL_TRIANGLES) with glNormal3d/glVertex3d per index, depth test
//               GL_LESS, back faces culled when the scene culls, dithering off
// Gouraud is glShadeModel(GL_SMOOTH). Flat: GL's flat shading takes the colour lit at a
// triangle's provoking (last) vertex, while fixshade lights the triangle once at its
// centroid with its face normal. To compare like with like, Mesa lights that same point:
// one GL_POINTS vertex per triangle at the model-space centroid with the model-space face
// normal (both in double from the snapped vertices; GL's normal matrix and GL_NORMALIZE
// turn it into the eye-space face normal), under a projection that sends the point to a
// pixel of its own; the colour Mesa writes there is then the triangle's colour in a
// glShadeModel(GL_FLAT) pass with lighting off.
//
// A second pass draws every triangle in one unlit flat colour that encodes its index (24
// bits in RGBA8, 16 in RGB565, written exactly: glColor4ub, resp. glColor3f(k/31, …)), with
// the same geometry and depth state, so the caller knows which triangle Mesa kept at each
// pixel (the depth buffer of both passes must agree; render_mesa checks it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene.hpp"

namespace fixshade::gl {

// The colour buffer Mesa renders into: OSMESA_RGBA with 8 bits per channel (what a GL
// application normally gets), or OSMESA_RGB_565, where Mesa itself rounds to RGB565.
enum class MesaFormat { kRgba8, kRgb565 };

struct MesaFrame {
  int width = 0, height = 0;
  // Per pixel, top row first (GL's rows flipped): Mesa's colour as RGB565 (rgba8: each
  // channel c rounded to round(31·c/255), round(63·c/255) — 62·c never equals an odd
  // multiple of 255, so there is no tie), and for rgba8 the 8-bit colour (3 bytes).
  std::vector<uint16_t> rgb565;
  std::vector<uint8_t> rgb8;
  std::vector<uint32_t> triangle;  // 0 background, else 1 + the scene-wide triangle index
};

// RGB565 of an 8-bit colour as MesaFrame::rgb565 rounds it.
uint16_t rgb565_of_rgb8(uint8_t r, uint8_t g, uint8_t b);

// One OSMesa context (24-bit depth) with its colour buffer.
class MesaContext {
 public:
  MesaContext() = default;
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;
  ~MesaContext();

  // Creates the context for a width × height frame and makes it current. False with
  // *error when OSMesa refuses.
  bool open(int width, int height, MesaFormat format, std::string* error);
  // GL_RENDERER and GL_VERSION of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256
  // bits), OpenGL 2.1 Mesa 22.3.6".
  std::string renderer() const;
  int width() const { return width_; }
  int height() const { return height_; }
  MesaFormat format() const { return format_; }

 private:
  void* ctx_ = nullptr;  // OSMesaContext
  std::vector<uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  MesaFormat format_ = MesaFormat::kRgba8;
};

// Why a scene cannot be drawn by GL 1.x fixed function as fixshade draws it (empty: it
// can): a perspective camera (GL interpolates colour perspective-correctly, fixshade
// screen-linearly), Phong (r·v) specular or Phong shading (GL has neither), dithering
// (GL's dither pattern is the implementation's), shininess above 128 (GL's limit).
std::string gl_incompatibility(const fixshade::host::SceneD& scene);

// Draws snapped (FixedScene::snapped of the scene, its shading flat or Gouraud) into the
// current context of ctx, which must have the scene's size. False with *error on a GL
// error or when the two passes disagree on depth.
bool render_mesa(MesaContext& ctx, const fixshade::host::SceneD& snapped, MesaFrame* out, std::string* error);

}  // namespace fixshade::gl
