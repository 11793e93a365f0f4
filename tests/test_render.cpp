// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fixshade/render.hpp"
#include "test_meshes.hpp"

using namespace fixshade;
using fixshade::testing::q14;
using fixshade::testing::q16;

namespace {

struct Frame {
  int32_t w, h;
  std::vector<uint16_t> color, depth;
  Frame(int32_t w_, int32_t h_)
      : w(w_), h(h_), color(static_cast<size_t>(w_ * h_), 0), depth(static_cast<size_t>(w_ * h_), kDepthClear) {}
  Target target() {
    Target t;
    t.color = {color.data(), w, h, w};
    t.depth = {depth.data(), w, h, w};
    t.frame_width = w;
    t.frame_height = h;
    return t;
  }
};

// A mesh over caller-owned arrays.
Mesh mesh_of(const Vec3q* pos, const Vec3u* nor, const uint16_t* idx, uint16_t vertices, uint16_t triangles) {
  Mesh m;
  m.positions = pos;
  m.normals = nor;
  m.indices = idx;
  m.vertex_count = vertices;
  m.triangle_count = triangles;
  return m;
}

// A Gouraud draw of mesh seen by cam, lit by one light and a white global ambient.
DrawCall lit_call(const Mesh* mesh, const Camera* cam, const Light* light) {
  DrawCall call;
  call.mesh = mesh;
  call.camera = cam;
  call.lighting.global_ambient = rgb_ratio(1, 1, 1, 1);
  call.lighting.lights = light;
  call.lighting.light_count = 1;
  return call;
}

struct Scene {
  testing::OwnedMesh owned;
  Mesh mesh;
  Camera cam;
  Light light;
  DrawCall call;
  std::vector<PreparedVertex> scratch;

  explicit Scene(ShadingMode mode, int32_t w = 160, int32_t h = 120, double eye_z = 2.0) {
    owned = testing::uv_sphere(1.0, 32, 16);
    mesh = owned.mesh();
    mesh.material.ambient = rgb_ratio(85, 55, 25, 1000);
    mesh.material.diffuse = rgb_ratio(595, 385, 175, 1000);
    mesh.material.specular = rgb_ratio(5, 5, 5, 10);
    mesh.material.shininess = 32;
    REQUIRE(look_at({q16(0), q16(0), q16(eye_z)}, {}, {q16(0), q16(1), q16(0)}, &cam.view) == Status::kOk);
    REQUIRE(perspective(Angle::degrees(90), w, h, q16(0.1), q16(10), &cam.projection) == Status::kOk);
    light.type = LightType::kDirectional;
    const double s = 0.57735026918962576;
    light.direction = {q14(-s), q14(s), q14(s)};
    light.diffuse = rgb_ratio(1, 1, 1, 1);
    light.specular = rgb_ratio(1, 1, 1, 1);
    call = lit_call(&mesh, &cam, &light);
    call.options.shading = mode;
    scratch.resize(mesh.vertex_count);
  }
  Status draw(Frame& f, DrawStats* st = nullptr) {
    return fixshade::draw(call, f.target(), scratch.data(), static_cast<uint32_t>(scratch.size()), st);
  }
};

}  // namespace

TEST_CASE("render: the benchmark sphere draws, covering about a third of the frame") {
  Scene s(ShadingMode::kGouraud, 320, 240);
  Frame f(320, 240);
  DrawStats st;
  REQUIRE(s.draw(f, &st) == Status::kOk);
  CHECK(st.triangles_in == 960);
  CHECK(st.pixels_covered > 20000);
  CHECK(st.pixels_covered < 35000);
  // Centre pixel is lit and orange-ish: red > green > blue.
  const uint16_t c = f.color[static_cast<size_t>(120 * 320 + 160)];
  CHECK((c >> 11) > 10);
  CHECK(((c >> 5) & 63) / 2 < (c >> 11) + 1);
}

TEST_CASE("render: a closed sphere with back faces culled covers each pixel at most once") {
  for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    Scene s(mode);
    Frame f(160, 120);
    std::vector<uint8_t> counts(160 * 120, 0);
    s.call.options.coverage_counts = counts.data();
    REQUIRE(s.draw(f) == Status::kOk);
    int covered = 0;
    for (uint8_t c : counts) {
      CHECK(c <= 1);
      covered += c;
    }
    CHECK(covered > 3000);
  }
}

TEST_CASE("render: banded rendering is bit-identical to a full-frame render") {
  for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    Scene s(mode);
    Frame full(160, 120);
    REQUIRE(s.draw(full) == Status::kOk);
    for (int32_t band_h : {1, 7, 16, 40}) {
      Prepared p;
      REQUIRE(prepare(s.call, 160, 120, s.scratch.data(), static_cast<uint32_t>(s.scratch.size()), &p) == Status::kOk);
      std::vector<uint16_t> out(160 * 120, 0);
      std::vector<uint16_t> bc(static_cast<size_t>(160 * band_h)), bd(static_cast<size_t>(160 * band_h));
      for (int32_t y0 = 0; y0 < 120; y0 += band_h) {
        const int32_t hh = (y0 + band_h <= 120) ? band_h : 120 - y0;
        Target t;
        t.color = {bc.data(), 160, hh, 160};
        t.depth = {bd.data(), 160, hh, 160};
        t.color.fill(0);
        t.depth.fill(kDepthClear);
        t.frame_width = 160;
        t.frame_height = 120;
        t.band_y = y0;
        REQUIRE(raster(p, t) == Status::kOk);
        for (int32_t y = 0; y < hh; ++y)
          for (int32_t x = 0; x < 160; ++x)
            out[static_cast<size_t>((y0 + y) * 160 + x)] = bc[static_cast<size_t>(y * 160 + x)];
      }
      CHECK(out == full.color);
    }
  }
}

TEST_CASE("render: lights that contribute nothing are skipped exactly: the frame is the one without them") {
  // A black light, a light whose colour the material zeroes, and a light with only a zero
  // specular term: each is dropped (or its term skipped) by prepare, which must change no pixel.
  for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    Scene s(mode);
    Frame a(160, 120), b(160, 120);
    Light lights[4] = {s.light, {}, {}, {}};
    lights[1].type = LightType::kPoint;  // black
    lights[1].position = {q16(1), q16(1), q16(1)};
    lights[2].type = LightType::kDirectional;  // blue only, on a material without blue specular and diffuse
    lights[2].direction = {q14(0), q14(0), q14(1)};
    lights[2].specular = {Q16_16::zero(), Q16_16::zero(), q16(1)};
    lights[3] = s.light;  // the same light again, black but for a zero-product ambient
    lights[3].diffuse = {};
    lights[3].specular = {};
    lights[3].ambient = {q16(0), q16(0), q16(0)};
    s.mesh.material.specular = {s.mesh.material.specular.r, s.mesh.material.specular.g, Q16_16::zero()};
    REQUIRE(s.draw(a) == Status::kOk);
    s.call.lighting.lights = lights;
    s.call.lighting.light_count = 4;
    REQUIRE(s.draw(b) == Status::kOk);
    CHECK(a.color == b.color);
    CHECK(a.depth == b.depth);
  }
}

TEST_CASE("render: nothing is written outside the target (guard words around both buffers)") {
  const int32_t w = 61, h = 43, stride = 67, guard = 64;
  for (double eye_z : {2.0, 1.05, 0.5, 0.1}) {  // from outside to inside the sphere
    for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
      Scene s(mode, w, h, eye_z);
      s.call.options.cull_back = eye_z > 1.0;
      std::vector<uint16_t> cbuf(static_cast<size_t>(stride * h + 2 * guard), 0xABCD), dbuf(cbuf.size(), 0xABCD);
      Target t;
      t.color = {cbuf.data() + guard, w, h, stride};
      t.depth = {dbuf.data() + guard, w, h, stride};
      t.depth.fill(kDepthClear);
      t.frame_width = w;
      t.frame_height = h;
      REQUIRE(fixshade::draw(s.call, t, s.scratch.data(), static_cast<uint32_t>(s.scratch.size())) == Status::kOk);
      for (int32_t i = 0; i < guard; ++i) {
        CHECK(cbuf[static_cast<size_t>(i)] == 0xABCD);
        CHECK(cbuf[cbuf.size() - 1 - static_cast<size_t>(i)] == 0xABCD);
        CHECK(dbuf[static_cast<size_t>(i)] == 0xABCD);
      }
      for (int32_t y = 0; y < h; ++y)
        for (int32_t x = w; x < stride; ++x) {
          CHECK(cbuf[static_cast<size_t>(guard + y * stride + x)] == 0xABCD);
          CHECK(dbuf[static_cast<size_t>(guard + y * stride + x)] == 0xABCD);
        }
    }
  }
}

TEST_CASE(
    "render: Gouraud colours are the same with and without the depth test, inside the frame and across its edges") {
  // With the depth buffer clear every pixel passes the test, so both draws must write the same
  // colours; they take different row loops where the instruction set has its own (x86: a triangle
  // inside [0, width] in x steps its row values along the left edge, one crossing an edge
  // clamps its columns), and the depth-off draw the portable one. Vertices land exactly on the
  // frame's left and right edges, a subpixel either side of them, inside and outside.
  const int32_t w = 64, h = 48;
  Camera cam;
  cam.view = Mat4::identity();
  REQUIRE(orthographic(q16(1), q16(1), q16(-1), q16(1), &cam.projection) == Status::kOk);
  Light light;
  light.type = LightType::kDirectional;
  light.direction = {q14(0), q14(0), q14(1)};
  light.diffuse = rgb_ratio(1, 1, 1, 1);
  light.specular = rgb_ratio(1, 1, 1, 1);
  std::mt19937 rng(1234);
  const auto coord = [&](int k) {
    const int32_t edge = (rng() % 2 == 0 ? -65536 : 65536);
    switch (k % 4) {
      case 0:
        return Q16_16::from_raw(edge);  // exactly on an edge (screen x = 0 or w)
      case 1:
        return Q16_16::from_raw(edge + static_cast<int32_t>(rng() % 3) - 1);  // a hair either side
      case 2:
        return Q16_16::from_raw(static_cast<int32_t>(rng() % 131072) - 65536);  // inside
      default:
        return Q16_16::from_raw(static_cast<int32_t>(rng() % 170000) - 85000);  // inside or out
    }
  };
  int inside = 0, crossing = 0, drawn = 0, differ = 0, shaded = 0;
  for (int n = 0; n < 600; ++n) {
    Vec3q pos[3];
    Vec3u nor[3];
    bool all_in = true;
    for (int k = 0; k < 3; ++k) {
      pos[k] = {coord(static_cast<int>(rng() % 4)), Q16_16::from_raw(static_cast<int32_t>(rng() % 150000) - 75000),
                Q16_16::from_raw(static_cast<int32_t>(rng() % 60000) - 30000)};
      all_in = all_in && pos[k].x.raw() >= -65536 && pos[k].x.raw() <= 65536;
      const double a = static_cast<double>(rng() % 1000) / 1000.0 - 0.5,
                   b = static_cast<double>(rng() % 1000) / 1000.0 - 0.5;
      const double c = std::sqrt(1.0 - a * a - b * b);
      nor[k] = {q14(a), q14(b), q14(c)};
    }
    const uint16_t idx[3] = {0, 1, 2};
    Mesh m = mesh_of(pos, nor, idx, 3, 1);
    m.material.ambient = rgb_ratio(1, 1, 1, 10);
    m.material.diffuse = rgb_ratio(7, 5, 3, 10);
    m.material.specular = rgb_ratio(1, 1, 1, 2);
    m.material.shininess = 16;
    DrawCall call = lit_call(&m, &cam, &light);
    call.options.cull_back = false;
    Frame tested(w, h), untested(w, h);
    PreparedVertex scratch[3];
    DrawStats st;
    REQUIRE(fixshade::draw(call, tested.target(), scratch, 3, &st) == Status::kOk);
    call.options.depth_test = false;
    REQUIRE(fixshade::draw(call, untested.target(), scratch, 3, nullptr) == Status::kOk);
    if (st.pixels_covered == 0) continue;
    ++drawn;
    (all_in ? inside : crossing) += 1;
    differ += tested.color != untested.color;
    uint16_t lo = 0xFFFF, hi = 0;
    for (uint16_t c : tested.color)
      if (c != 0) lo = c < lo ? c : lo, hi = c > hi ? c : hi;
    shaded += lo != hi;  // the colour varies across the triangle
  }
  CHECK(inside > 50);
  CHECK(crossing > 50);
  CHECK(drawn > 400);
  CHECK(shaded > 300);
  CHECK(differ == 0);
}

TEST_CASE("render: a triangle crossing the near plane is clipped, not dropped") {
  // One big floor triangle passing under and behind the camera.
  std::vector<Vec3q> pos = {{q16(-5), q16(-1), q16(5)}, {q16(5), q16(-1), q16(5)}, {q16(0), q16(-1), q16(-20)}};
  std::vector<Vec3u> nor(3, Vec3u{q14(0), q14(1), q14(0)});
  std::vector<uint16_t> idx = {0, 1, 2};
  Mesh m = mesh_of(pos.data(), nor.data(), idx.data(), 3, 1);
  m.material.ambient = rgb_ratio(1, 1, 1, 1);
  Camera cam;
  REQUIRE(look_at({}, {q16(0), q16(0), q16(-1)}, {q16(0), q16(1), q16(0)}, &cam.view) == Status::kOk);
  REQUIRE(perspective(Angle::degrees(90), 64, 48, q16(0.1), q16(100), &cam.projection) == Status::kOk);
  DrawCall call;
  call.mesh = &m;
  call.camera = &cam;
  call.lighting.global_ambient = rgb_ratio(1, 1, 1, 1);
  Frame f(64, 48);
  std::vector<PreparedVertex> scratch(3);
  DrawStats st;
  REQUIRE(fixshade::draw(call, f.target(), scratch.data(), 3, &st) == Status::kOk);
  CHECK(st.triangles_clipped == 1);
  // The floor fills the bottom rows (the part nearest the eye, which clipping produced) and
  // nothing appears above the horizon.
  int upper = 0, bottom = 0;
  for (int32_t y = 0; y < 48; ++y)
    for (int32_t x = 0; x < 64; ++x) {
      const bool lit = f.color[static_cast<size_t>(y * 64 + x)] != 0;
      if (y < 24) upper += lit ? 1 : 0;
      if (y >= 44) bottom += lit ? 1 : 0;
    }
  CHECK(upper == 0);
  CHECK(bottom == 64 * 4);
}

TEST_CASE("render: bad input gets a status, never a crash") {
  Scene s(ShadingMode::kGouraud);
  Frame f(160, 120);
  CHECK(fixshade::draw(s.call, f.target(), s.scratch.data(), 10) == Status::kScratchTooSmall);
  Target t = f.target();
  t.color.stride = 3;
  CHECK(fixshade::draw(s.call, t, s.scratch.data(), 482) == Status::kBadBuffer);
  t = f.target();
  t.band_y = 5;
  CHECK(fixshade::draw(s.call, t, s.scratch.data(), 482) == Status::kBufferMismatch);
  std::vector<uint16_t> bad_idx(s.owned.indices);
  bad_idx[7] = 9999;
  s.mesh.indices = bad_idx.data();
  CHECK(fixshade::draw(s.call, f.target(), s.scratch.data(), 482) == Status::kBadMesh);
  s.mesh.indices = s.owned.indices.data();
  DrawCall none = s.call;
  none.mesh = nullptr;
  CHECK(fixshade::draw(none, f.target(), s.scratch.data(), 482) == Status::kBadMesh);
}

TEST_CASE("camera: a degenerate camera is rejected with a clear status") {
  Mat4 m;
  CHECK(look_at({q16(1), q16(2), q16(3)}, {q16(1), q16(2), q16(3)}, {q16(0), q16(1), q16(0)}, &m) ==
        Status::kDegenerateCamera);
  CHECK(look_at({q16(0), q16(0), q16(3)}, {}, {q16(0), q16(0), q16(1)}, &m) == Status::kDegenerateCamera);
  CHECK(look_at({q16(0), q16(0), q16(3)}, {}, {}, &m) == Status::kDegenerateCamera);
  CHECK(perspective(Angle::degrees(0), 10, 10, q16(0.1), q16(1), &m) == Status::kBadProjection);
  CHECK(perspective(Angle::degrees(180), 10, 10, q16(0.1), q16(1), &m) == Status::kBadProjection);
  CHECK(perspective(Angle::degrees(60), 10, 10, q16(1), q16(1), &m) == Status::kBadProjection);
  CHECK(perspective(Angle::degrees(60), 10, 10, q16(-1), q16(1), &m) == Status::kBadProjection);
  CHECK(orthographic(q16(1), q16(0), q16(0), q16(1), &m) == Status::kBadProjection);
}
