// SPDX-License-Identifier: MIT
// Scene loading: bundled scenes, primitives, OBJ/MTL, transforms and the benchmark scene.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fixed_scene.hpp"
#include "host_math.hpp"
#include "obj_load.hpp"
#include "primitives.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

namespace fs = std::filesystem;
using namespace fixshade::host;

namespace {

const fs::path kScenes = fs::path(__FILE__).parent_path().parent_path() / "scenes";

SceneD load(const std::string& name) {
  SceneD s;
  std::string err;
  const bool ok = load_scene((kScenes / name).string(), &s, &err);
  INFO(err);
  REQUIRE(ok);
  return s;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("fixshade_test_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// Unit normals; every triangle counter-clockwise seen from where its normals point.
void check_orientation(const MeshD& m) {
  REQUIRE(m.normals.size() == m.positions.size());
  for (const V3& n : m.normals) REQUIRE(std::fabs(length(n) - 1) < 1e-12);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const V3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const V3 n = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
    REQUIRE(dot(cross(b - a, c - a), n) > 0);
  }
}

// Closed and consistently wound: every directed edge appears once, and its reverse once.
void check_closed(const MeshD& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> e;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) ++e[{m.indices[t + size_t(k)], m.indices[t + size_t((k + 1) % 3)]}];
  for (const auto& [edge, n] : e) {
    REQUIRE(n == 1);
    REQUIRE(e.count({edge.second, edge.first}) == 1);
  }
}

}  // namespace

TEST_CASE("scenes: every bundled scene loads, and together they cover the feature list") {
  int count = 0;
  std::set<int> shading, kinds;
  bool blinn = false, phong = false, local = false, infinite = false, eight = false, estimated = false,
       with_normals = false, view_light = false, world_light = false, ortho = false, soft_shadow = false,
       hard_shadow = false;
  double min_n = 1e9, max_n = -1;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".json") continue;
    CAPTURE(e.path());
    const SceneD s = load(e.path().filename().string());
    ++count;
    CHECK(s.width <= 320);
    CHECK(s.height <= 240);
    shading.insert(int(s.shading));
    (s.blinn ? blinn : phong) = true;
    (s.local_viewer ? local : infinite) = true;
    eight = eight || s.lights.size() == 8;
    ortho = ortho || s.camera.orthographic;
    for (const LightD& l : s.lights) {
      kinds.insert(int(l.kind));
      if (l.shadow.enabled) (l.shadow.filter > 0 ? soft_shadow : hard_shadow) = true;
      (l.view_space ? view_light : world_light) = true;
    }
    for (const MeshD& m : s.meshes) {
      (m.normals_estimated ? estimated : with_normals) = true;
      min_n = std::min(min_n, m.material.shininess);
      max_n = std::max(max_n, m.material.shininess);
    }
  }
  CHECK(count >= 7);
  CHECK(shading.size() == 3);
  CHECK(kinds.size() == 5);  // directional, point, spot, rectangle, disc
  CHECK((blinn && phong && local && infinite && eight && estimated && with_normals && view_light && world_light &&
         ortho));
  CHECK(soft_shadow);  // filtered (and, for an area light, PCSS)
  CHECK(hard_shadow);  // one tap
  CHECK(min_n <= 1);
  CHECK(max_n >= 1000);
}

TEST_CASE("primitives: the 32 x 16 sphere has 482 vertices, 960 triangles, unit outward normals") {
  const MeshD m = make_sphere(1, 32, 16);
  CHECK(m.positions.size() == 482);
  CHECK(m.indices.size() == 3 * 960);
  CHECK(sphere_counts(32, 16).vertices == 482);
  CHECK(sphere_counts(32, 16).triangles == 960);
  check_orientation(m);
  check_closed(m);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    CHECK(std::fabs(length(m.positions[i]) - 1) < 1e-12);
    CHECK(length(m.normals[i] - m.positions[i]) < 1e-12);
  }
  const MeshD r = make_sphere(2.5, 7, 3);
  CHECK(r.positions.size() == 7 * 2 + 2);
  check_orientation(r);
  check_closed(r);
}

TEST_CASE("primitives: torus, plane and cube have the stated counts and outward unit normals") {
  const MeshD t = make_torus(1, 0.3, 20, 10);
  CHECK(t.positions.size() == 200);
  CHECK(t.indices.size() == 3 * 400);
  check_orientation(t);
  check_closed(t);
  for (size_t i = 0; i < t.positions.size(); ++i) {
    const V3 p = t.positions[i];
    const V3 c = normalize(V3{p.x, 0, p.z});  // tube centre direction
    CHECK(length(p - (c + 0.3 * t.normals[i])) < 1e-12);
  }
  const MeshD p = make_plane(4, 3);
  CHECK(p.positions.size() == 16);
  CHECK(p.indices.size() == 3 * 18);
  check_orientation(p);
  for (const V3& n : p.normals) CHECK(n.y == 1.0);
  const MeshD c = make_cube(2, 2);
  CHECK(c.positions.size() == 6 * 9);
  CHECK(c.indices.size() == 3 * 6 * 8);
  check_orientation(c);
  for (size_t i = 0; i < c.positions.size(); ++i) CHECK(dot(c.positions[i], c.normals[i]) == doctest::Approx(1.0));
}

TEST_CASE("primitives: area-weighted normal estimation matches the sphere's analytic normals") {
  MeshD m = make_sphere(1, 32, 16);
  const std::vector<V3> exact = m.normals;
  estimate_normals_area(&m);
  CHECK(m.normals_estimated);
  for (size_t i = 0; i < exact.size(); ++i) CHECK(dot(exact[i], m.normals[i]) > 0.998);
}

TEST_CASE("primitives: ear clipping tiles random star-shaped (concave) polygons in any plane exactly") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int trial = 0; trial < 3000; ++trial) {
    const size_t n = 3 + static_cast<size_t>(rng() % 40);
    // Increasing angles with every gap below π, radii in [0.2, 1]: a simple polygon,
    // star-shaped about the origin, counter-clockwise.
    std::vector<double> gap(n), ang(n);
    double total = 0;
    for (double& g : gap) total += g = 0.05 + u01(rng);
    double at = 0, widest = 0;
    for (size_t i = 0; i < n; ++i) {
      ang[i] = at;
      at += gap[i] / total * 2 * kPi;
      widest = std::max(widest, gap[i] / total * 2 * kPi);
    }
    if (widest > 0.9 * kPi) continue;
    // A random orthonormal frame (e1, e2, normal) to put the polygon in a random plane.
    const V3 nrm = normalize(V3{u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5});
    const V3 e1 = normalize(cross(nrm, std::fabs(nrm.x) < 0.5 ? V3{1, 0, 0} : V3{0, 1, 0})), e2 = cross(nrm, e1);
    const V3 origin{u01(rng) * 100, u01(rng) * 100, u01(rng) * 100};
    std::vector<V3> p(n);
    double area = 0;
    std::vector<double> x(n), y(n);
    for (size_t i = 0; i < n; ++i) {
      const double r = 0.2 + 0.8 * u01(rng);
      x[i] = r * std::cos(ang[i]);
      y[i] = r * std::sin(ang[i]);
      p[i] = origin + x[i] * e1 + y[i] * e2;
    }
    for (size_t i = 0; i < n; ++i) area += 0.5 * (x[i] * y[(i + 1) % n] - x[(i + 1) % n] * y[i]);
    std::vector<uint32_t> t;
    triangulate_polygon(p.data(), n, &t);
    CAPTURE(trial);
    REQUIRE(t.size() == 3 * (n - 2));
    double sum = 0;
    for (size_t k = 0; k < t.size(); k += 3) {
      const double a = 0.5 * dot(cross(p[t[k + 1]] - p[t[k]], p[t[k + 2]] - p[t[k]]), nrm);
      REQUIRE(a > -1e-12);  // the polygon's winding: no triangle folds over another
      sum += a;
    }
    REQUIRE(sum == doctest::Approx(area).epsilon(1e-9));
  }
}

TEST_CASE("benchmark scene: the numbers of the benchmark frame") {
  const SceneD s = load("benchmark.json");
  CHECK(s.width == 320);
  CHECK(s.height == 240);
  CHECK(!s.camera.orthographic);
  CHECK(s.camera.fov_x_deg == 90);
  CHECK(s.camera.eye.z == 2);
  CHECK(length(s.camera.target) == 0);
  CHECK(s.cull_back);
  CHECK(s.shading == Shading::kGouraud);
  CHECK(s.blinn);
  CHECK(!s.local_viewer);
  REQUIRE(s.lights.size() == 1);
  const LightD& l = s.lights[0];
  CHECK(l.kind == LightKind::kDirectional);
  CHECK(l.view_space);
  CHECK(length(l.direction - normalize(V3{-1, 1, 1})) < 1e-15);
  REQUIRE(s.meshes.size() == 1);
  const MeshD& m = s.meshes[0];
  CHECK(m.positions.size() == 482);
  CHECK(m.indices.size() == 3 * 960);
  CHECK(m.material.shininess == 32);
  // At every vertex (eye space = world rotated by nothing here: the view is a translation),
  // the lighting formula gives ambient 0.1·C + Lambert 0.7·C·(n·l) + 0.5·(n·h)^32.
  const V3 C{0.85, 0.55, 0.25};
  const V3 h = normalize(l.direction + V3{0, 0, 1});
  for (const V3& n : m.normals) {
    const double nl = std::max(0.0, dot(n, l.direction)), nh = std::max(0.0, dot(n, h));
    const double sp = nl > 0 ? std::pow(nh, m.material.shininess) : 0;
    const V3 got = mul(m.material.ambient, s.global_ambient) + mul(m.material.ambient, l.ambient) +
                   nl * mul(m.material.diffuse, l.diffuse) + sp * mul(m.material.specular, l.specular);
    const V3 want = 0.1 * C + (0.7 * nl) * C + V3{0.5, 0.5, 0.5} * sp;
    CHECK(length(got - want) < 1e-12);
  }
}

TEST_CASE("OBJ: a file without normals gets area-weighted estimated normals pointing outward") {
  const SceneD s = load("obj_vase.json");
  REQUIRE(s.meshes.size() == 1);
  const MeshD& m = s.meshes[0];
  CHECK(m.normals_estimated);
  CHECK(m.positions.size() == 24 * 12 + 2);
  CHECK(m.indices.size() == 3 * (24 + 24 * 11 * 2 + 24));  // quads triangulated
  check_orientation(m);
  check_closed(m);
  CHECK(m.material.shininess == 24);  // the scene's material override
  for (const V3& p : m.positions)
    if (p.x != 0 || p.z != 0) CHECK(std::hypot(p.x, p.z) > 0.1);
}

TEST_CASE("OBJ: a file with normals and an MTL keeps its normals and maps Ka Kd Ks Ke Ns per material") {
  const SceneD s = load("obj_mushroom.json");
  REQUIRE(s.meshes.size() == 2);
  const MeshD& cap = s.meshes[0];
  const MeshD& stem = s.meshes[1];
  CHECK(cap.name.find("cap") != std::string::npos);
  CHECK(stem.name.find("stem") != std::string::npos);
  CHECK(!cap.normals_estimated);
  CHECK(!stem.normals_estimated);
  CHECK(cap.material.ambient.x == doctest::Approx(0.60));
  CHECK(cap.material.diffuse.y == doctest::Approx(0.12));
  CHECK(cap.material.specular.z == doctest::Approx(0.60));
  CHECK(cap.material.shininess == 60);
  CHECK(stem.material.emission.x == doctest::Approx(0.05));
  CHECK(stem.material.shininess == 5);
  check_orientation(cap);
  check_orientation(stem);
  CHECK(cap.indices.size() / 3 + stem.indices.size() / 3 == 480);
}

TEST_CASE("OBJ: quads are split, Ns is rounded, an override replaces only the keys it names") {
  write_temp("m.mtl", "newmtl a\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7 0.8 0.9\nNs 96.078431\n");
  const std::string obj =
      write_temp("quad.obj", "mtllib fixshade_test_m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl a\nf 1 2 3 4\n");
  std::vector<MeshD> ms;
  std::string err;
  REQUIRE(load_obj(obj, &ms, &err));
  REQUIRE(ms.size() == 1);
  CHECK(ms[0].indices.size() == 6);
  CHECK(ms[0].material.shininess == 96);
  CHECK(ms[0].material.ambient.z == doctest::Approx(0.3));
  CHECK(ms[0].normals_estimated);
  for (const V3& n : ms[0].normals) CHECK(n.z == doctest::Approx(1.0));

  const std::string scene = write_temp("quad.json", R"({"camera": {"eye": [0.5, 0.5, 3], "target": [0.5, 0.5, 0]},
        "meshes": [{"obj": "fixshade_test_quad.obj", "material": {"shininess": 7}}]})");
  SceneD s;
  INFO(err);
  REQUIRE(load_scene(scene, &s, &err));
  REQUIRE(s.meshes.size() == 1);
  CHECK(s.meshes[0].material.shininess == 7);
  CHECK(s.meshes[0].material.diffuse.y == doctest::Approx(0.5));  // still the MTL's Kd
  for (const char* f : {"m.mtl", "quad.obj", "quad.json"})
    fs::remove(fs::temp_directory_path() / (std::string("fixshade_test_") + f));
}

TEST_CASE("scene: transforms apply scale, then rotations in order, then translate") {
  const std::string scene = write_temp("xf.json", R"({
    "camera": {"eye": [0, 0, 30]},
    "meshes": [{"primitive": "plane", "transform": {
      "scale": [2, 1, 1],
      "rotate": [{"axis": [0, 0, 1], "deg": 90}, {"axis": [1, 0, 0], "deg": 90}],
      "translate": [0, 0, 5]}}]})");
  SceneD s;
  std::string err;
  INFO(err);
  REQUIRE(load_scene(scene, &s, &err));
  // (1, 0, 0) → scale (2, 0, 0) → about z (0, 2, 0) → about x (0, 0, 2) → translate (0, 0, 7)
  const V3 p = transform_point(s.meshes[0].model, V3{1, 0, 0});
  CHECK(length(p - V3{0, 0, 7}) < 1e-12);
  fs::remove(scene);
}

TEST_CASE("scene: defaults apply and the background becomes RGB565 with rounding") {
  const std::string scene = write_temp("defaults.json", R"({"camera": {}, "background": [1, 0.5, 0],
    "meshes": [{"primitive": "cube"}]})");
  SceneD s;
  std::string err;
  INFO(err);
  REQUIRE(load_scene(scene, &s, &err));
  CHECK(s.width == 320);
  CHECK(s.height == 240);
  CHECK(s.shading == Shading::kGouraud);
  CHECK(s.cull_back);
  CHECK(s.lights.empty());
  CHECK(s.clear_color == ((31 << 11) | (32 << 5)));  // round(63·0.5) = 32 (31.5 rounds up)
  CHECK(s.meshes[0].positions.size() == 24);
  CHECK(rgb565_of(1, 1, 1) == 0xFFFF);
  fs::remove(scene);
}

TEST_CASE("fixed scene: the benchmark quantises to one draw with the exact 90 degree angle") {
  const SceneD s = load("benchmark.json");
  FixedScene f;
  std::string err;
  INFO(err);
  REQUIRE(make_fixed_scene(s, &f, &err));
  CHECK(f.fov_x.units == 16384);
  CHECK(f.snapped.camera.fov_x_deg == 90.0);
  REQUIRE(f.draws.size() == 1);
  REQUIRE(f.lights.size() == 1);
  const fixshade::DrawCall& d = f.draws[0];
  CHECK(d.mesh == &f.meshes[0].mesh);
  CHECK(d.camera == &f.camera);
  CHECK(d.lighting.lights == f.lights.data());
  CHECK(d.lighting.light_count == 1);
  CHECK(d.mesh->vertex_count == 482);
  CHECK(d.mesh->triangle_count == 960);
  CHECK(d.mesh->material.shininess == 32);
  CHECK(d.mesh->material.diffuse.r.raw() == std::lround(0.595 * 65536));
  CHECK(d.options.shading == fixshade::ShadingMode::kGouraud);
  CHECK(d.options.cull_back);
  const int16_t c = static_cast<int16_t>(std::lround(16384 / std::sqrt(3.0)));  // 9459
  CHECK(f.lights[0].direction.x.raw() == -c);
  CHECK(f.lights[0].direction.y.raw() == c);
  CHECK(f.lights[0].direction.z.raw() == c);
  CHECK(f.global_ambient.r.raw() == std::lround(0.1 * 65536));
  CHECK(f.view_d[2][3] == doctest::Approx(-2.0));
}

TEST_CASE("fixed scene: every bundled scene quantises, world lights land in eye space") {
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".json") continue;
    CAPTURE(e.path());
    const SceneD s = load(e.path().filename().string());
    FixedScene f;
    std::string err;
    INFO(err);
    REQUIRE(make_fixed_scene(s, &f, &err));
    CHECK(f.draws.size() == s.meshes.size());
    M4 view{};
    REQUIRE(m4_look_at(f.snapped.camera.eye, f.snapped.camera.target, f.snapped.camera.up, &view));
    for (size_t i = 0; i < s.lights.size(); ++i) {
      CHECK(f.snapped.lights[i].view_space);
      if (s.lights[i].kind != LightKind::kDirectional && !s.lights[i].view_space)
        CHECK(length(f.snapped.lights[i].position - transform_point(view, s.lights[i].position)) < 1e-4);
    }
  }
}

namespace {

// The scene of one OBJ face seen from +z by an orthographic camera, 200 × 200 pixels for
// [cx − h, cx + h] × [cy − h, cy + h], both faces drawn (cull none).
std::string face_scene(const std::string& obj_name, double cx, double cy, double h) {
  const std::string c = std::to_string(cx) + ", " + std::to_string(cy);
  return write_temp(obj_name + ".json", R"({"size": [200, 200], "cull": "none", "ambient": 1,
    "camera": {"eye": [)" + c + R"(, 5], "target": [)" +
                                            c + R"(, 0], "ortho_half_width": )" + std::to_string(h) + R"(},
    "meshes": [{"obj": "fixshade_test_)" + obj_name +
                                            R"("}]})");
}

// Signed area of triangle (a, b, c) projected on the plane with unit normal n.
double projected_area(V3 a, V3 b, V3 c, V3 n) {
  return 0.5 * dot(cross(b - a, c - a), n);
}

}  // namespace

TEST_CASE("OBJ: a concave (arrow-shaped) quad is ear-clipped: every pixel covered once, the notch empty") {
  // A(0,0) B(6,2) C(0,4) D(1,2), counter-clockwise, reflex at D: the polygon is the
  // triangle ABC without the notch ACD. Splitting along the shorter diagonal AC (or a fan
  // from A) draws ABC and, over it, ACD; the only right split is along BD.
  write_temp("arrow.obj", "v 0 0 0\nv 6 2 0\nv 0 4 0\nv 1 2 0\nf 1 2 3 4\n");
  SceneD s;
  std::string err;
  INFO(err);
  REQUIRE(load_scene(face_scene("arrow.obj", 3, 2, 3.5), &s, &err));
  REQUIRE(s.meshes.size() == 1);
  CHECK(s.meshes[0].indices.size() == 6);
  SceneRun run;
  REQUIRE(run_scene(s, {}, &run, &err));
  CHECK(run.fixed.overdraw_total == 0);
  CHECK(run.coverage_mismatches == 0);
  // Area 10 at 200/7 pixels per unit: 8163 pixels, up to about the perimeter in pixels off.
  CHECK(std::abs(static_cast<int64_t>(run.fixed.total.pixels_covered) - 8163) < 300);
  // The notch: (0.3, 2) is pixel (22, 100), outside the polygon; (2, 2) is pixel (71, 100), inside.
  CHECK(run.fixed.depth[100 * 200 + 22] == fixshade::kDepthClear);
  CHECK(run.fixed.depth[100 * 200 + 71] != fixshade::kDepthClear);
  for (const char* f : {"arrow.obj", "arrow.obj.json"})
    fs::remove(fs::temp_directory_path() / (std::string("fixshade_test_") + f));
}

TEST_CASE("OBJ: a concave non-planar hexagon is triangulated in its best-fit plane, without overlap") {
  // A hexagon in z = 0, reflex at (0, 0) and (1, 1), whose first vertex is lifted to
  // z = 0.8: the first corner's plane (which picks tinyobjloader's projection) is nearly
  // perpendicular to the polygon's.
  write_temp("bent.obj", "v -0.3 -0.3 0.8\nv 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 1 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
  std::vector<MeshD> ms;
  std::string err;
  INFO(err);
  REQUIRE(load_obj((fs::temp_directory_path() / "fixshade_test_bent.obj").string(), &ms, &err));
  REQUIRE(ms.size() == 1);
  const MeshD& m = ms[0];
  REQUIRE(m.indices.size() == 3 * 4);
  // Newell normal of the polygon, as a reference.
  const V3 p[6] = {{-0.3, -0.3, 0.8}, {0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 1, 0}, {0, 2, 0}};
  V3 n{};
  for (int i = 0; i < 6; ++i) {
    const V3 a = p[i], b = p[(i + 1) % 6];
    n = n + V3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  n = normalize(n);
  double poly = 0;
  for (int i = 1; i + 1 < 6; ++i) poly += projected_area(p[0], p[i], p[i + 1], n);
  double sum = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const double a =
        projected_area(m.positions[m.indices[t]], m.positions[m.indices[t + 1]], m.positions[m.indices[t + 2]], n);
    CHECK(a > 0);  // every triangle keeps the polygon's winding, so none folds over another
    sum += a;
  }
  CHECK(sum == doctest::Approx(poly).epsilon(1e-12));  // and together they tile it exactly
  SceneD s;
  REQUIRE(load_scene(face_scene("bent.obj", 1, 1, 2), &s, &err));
  SceneRun run;
  REQUIRE(run_scene(s, {}, &run, &err));
  CHECK(run.fixed.overdraw_total == 0);
  for (const char* f : {"bent.obj", "bent.obj.json"})
    fs::remove(fs::temp_directory_path() / (std::string("fixshade_test_") + f));
}

TEST_CASE("work budget: a run over any budget is refused before rendering, naming the budget and its option") {
  const SceneD s = load("benchmark.json");  // 1 draw, 960 triangles, 320 x 240
  WorkEstimate w;
  std::string err;
  REQUIRE(check_work(s, WorkBudget{}, &w, &err));
  CHECK(w.draws == 1);
  CHECK(w.triangles == 960);
  CHECK(w.pixel_draws == 320 * 240);
  // The fragment estimate bounds what the library rasterises (its boxes hold every covered pixel).
  SceneRun run;
  REQUIRE(run_scene(s, {}, &run, &err));
  CHECK(w.fragments >= run.fixed.total.pixels_covered);
  CHECK(w.fragments < 8 * run.fixed.total.pixels_covered);
  struct Case {
    WorkBudget budget;
    const char* option;
  } cases[] = {{{959, WorkBudget{}.pixel_draws, WorkBudget{}.fragments}, "--max-triangles"},
               {{WorkBudget{}.triangles, 320 * 240 - 1, WorkBudget{}.fragments}, "--max-pixel-draws"},
               {{WorkBudget{}.triangles, WorkBudget{}.pixel_draws, w.fragments - 1}, "--max-fragments"}};
  for (const Case& c : cases) {
    CAPTURE(c.option);
    CHECK_FALSE(check_work(s, c.budget, nullptr, &err));
    CAPTURE(err);
    CHECK(err.find("benchmark.json") != std::string::npos);
    CHECK(err.find("work budget") != std::string::npos);
    CHECK(err.find(c.option) != std::string::npos);
  }
  // Triangles are counted while loading, so a huge scene is refused before it is in memory:
  // at the mesh entry that passes the budget.
  const std::string big = write_temp("budget.json", R"({"camera": {}, "meshes": [
    {"primitive": "sphere", "slices": 200, "stacks": 100},
    {"primitive": "sphere", "slices": 200, "stacks": 100}]})");
  SceneD b;
  WorkBudget small;
  small.triangles = 50000;  // one sphere has 39600
  CHECK_FALSE(load_scene(big, &b, &err, small));
  CAPTURE(err);
  CHECK(err.find("budget.json, line 3: meshes[1]") != std::string::npos);
  CHECK(err.find("--max-triangles") != std::string::npos);
  CHECK(load_scene(big, &b, &err));
  fs::remove(big);
}

TEST_CASE("OBJ as a scene: framed by a default camera fitted to its bounds, lit by a headlight") {
  SceneD s;
  std::string err;
  INFO(err);
  REQUIRE(load_obj_scene((kScenes / "vase.obj").string(), &s, &err));
  CHECK(s.name == "vase");
  CHECK(s.width == 320);
  CHECK(s.height == 240);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].kind == LightKind::kDirectional);
  CHECK(s.lights[0].view_space);
  CHECK(s.lights[0].direction.z == 1.0);
  // Centred at the origin, half diagonal in (0.5, 1], by a power-of-two scale (exact in Q16.16).
  V3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const MeshD& m : s.meshes)
    for (const V3& p : m.positions) {
      const V3 w = transform_point(m.model, p);
      lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
      hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
  CHECK(length(0.5 * (lo + hi)) < 1e-12);
  const double r = 0.5 * length(hi - lo);
  CHECK(r > 0.5);
  CHECK(r <= 1.0);
  const double k = s.meshes[0].model[0][0];
  CHECK(std::exp2(std::round(std::log2(k))) == k);
  // On screen: inside the frame with a margin, centred, and large.
  SceneRun run;
  REQUIRE(run_scene(s, {}, &run, &err));
  int x0 = 320, x1 = -1, y0 = 240, y1 = -1;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      if (run.fixed.depth[static_cast<size_t>(y) * 320 + static_cast<size_t>(x)] != fixshade::kDepthClear) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  CHECK(x0 > 0);
  CHECK(y0 > 0);
  CHECK(x1 < 319);
  CHECK(y1 < 239);
  CHECK(std::abs((x0 + x1) - 319) < 8);
  CHECK(std::abs((y0 + y1) - 239) < 8);
  CHECK(y1 - y0 > 240 / 2);
  CHECK(run.error.max_abs <= 1);
  // A file with no extent is refused, naming it.
  const std::string flat = write_temp("point.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n");
  CHECK_FALSE(load_obj_scene(flat, &s, &err));
  CHECK(err.find("fixshade_test_point.obj") != std::string::npos);
  fs::remove(flat);
}
