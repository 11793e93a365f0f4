// SPDX-License-Identifier: MIT
// host_sim/scene.hpp — the host-side scene model, in double precision.
//
// This is what a scene file (docs/scene-format.md) describes, after loading: the single
// source both renderers start from. The fixed-point library receives a quantised copy
// (fixed_scene.hpp); the double reference reads these values directly.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fixshade/texture.hpp"

namespace fixshade::host {

struct V3 {
  double x = 0, y = 0, z = 0;
};

struct MaterialD {
  V3 emission{}, ambient{0.2, 0.2, 0.2}, diffuse{0.8, 0.8, 0.8}, specular{};
  double shininess = 0;  // n_shiny, [0, 2048]
};

enum class LightKind : uint8_t { kDirectional, kPoint, kSpot };

struct LightD {
  LightKind kind = LightKind::kDirectional;
  bool view_space = false;      // true: position/direction given in eye space, else world
  V3 position{};                // point, spot
  V3 direction{0, 0, 1};        // directional: towards the light (normalised on load)
  V3 spot_direction{0, 0, -1};  // spot: the way it shines (normalised on load)
  V3 ambient{}, diffuse{1, 1, 1}, specular{1, 1, 1};
  double kc = 1, kl = 0, kq = 0;
  double spot_cutoff_deg = 180;  // spot: [0, 90]
  double spot_exponent = 0;      // spot: [0, 128]
};

using M4 = std::array<std::array<double, 4>, 4>;  // row-major, column vectors

// A texture as both renderers sample it (texture.hpp conventions: t = 0 is row 0; image files
// are loaded bottom row first, so an image's bottom edge is t = 0, as OBJ's v expects).
struct TextureD {
  std::string source;  // the file, or a description of a procedural texture, for messages
  fixshade::TexelFormat format = fixshade::TexelFormat::kRgb565;
  fixshade::Wrap wrap_s = fixshade::Wrap::kRepeat, wrap_t = fixshade::Wrap::kRepeat;
  fixshade::TextureFilter filter = fixshade::TextureFilter::kBilinear;
  struct Level {
    int width = 0, height = 0;
    std::vector<uint8_t> bytes;    // kIndexed8, kGrey4: the texels as the library stores them
    std::vector<uint16_t> rgb565;  // every texel's colour, row-major: what both renderers read (and
                                   // kRgb565's stored texels)
  };
  std::vector<Level> levels;      // level 0 first; more than one: a mipmap chain
  std::vector<uint16_t> palette;  // kIndexed8: 256 entries
};

struct MeshD {
  std::string name;           // for messages
  std::vector<V3> positions;  // model space
  std::vector<V3> normals;    // per vertex, unit; empty until estimated when the file had none
  bool normals_estimated = false;
  std::vector<uint32_t> indices;  // 3 per triangle, counter-clockwise = front
  MaterialD material{};
  M4 model{};                                    // model → world
  std::vector<std::array<double, 2>> texcoords;  // per vertex (s, t); empty without a texture
  int texture = -1;                              // index into SceneD::textures, or −1
  std::string texture_file;                      // OBJ: the material's map_Kd, resolved (loader input)
  fixshade::TextureFunction texture_function = fixshade::TextureFunction::kModulate;
};

enum class Shading : uint8_t { kFlat, kGouraud, kPhong };

struct CameraD {
  V3 eye{0, 0, 3}, target{}, up{0, 1, 0};
  bool orthographic = false;
  double fov_x_deg = 60;        // perspective: horizontal field of view
  double ortho_half_width = 1;  // orthographic: half extent in x (y follows the aspect)
  double near = 0.1, far = 100;
};

struct SceneD {
  std::string name;
  std::string source_path;
  int width = 320, height = 240;
  CameraD camera{};
  V3 global_ambient{0.2, 0.2, 0.2};
  std::vector<LightD> lights;  // at most 8
  std::vector<MeshD> meshes;
  std::vector<TextureD> textures;
  Shading shading = Shading::kGouraud;
  bool blinn = true;  // false: Phong r·v
  bool local_viewer = false;
  bool cull_back = true;
  bool dither = false;
  uint16_t clear_color = 0x0000;  // RGB565 background
};

}  // namespace fixshade::host
