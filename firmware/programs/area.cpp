// SPDX-License-Identifier: MIT
// An area light with soft shadows inside 64 KiB of RAM: a 16×16-quad floor and two spheres (the
// benchmark's sphere at 16×8) under a 0.8 × 0.8 ceiling panel (exact diffuse, representative-point
// specular) with a 64×64 shadow map (8 KiB, PCSS), Gouraud, 320×240 in 320×16 bands. Per frame:
// the shadow map once (fit, clear, the three meshes), then prepare() per mesh and raster() per band.
// Writes frame.rgb565, which ctest compares with the host build's; prints the instruction counts.
#include <cstdint>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fixshade/shadow.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

constexpr int32_t kWidth = 320, kHeight = 240, kBandRows = 16;
constexpr int kGrid = 16;  // floor quads per side
constexpr int kFloorVertices = (kGrid + 1) * (kGrid + 1), kFloorTriangles = 2 * kGrid * kGrid;

struct Floor {
  fs::Vec3q positions[kFloorVertices];
  fs::Vec3u normals[kFloorVertices];
  uint16_t indices[3 * kFloorTriangles];
};
// The square [−2, 2]² at y = 0, normal +y, counter-clockwise seen from above.
constexpr Floor make_floor() {
  Floor f{};
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) {
      const int v = i * (kGrid + 1) + j;
      f.positions[v] = fs::raw3((j * 4 * 65536) / kGrid - 2 * 65536, 0, (i * 4 * 65536) / kGrid - 2 * 65536);
      f.normals[v] = fs::raw3u(0, 16384, 0);
    }
  int n = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const auto at = [](int a, int b) { return static_cast<uint16_t>(a * (kGrid + 1) + b); };
      f.indices[n++] = at(i, j), f.indices[n++] = at(i + 1, j), f.indices[n++] = at(i + 1, j + 1);
      f.indices[n++] = at(i, j), f.indices[n++] = at(i + 1, j + 1), f.indices[n++] = at(i, j + 1);
    }
  return f;
}
constexpr Floor kFloor = make_floor();
constexpr bench::SphereData<16, 8> kBall = bench::detail::make_sphere<16, 8>();

constexpr fs::Material kGrey = {
    {}, fs::rgb_ratio(30, 30, 30, 100), fs::rgb_ratio(70, 70, 70, 100), fs::rgb_ratio(20, 20, 20, 100), 16};
constexpr fs::Material kOrange = {
    {}, fs::rgb_ratio(85, 55, 25, 100), fs::rgb_ratio(60, 39, 18, 100), fs::rgb_ratio(30, 30, 30, 100), 32};

constexpr int kMeshes = 3;
constexpr int kMaxVertices = kFloorVertices;

fs::ColorBuffer<kWidth, kBandRows> g_color;
fs::DepthBuffer<kWidth, kBandRows> g_depth;
fs::DepthBuffer<64, 64> g_shadow_texels;  // 8 KiB
fs::PreparedVertex g_scratch[kMeshes][kMaxVertices];
fs::Prepared g_prepared[kMeshes];
fs::AreaLightState g_panel_state;  // the panel's geometry and sample points: prepare() fills it, raster() reads it

}  // namespace

int fw_main() {
  const fs::Mesh floor{kFloor.positions, kFloor.normals, kFloor.indices, kFloorVertices, kFloorTriangles, kGrey};
  fs::Mesh ball = bench::mesh_of(kBall);
  ball.material = kOrange;
  const fs::Mesh* meshes[kMeshes] = {&floor, &ball, &ball};
  const fs::Mat4 models[kMeshes] = {
      fs::Mat4::identity(),
      fs::translate(fs::raw3(-22938, 26214, 6554)) *
          fs::scale(fs::Q16_16::from_ratio(2, 5), fs::Q16_16::from_ratio(2, 5), fs::Q16_16::from_ratio(2, 5)),
      fs::translate(fs::raw3(45875, 16384, -26214)) *
          fs::scale(fs::Q16_16::from_ratio(1, 4), fs::Q16_16::from_ratio(1, 4), fs::Q16_16::from_ratio(1, 4))};
  fs::Camera camera;
  if (fs::look_at(fs::raw3(0, 163840, 229376), fs::raw3(0, 0, 0), fs::raw3(0, 65536, 0), &camera.view) !=
          fs::Status::kOk ||
      fs::perspective(fs::Angle::degrees(60), kWidth, kHeight, fs::Q16_16::from_ratio(1, 10), fs::Q16_16::from_int(20),
                      &camera.projection) != fs::Status::kOk)
    return 1;

  // The panel in world space: centre (0.2, 2, 0.1), half-edges 0.4 along x and z (x × z = −y: it
  // emits downwards), radiance 2.5.
  fs::Light panel{};
  panel.type = fs::LightType::kRectangle;
  panel.position = fs::raw3(13107, 131072, 6554);
  panel.edge_u = fs::raw3(26214, 0, 0);
  panel.edge_v = fs::raw3(0, 0, 26214);
  panel.diffuse = panel.specular = fs::rgb_ratio(5, 5, 5, 2);
  fs::ShadowMap map;
  map.depth = g_shadow_texels.view();

  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::fit_shadow_map(panel, fs::raw3(0, 19661, 0), fs::Q16_16::from_ratio(29, 10), &map);
  fs::clear_shadow_map(map);
  for (int m = 0; m < kMeshes && s == fs::Status::kOk; ++m) s = fs::render_shadow_map(map, *meshes[m], models[m]);
  if (s == fs::Status::kOk) s = fs::bind_shadow_camera(&map, camera.view);
  FW_PIN(s);
  const uint32_t shadow_i = fw_icount() - t0;
  fs::Light eye_panel;
  if (s == fs::Status::kOk) s = fs::to_eye_space(panel, camera.view, &eye_panel);
  if (s != fs::Status::kOk) {
    fw::print("area: shadow map failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
  eye_panel.shadow = &map;
  eye_panel.area_state = &g_panel_state;  // one state for the three draws: each prepare() writes the same bytes

  t0 = fw_icount();
  FW_PIN(t0);
  for (int m = 0; m < kMeshes; ++m) {
    fs::DrawCall call;
    call.mesh = meshes[m];
    call.model = models[m];
    call.camera = &camera;
    call.lighting.global_ambient = fs::rgb_ratio(1, 1, 1, 10);
    call.lighting.lights = &eye_panel;
    call.lighting.light_count = 1;
    call.options.shading = fs::ShadingMode::kGouraud;
    s = fs::prepare(call, kWidth, kHeight, g_scratch[m], kMaxVertices, &g_prepared[m]);
    if (s != fs::Status::kOk) {
      fw::print("area: prepare failed: ");
      fw::print(fs::to_string(s));
      fw::print("\n");
      return 1;
    }
  }
  const uint32_t prepare_i = fw_icount() - t0;
  const fw::File out = fw::open_write("frame.rgb565");
  if (!out.ok()) return 1;
  uint32_t raster_i = 0, covered = 0;
  for (int32_t y = 0; y < kHeight; y += kBandRows) {
    fs::Target band;
    band.color = g_color.view();
    band.depth = g_depth.view();
    band.frame_width = kWidth;
    band.frame_height = kHeight;
    band.band_y = y;
    band.color.fill(0);
    band.depth.fill(fs::kDepthClear);
    t0 = fw_icount();
    FW_PIN(t0);
    for (int m = 0; m < kMeshes; ++m) {
      fs::DrawStats stats;
      s = fs::raster(g_prepared[m], band, &stats);
      covered += stats.pixels_covered;
      if (s != fs::Status::kOk) return 1;
    }
    FW_PIN(s);
    raster_i += fw_icount() - t0;
    if (!fw::write(out, g_color.pixels, sizeof g_color.pixels)) return 1;
  }
  fw::close(out);
  fw::print_value("icount shadow map", shadow_i);
  fw::print_value("icount prepare", prepare_i);
  fw::print_value("icount raster all bands", raster_i);
  fw::print_value("icount frame", shadow_i + prepare_i + raster_i);
  fw::print_value("pixels_covered", covered);
  fw::print_value("stack used", fw::stack_used());
  fw::print_value("shadow map bytes", static_cast<uint32_t>(sizeof g_shadow_texels));
  fw::print_value("Prepared bytes", static_cast<uint32_t>(sizeof(fs::Prepared)));
  fw::print_value("area light state bytes", static_cast<uint32_t>(sizeof g_panel_state));
  fw::print_value("static RAM bytes",
                  static_cast<uint32_t>(sizeof g_color + sizeof g_depth + sizeof g_shadow_texels + sizeof g_scratch +
                                        sizeof g_prepared + sizeof g_panel_state));
  return 0;
}
