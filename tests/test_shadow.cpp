// SPDX-License-Identifier: MIT
// shadow.hpp and the shadow lookup of shade(): the depth-only rasteriser against the exact depth
// of the surfaces it draws, the lookup against the same algorithm in double, banded frames
// bit-identical to full frames, and the hard cases — acne at grazing light, self-shadowing of a
// closed mesh, receivers outside the map, casters behind the light, a light inside the scene.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/internal/lighting.hpp"
#include "fixshade/render.hpp"
#include "fixshade/shadow.hpp"
#include "host_math.hpp"
#include "primitives.hpp"
#include "raycast.hpp"
#include "ref_lighting.hpp"
#include "render_host.hpp"

using namespace fixshade;
using namespace fixshade::host;

namespace {

// A floor, a cube and a sphere, lit by one shadowed light (kind chosen by the caller).
SceneD shadow_scene(LightKind kind, int map_size = 64, double bias_c = 1.0 / 64, double bias_s = 1.5, int filter = 1) {
  SceneD s;
  s.name = "shadow_test";
  s.width = 96;
  s.height = 72;
  s.camera.eye = {0, 2.5, 3.5};
  s.camera.target = {0, 0, 0};
  s.camera.fov_x_deg = 60;
  s.shading = Shading::kPhong;
  s.global_ambient = {0.1, 0.1, 0.1};
  MeshD floor = make_plane(4, 8);
  floor.model = m4_identity();
  MeshD cube = make_cube(0.6, 1);
  cube.model = m4_translate({0, 0.31, 0});
  MeshD ball = make_sphere(0.3, 16, 8);
  ball.model = m4_translate({0.9, 0.31, 0.5});
  for (MeshD* m : {&floor, &cube, &ball}) {
    m->material.ambient = {0.3, 0.3, 0.3};
    m->material.diffuse = {0.7, 0.7, 0.7};
    m->material.specular = {0.2, 0.2, 0.2};
    m->material.shininess = 16;
    s.meshes.push_back(*m);
  }
  LightD l;
  l.kind = kind;
  l.diffuse = {0.9, 0.9, 0.9};
  l.specular = {0.5, 0.5, 0.5};
  if (kind == LightKind::kDirectional) {
    l.direction = normalize(V3{0.5, 1, 0.3});
  } else if (kind == LightKind::kSpot) {
    l.position = {1.0, 2.2, 0.8};
    l.spot_direction = normalize(V3{-1.0, -2.2, -0.8});
    l.spot_cutoff_deg = 50;
  } else {
    l.kind = LightKind::kRectangle;
    l.position = {0.2, 2.0, 0.1};
    l.edge_u = {0.3, 0, 0};
    l.edge_v = {0, 0, 0.3};  // x × z = −y: emits downwards
    l.diffuse = l.specular = {2.0, 2.0, 2.0};
  }
  l.shadow.enabled = true;
  l.shadow.width = l.shadow.height = map_size;
  l.shadow.bias_constant = bias_c;
  l.shadow.bias_slope = bias_s;
  l.shadow.filter = filter;
  s.lights.push_back(l);
  return s;
}

// Renders the fixed scene into a full frame, or in bands of band_rows.
std::vector<uint16_t> render(const FixedScene& f, int band_rows) {
  const int w = f.width, h = f.height;
  std::vector<uint16_t> frame(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  std::vector<uint16_t> color(static_cast<size_t>(w) * static_cast<size_t>(band_rows)),
      depth(static_cast<size_t>(w) * static_cast<size_t>(band_rows));
  uint32_t nv = 1;
  for (const DrawCall& d : f.draws) nv = std::max<uint32_t>(nv, d.mesh->vertex_count);
  std::vector<PreparedVertex> scratch(nv);
  for (int y0 = 0; y0 < h; y0 += band_rows) {
    const int rows = std::min(band_rows, h - y0);
    Target t{{color.data(), w, rows, w}, {depth.data(), w, rows, w}, w, h, y0};
    t.color.fill(0);
    t.depth.fill(kDepthClear);
    for (const DrawCall& d : f.draws) {
      Prepared p;
      REQUIRE(prepare(d, w, h, scratch.data(), nv, &p) == Status::kOk);
      REQUIRE(raster(p, t) == Status::kOk);
    }
    std::copy(color.begin(), color.begin() + rows * w, frame.begin() + y0 * w);
  }
  return frame;
}

// The eye-space points of the floor (y = 0) under the camera, with their normal.
std::vector<V3> floor_points(const FixedScene& f, int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  std::vector<V3> out;
  for (int i = 0; i < n; ++i) out.push_back(transform_point(f.view_d, V3{u(rng), 0.0, u(rng)}));
  return out;
}

double vis_fixed(const ShadowMap& m, V3 p, double cosnl) {
  const Vec3q q{Q16_16::from_raw(static_cast<int32_t>(std::lround(p.x * 65536))),
                Q16_16::from_raw(static_cast<int32_t>(std::lround(p.y * 65536))),
                Q16_16::from_raw(static_cast<int32_t>(std::lround(p.z * 65536)))};
  return lighting_detail::shadow_visibility(m, q, static_cast<uint32_t>(std::lround(cosnl * 65536))) / 65536.0;
}

V3 decoded(V3 p) {
  return {std::round(p.x * 65536) / 65536.0, std::round(p.y * 65536) / 65536.0, std::round(p.z * 65536) / 65536.0};
}

}  // namespace

TEST_CASE("render_shadow_map: the floor's texels hold its exact linear depth within 2 units") {
  for (LightKind kind : {LightKind::kDirectional, LightKind::kSpot, LightKind::kRectangle}) {
    SceneD s = shadow_scene(kind);
    s.meshes.resize(1);  // the floor alone
    FixedScene f;
    std::string err;
    REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
    REQUIRE(f.shadow_maps.size() == 1);
    const ShadowMap& m = f.shadow_maps[0];
    const ShadowLookupD& d = f.shadow_lookups[0];
    // Light space from world: the map's view; the floor y = 0 along the ray through a texel centre.
    const M4 view = to_m4(m.view);
    M4 inv{};
    for (size_t i = 0; i < 3; ++i) {
      for (size_t j = 0; j < 3; ++j) inv[i][j] = view[j][i];
      inv[i][3] = -(view[0][i] * view[0][3] + view[1][i] * view[1][3] + view[2][i] * view[2][3]);
    }
    inv[3] = {0, 0, 0, 1};
    int covered = 0, worst = 0;
    for (int ty = 0; ty < d.height; ++ty)
      for (int tx = 0; tx < d.width; ++tx) {
        const double xn = (tx + 0.5) / d.width * 2 - 1, yn = 1 - (ty + 0.5) / d.height * 2;
        V3 o, dir;
        if (d.perspective) {
          o = {0, 0, 0};
          dir = {xn / d.projection[0][0], yn / d.projection[1][1], -1};
        } else {
          o = {(xn - d.projection[0][3]) / d.projection[0][0], (yn - d.projection[1][3]) / d.projection[1][1], 0};
          dir = {0, 0, -1};
        }
        const V3 ow = transform_point(inv, o), dw = transform_dir(inv, dir);
        if (std::fabs(dw.y) < 1e-12) continue;
        const double t = -ow.y / dw.y;  // along −z: w = t (|dir.z| = 1)
        const V3 hit = ow + t * dw;
        const uint16_t texel = d.texels[static_cast<size_t>(ty * d.width + tx)];
        const bool inside = t > d.near && t < d.far && std::fabs(hit.x) < 1.999 && std::fabs(hit.z) < 1.999;
        const bool edge = std::fabs(std::fabs(hit.x) - 2) < 0.05 || std::fabs(std::fabs(hit.z) - 2) < 0.05;
        if (edge) continue;  // a texel centre within a texel of the floor's outline: either is right
        CHECK(inside == (texel != 0xFFFF));
        if (!inside) continue;
        ++covered;
        const double exact = 65535 * (t - d.near) / (d.far - d.near);
        worst = std::max(worst, static_cast<int>(std::ceil(std::fabs(texel - exact) - 0.5)));
      }
    MESSAGE("light kind ", int(kind), ": ", covered, " texels on the floor, max |depth − exact| ", worst);
    CHECK(covered > 500);
    CHECK(worst <= 2);
  }
}

TEST_CASE(
    "shadow lookups: the library's visibility equals the same algorithm in double except where a tap is within "
    "rounding of a texel edge") {
  for (LightKind kind : {LightKind::kDirectional, LightKind::kSpot, LightKind::kRectangle}) {
    for (int filter : {0, 1, 2}) {
      const SceneD s = shadow_scene(kind, 64, 1.0 / 64, 1.5, filter);
      FixedScene f;
      std::string err;
      REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
      const V3 n = normalize(transform_dir(f.view_d, V3{0, 1, 0}));
      const V3 l = kind == LightKind::kDirectional ? normalize(transform_dir(f.view_d, s.lights[0].direction)) : V3{};
      int differ = 0, shadowed = 0;
      const std::vector<V3> pts = floor_points(f, 4000, 17);
      for (const V3& p0 : pts) {
        const V3 p = decoded(p0);
        const V3 lp = kind == LightKind::kDirectional ? l : normalize(f.snapped.lights[0].position - p);
        const double c = std::round(std::max(dot(n, lp), 1.0 / 65536) * 65536) / 65536.0;
        const double a = vis_fixed(f.shadow_maps[0], p, c), b = ref_shadow_visibility(f.shadow_lookups[0], p, c);
        if (b < 1) ++shadowed;
        if (std::fabs(a - b) > 1.0 / 65536) ++differ;
      }
      MESSAGE("kind ", int(kind), " filter ", filter, ": ", shadowed, " of 4000 points (partly) shadowed, ", differ,
              " differ");
      CHECK(shadowed > 50);
      CHECK(differ <= 40);  // ≤ 1 %: a tap position or depth within rounding of its threshold
    }
  }
}

TEST_CASE("shadows with bands: a frame drawn in bands is bit-identical to the full frame") {
  for (LightKind kind : {LightKind::kDirectional, LightKind::kSpot, LightKind::kRectangle})
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      SceneD s = shadow_scene(kind);
      s.shading = mode;
      FixedScene f;
      std::string err;
      REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
      const std::vector<uint16_t> full = render(f, f.height), banded = render(f, 7);
      CHECK(full == banded);
    }
}

TEST_CASE("hard case: acne at grazing light — none with the slope-scaled bias, plenty without it") {
  for (int with_bias = 0; with_bias < 2; ++with_bias) {
    SceneD s = shadow_scene(LightKind::kDirectional, 64, with_bias ? 1.0 / 64 : 0.0, with_bias ? 1.5 : 0.0, 1);
    s.meshes.resize(1);                                   // the floor alone: nothing can shadow it
    s.lights[0].direction = normalize(V3{1, 0.09, 0.2});  // 85° from the floor's normal
    FixedScene f;
    std::string err;
    REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
    const V3 n = normalize(transform_dir(f.view_d, V3{0, 1, 0}));
    const V3 l = normalize(transform_dir(f.view_d, s.lights[0].direction));
    int acne = 0;
    for (const V3& p : floor_points(f, 3000, 5)) acne += vis_fixed(f.shadow_maps[0], decoded(p), dot(n, l)) < 1;
    MESSAGE(std::string(with_bias ? "with bias: " : "without bias: "), acne, " of 3000 floor points self-shadowed");
    if (with_bias)
      CHECK(acne == 0);
    else
      CHECK(acne > 300);
  }
}

TEST_CASE("hard case: a closed mesh does not shadow its own lit side") {
  SceneD s = shadow_scene(LightKind::kDirectional);
  s.meshes = {s.meshes[2]};  // the sphere alone
  FixedScene f;
  std::string err;
  REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
  const V3 centre = transform_point(f.view_d, V3{0.9, 0.31, 0.5});
  const V3 l = normalize(transform_dir(f.view_d, s.lights[0].direction));
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  int lit_side = 0, dark = 0;
  for (int i = 0; i < 3000; ++i) {
    const V3 n = normalize(V3{g(rng), g(rng), g(rng)});
    const double c = dot(n, l);
    if (c < 0.2) continue;  // the unlit side and the terminator (n·l < 0.2)
    ++lit_side;
    dark += vis_fixed(f.shadow_maps[0], decoded(centre + 0.3 * n), c) < 1;
  }
  CHECK(lit_side > 1000);
  CHECK(dark == 0);
}

TEST_CASE("hard cases: receivers outside the map are lit, casters behind a spot light cast nothing") {
  SceneD s = shadow_scene(LightKind::kSpot);
  FixedScene f;
  std::string err;
  REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
  const ShadowMap& m = f.shadow_maps[0];
  // Far outside the fitted sphere and the cone: outside the map, lit.
  for (const V3 w : {V3{30, 0, 30}, V3{-25, 0, 4}, V3{0, -40, 0}})
    CHECK(vis_fixed(m, decoded(transform_point(f.view_d, w)), 0.7) == 1.0);
  // A caster above (behind) the spot light does not shadow the floor under the light.
  SceneD s2 = shadow_scene(LightKind::kSpot);
  MeshD lid = make_cube(0.8, 1);
  lid.model = m4_translate({1.2, 2.6, 0.9});  // beyond the light, on the far side from the floor
  s2.meshes.push_back(lid);
  FixedScene f2;
  REQUIRE_MESSAGE(make_fixed_scene(s2, &f2, &err), err);
  int changed = 0;
  const V3 n = normalize(transform_dir(f.view_d, V3{0, 1, 0}));
  for (const V3& p0 : floor_points(f, 2000, 3)) {
    const V3 p = decoded(p0);
    const double c = std::max(dot(n, normalize(f.snapped.lights[0].position - p)), 0.05);
    changed += vis_fixed(f.shadow_maps[0], p, c) != vis_fixed(f2.shadow_maps[0], p, c);
  }
  CHECK(changed == 0);
}

TEST_CASE("hard case: an area light inside the scene's bounds — the map agrees with exact visibility") {
  SceneD s = shadow_scene(LightKind::kRectangle);
  s.lights[0].position = {-0.9, 0.9, 0.2};  // low, beside the cube: inside the fitted sphere
  FixedScene f;
  std::string err;
  REQUIRE_MESSAGE(make_fixed_scene(s, &f, &err), err);
  // Exact visibility of the light's centre from floor points (ray casts against every triangle).
  std::vector<std::array<V3, 3>> tris;
  for (const MeshD& m : f.snapped.meshes) {
    const M4 mv = f.view_d * m.model;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      tris.push_back({transform_point(mv, m.positions[m.indices[t]]),
                      transform_point(mv, m.positions[m.indices[t + 1]]),
                      transform_point(mv, m.positions[m.indices[t + 2]])});
  }
  const Occluders occ(tris);
  const V3 n = normalize(transform_dir(f.view_d, V3{0, 1, 0}));
  const LightD& L = f.snapped.lights[0];
  // The ideal: the fraction of 8×8 points of the light visible from the point (exact ray casts).
  double diff = 0;
  int total = 0, hidden = 0, hidden_dark = 0;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  for (int it = 0; it < 1500; ++it) {
    const V3 w{u(rng), 0.0, u(rng)};
    // Not under the cube or the ball: there the floor is 0.01 below their bottoms, inside the bias.
    if ((std::fabs(w.x) < 0.32 && std::fabs(w.z) < 0.32) || std::hypot(w.x - 0.9, w.z - 0.5) < 0.32) continue;
    const V3 p = decoded(transform_point(f.view_d, w));
    int seen = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        const V3 q = L.position + ((2 * i + 1 - 8) / 8.0) * L.edge_u + ((2 * j + 1 - 8) / 8.0) * L.edge_v;
        const V3 d = q - p;
        seen += !occ.blocked(p, (1 / length(d)) * d, length(d));
      }
    const V3 lc = normalize(L.position - p);
    const double v = vis_fixed(f.shadow_maps[0], p, std::max(dot(n, lc), 0.05));
    ++total;
    diff += std::fabs(v - seen / 64.0);
    if (seen == 0) ++hidden, hidden_dark += v < 0.5;
  }
  MESSAGE(total, " floor points: mean |PCSS − exact visible fraction| ", diff / total, "; ", hidden,
          " see none of the light, ", hidden_dark, " of them below ½ in the map");
  // PCSS averages the blockers' depth, so a blocker close to a large, low light widens the filter
  // and points that see none of the light keep some visibility: a model error, reported here and
  // measured per scene by the ideal reference; the mean stays small.
  CHECK(hidden > 10);
  CHECK(diff / total <= 0.05);
}

TEST_CASE("run_scene: shadowed scenes within the bound of the same-algorithm reference; the model error reported") {
  for (LightKind kind : {LightKind::kDirectional, LightKind::kSpot, LightKind::kRectangle})
    for (Shading mode : {Shading::kGouraud, Shading::kPhong}) {
      SceneD s = shadow_scene(kind);
      s.shading = mode;
      s.source_path = "shadow_test";
      SceneRun run;
      std::string err;
      REQUIRE_MESSAGE(run_scene(s, RunOptions{}, &run, &err), err);
      std::string why;
      CHECK_MESSAGE(within_bounds(run, &why), why);
      REQUIRE(run.has_ideal);
      MESSAGE("kind ", int(kind), " ", std::string(shading_name(mode)), ": max error ", run.error.max_abs, " LSB (",
              run.ill_conditioned_pixels, " ill-conditioned), model error max ", run.model_error.max_abs, " mean ",
              run.model_error.channel[1].mean_abs, " (g)");
      CHECK(run.ill_conditioned_pixels * 20 < run.error.pixels_compared);
    }
}
