// SPDX-License-Identifier: MIT
// host_sim/fixed_scene.hpp — a SceneD quantised into exactly what the library draws.
//
// Quantisation (each value rounded to nearest, ties away from zero):
//   positions, colours, coefficients, attenuation, matrix entries, near/far → Q16.16
//   normals, light directions, cos(spot cutoff)                             → Q2.14
//   texture coordinates                                                     → Q16.16
//   shininess, spot exponent → integers (the loader has already rounded them)
//   fov_x → the binary angle round(fov_x_deg·65536/360) (units of 360°/65536)
// The camera is built by fixshade::look_at and fixshade::perspective/orthographic from the
// quantised eye/target/up/near/far/fov. World-space lights are moved to eye space in double
// with the double view matrix of the *quantised* eye/target/up (host_math m4_look_at),
// then quantised; view-space lights are quantised directly. Directions are renormalised in
// double before quantising. A spot with cutoff 180° becomes a kPoint light.
//
// `snapped` is the input scene with every one of those values replaced by the double that
// the fixed value represents exactly (lights in view space, fov_x_deg = units·360/65536),
// so a double reference rendering `snapped` sees the same inputs as the library and
// differs only by arithmetic. (Exceptions: the library's view/projection matrices carry
// their own rounding — view_d/projection_d below decode them; an orthographic camera's
// half height is half_w·height/width rounded to Q16.16.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fixshade/camera.hpp"
#include "fixshade/light.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/render.hpp"
#include "fixshade/shadow.hpp"
#include "scene.hpp"
#include "texture_host.hpp"

namespace fixshade::host {

struct FixedMesh {
  std::string name;
  std::vector<fixshade::Vec3q> positions;  // model space
  std::vector<fixshade::Vec3u> normals;    // one per vertex (estimated ones included)
  std::vector<uint16_t> indices;
  std::vector<fixshade::TexCoord> texcoords;  // textured meshes only
  fixshade::Mesh mesh;                        // points into the vectors above
};

// Holds pointers into itself (Mesh → vectors, DrawCall → meshes, camera, lights), so it
// cannot be copied or moved: declare it, then fill it with make_fixed_scene.
struct FixedScene {
  FixedScene() = default;
  FixedScene(const FixedScene&) = delete;
  FixedScene& operator=(const FixedScene&) = delete;

  int width = 0, height = 0;
  uint16_t clear_color = 0;
  fixshade::Angle fov_x{0};  // perspective: the binary angle passed to perspective()
  fixshade::Camera camera{};
  fixshade::Rgb global_ambient{};
  std::vector<fixshade::Light> lights;   // eye space; draws[i].lighting.lights points here
  std::vector<LibraryTexture> textures;  // one per SceneD::textures; draws' texture stages point here
  std::vector<FixedMesh> meshes;
  std::vector<fixshade::DrawCall> draws;  // one per mesh, same order as SceneD::meshes
  SceneD snapped;
  M4 view_d{}, projection_d{};  // camera.view / camera.projection decoded to double exactly
  // Shadowed lights: the library's maps (rendered from every mesh, bound to the camera; lights[i].
  // shadow points here), their texels, and their double images (snapped.lights[i].shadow_lookup).
  // Reserved once, so the pointers stay valid.
  std::vector<fixshade::ShadowMap> shadow_maps;
  std::vector<std::vector<uint16_t>> shadow_texels;
  std::vector<ShadowLookupD> shadow_lookups;
  // Area lights: one state each, in the order of lights[] (their area_state points here; the
  // library fills them when a draw is prepared).
  std::vector<fixshade::AreaLightState> area_states;
};

// The value make_fixed_scene refused, as the scene file names it (the loader turns it into
// file, line and key).
struct SceneField {
  enum class Part : uint8_t { kScene, kCamera, kLight, kMesh };
  Part part = Part::kScene;
  size_t index = 0;  // lights[index] or meshes[index] (SceneD order)
  std::string key;   // the key in that part ("fov_x_deg", "kc", "material", ...); "": the part itself
  std::string what;  // why, with the ranges that work
};

// Quantises scene into *out (whatever *out held is replaced). False with *error
// ("fixed scene: <part>.<key>: <what>") and *where on anything the fixed formats cannot hold
// or the library refuses (look_at, perspective, orthographic, validate of the lights,
// materials and meshes — everything prepare() checks), so that a scene accepted here draws.
// The loader runs it on every scene it loads.
bool make_fixed_scene(const SceneD& scene, FixedScene* out, std::string* error, SceneField* where = nullptr);

// Fits, renders and binds the shadow map of every light with shadow.enabled (make_fixed_scene's
// last step; view is the double view matrix the lights were moved with). The fit's sphere bounds
// every mesh vertex in world space.
bool make_shadow_maps(const SceneD& scene, const M4& view, FixedScene* out, std::string* error,
                      SceneField* where = nullptr);

// Exact decodings of fixed values.
inline double to_double(fixshade::Q16_16 v) {
  return v.raw() / 65536.0;
}
inline double to_double(fixshade::Q2_14 v) {
  return v.raw() / 16384.0;
}
M4 to_m4(const fixshade::Mat4& m);

// Nearest fixed values (ties away from zero); false when |v| does not fit.
bool to_q16(double v, fixshade::Q16_16* out);
bool to_q14(double v, fixshade::Q2_14* out);

}  // namespace fixshade::host
