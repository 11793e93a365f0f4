// SPDX-License-Identifier: MIT
// Numerically hard cases (docs/hard-cases.md): each TEST_CASE holds one promise listed in
// docs/hard-cases.md. Host-side test code: double is allowed here, never in lib/.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fixshade/camera.hpp"
#include "fixshade/internal/clip.hpp"
#include "fixshade/internal/math.hpp"
#include "fixshade/internal/pow.hpp"
#include "fixshade/internal/raster.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/render.hpp"
#include "raster_reference.hpp"
#include "test_meshes.hpp"

using namespace fixshade;
using fixshade::testing::q14;
using fixshade::testing::q16;

namespace {

// A frame with guard words around both buffers and between rows (stride > width).
struct Frame {
  static constexpr uint16_t kGuard = 0xA5C3;
  static constexpr int32_t kPad = 32;
  int32_t w, h, stride;
  std::vector<uint16_t> color, depth;
  Frame(int32_t w_, int32_t h_)
      : w(w_),
        h(h_),
        stride(w_ + 5),
        color(static_cast<size_t>(stride * h + 2 * kPad), kGuard),
        depth(color.size(), kGuard) {
    clear();
  }
  void clear() {
    cview().fill(0);
    dview().fill(kDepthClear);
  }
  ColorView cview() { return {color.data() + kPad, w, h, stride}; }
  DepthView dview() { return {depth.data() + kPad, w, h, stride}; }
  Target target() { return {cview(), dview(), w, h, 0}; }
  uint16_t c(int32_t x, int32_t y) { return cview().row(y)[x]; }
  uint16_t z(int32_t x, int32_t y) { return dview().row(y)[x]; }
  // True when no word outside the views was written.
  bool guards_intact() const {
    for (size_t i = 0; i < color.size(); ++i) {
      const bool inside = i >= size_t{kPad} && i < size_t{kPad} + size_t(stride * h) && int32_t(i - kPad) % stride < w;
      if (!inside && (color[i] != kGuard || depth[i] != kGuard)) return false;
    }
    return true;
  }
  int written() {
    int n = 0;
    for (int32_t y = 0; y < h; ++y)
      for (int32_t x = 0; x < w; ++x) n += z(x, y) != kDepthClear ? 1 : 0;
    return n;
  }
};

// One draw: a mesh owned here, a camera, lights; defaults give a lit white mesh.
struct Draw {
  testing::OwnedMesh owned;
  Mesh mesh;
  Camera cam;
  std::vector<Light> lights;
  DrawCall call;
  std::vector<PreparedVertex> scratch;
  std::vector<uint8_t> counts;

  Draw() {
    mesh.material.ambient = rgb_ratio(1, 1, 1, 1);
    mesh.material.diffuse = rgb_ratio(1, 1, 1, 1);
    call.lighting.global_ambient = rgb_ratio(1, 1, 1, 5);
    look(0, 0, 3, 0, 0, 0);
    project(60, 64, 48, 0.1, 100);
  }
  void look(double ex, double ey, double ez, double tx, double ty, double tz) {
    REQUIRE(look_at({q16(ex), q16(ey), q16(ez)}, {q16(tx), q16(ty), q16(tz)}, {q16(0), q16(1), q16(0)}, &cam.view) ==
            Status::kOk);
  }
  void project(int deg, int32_t w, int32_t h, double n, double f) {
    REQUIRE(perspective(Angle::degrees(deg), w, h, q16(n), q16(f), &cam.projection) == Status::kOk);
  }
  void set_mesh(testing::OwnedMesh m) {
    const Material keep = mesh.material;
    owned = std::move(m);
    mesh = owned.mesh();
    mesh.material = keep;
  }
  Status draw(Frame& f, DrawStats* st = nullptr) {
    mesh.positions = owned.positions.data();
    mesh.normals = owned.normals.empty() ? nullptr : owned.normals.data();
    mesh.indices = owned.indices.data();
    mesh.vertex_count = static_cast<uint16_t>(owned.positions.size());
    mesh.triangle_count = static_cast<uint16_t>(owned.indices.size() / 3);
    call.mesh = &mesh;
    call.camera = &cam;
    call.lighting.lights = lights.data();
    call.lighting.light_count = static_cast<uint8_t>(lights.size());
    scratch.assign(owned.positions.size() + 1, PreparedVertex{});
    counts.assign(static_cast<size_t>(f.w * f.h), 0);
    call.options.coverage_counts = counts.data();
    return fixshade::draw(call, f.target(), scratch.data(), static_cast<uint32_t>(scratch.size()), st);
  }
};

testing::OwnedMesh triangle(Vec3q a, Vec3q b, Vec3q c) {
  testing::OwnedMesh m;
  m.positions = {a, b, c};
  m.indices = {0, 1, 2};
  return m;
}

}  // namespace

TEST_CASE("mat: products at the Q16.16 limits saturate, they never wrap (no int64 overflow)") {
  // Σ of three products of two int32 reaches 3·2^62: past int64 unless split.
  Mat4 m{};
  for (auto& row : m.m)
    for (auto& e : row) e = Q16_16::max();
  const Vec3q p{Q16_16::max(), Q16_16::max(), Q16_16::max()};
  const Vec4q r = transform_point(m, p);
  CHECK(r.x == Q16_16::max());
  CHECK(r.w == Q16_16::max());
  const Vec3q d = transform_dir(m, p);
  CHECK(d.x == Q16_16::max());
  const Vec3q n{Q16_16::min(), Q16_16::min(), Q16_16::min()};
  CHECK(transform_point(m, n).y == Q16_16::min());
  CHECK(transform_dir(m, n).z == Q16_16::min());
  Mat4 mn{};
  for (auto& row : mn.m)
    for (auto& e : row) e = Q16_16::min();
  CHECK(transform_point(mn, n).x == Q16_16::max());  // 3·2^62 − 2^47: positive, saturated
  const Mat4 sq = mn * mn;                           // four products of 2^62: 2^64
  CHECK(sq.m[0][0] == Q16_16::max());
  CHECK((m * mn).m[3][3] == Q16_16::min());
  // A negative translation is added exactly (no shift of a negative value).
  const Mat4 t = translate({Q16_16::from_int(-3), Q16_16::from_int(-32768), Q16_16::from_raw(-1)});
  const Vec4q o = transform_point(t, {Q16_16::from_int(1), Q16_16::from_int(0), Q16_16::from_raw(0)});
  CHECK(o.x == Q16_16::from_int(-2));
  CHECK(o.y == Q16_16::min());
  CHECK(o.z.raw() == -1);
}

TEST_CASE("render: a vertex with w = 0 (a raw projection matrix) is clipped away, never divided by") {
  Draw d;
  d.set_mesh(triangle({q16(-1), q16(-1), q16(0)}, {q16(1), q16(-1), q16(0)}, {q16(0), q16(1), q16(0)}));
  d.call.options.cull_back = false;
  Frame f(32, 24);
  d.cam.projection = Mat4{};  // every vertex lands on (0, 0, 0, 0)
  CHECK(d.draw(f) == Status::kOk);
  CHECK(f.written() == 0);
  CHECK(f.guards_intact());
  // w = 0 at one vertex only: the triangle is clipped at the near plane, the rest drawn.
  d.cam.projection = Mat4::identity();
  d.cam.projection.m[3][3] = Q16_16::zero();
  d.cam.projection.m[3][1] = q16(1);  // w = y: 0 at y = 0, so the apex has w = 1 and the base w = −1
  d.set_mesh(triangle({q16(-1), q16(0), q16(0)}, {q16(1), q16(0), q16(0)}, {q16(0), q16(1), q16(0)}));
  f.clear();
  CHECK(d.draw(f) == Status::kOk);
  CHECK(f.guards_intact());
}

namespace {
// Screen position in subpixels of an eye-space point under Draw's default 60° camera model:
// the exact double projection, for reference coverage of triangles the pipeline clips.
struct Projector {
  const Camera& cam;
  int32_t w, h;
  void operator()(double x, double y, double z, int64_t* sx, int64_t* sy) const {
    auto e = [&](int r, int c) { return cam.projection.m[r][c].raw() / 65536.0; };
    const double cx = e(0, 0) * x + e(0, 1) * y + e(0, 2) * z + e(0, 3);
    const double cy = e(1, 0) * x + e(1, 1) * y + e(1, 2) * z + e(1, 3);
    const double cw = e(3, 0) * x + e(3, 1) * y + e(3, 2) * z + e(3, 3);
    *sx = std::llround(scanline::kHalf * double(w) * (cx / cw + 1));
    *sy = std::llround(scanline::kHalf * double(h) * (1 - cy / cw));
  }
};
// Pixels where the drawn coverage differs from the exact coverage of the unclipped triangle
// (eye-space vertices, all in front of the eye), by the top-left rule in int64.
int coverage_mismatches(const Draw& d, const Frame& f, const double v[3][3]) {
  const Projector pr{d.cam, f.w, f.h};
  int64_t X[3], Y[3];
  for (int k = 0; k < 3; ++k) pr(v[k][0], v[k][1], v[k][2], &X[k], &Y[k]);
  const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area < 0) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
  }
  int bad = 0;
  for (int32_t py = 0; py < f.h; ++py)
    for (int32_t px = 0; px < f.w; ++px) {
      const int64_t cx = int64_t{px} * scanline::kSubpixel + scanline::kHalf,
                    cy = int64_t{py} * scanline::kSubpixel + scanline::kHalf;
      bool in = area != 0;
      for (int i = 0; i < 3 && in; ++i) {
        const int j = (i + 1) % 3;
        const long double dx = X[j] - X[i], dy = Y[j] - Y[i];
        const long double e = dx * (cy - Y[i]) - dy * (cx - X[i]);
        in = e > 0 || (e == 0 && (dy < 0 || (dy == 0 && dx > 0)));
      }
      bad += (d.counts[static_cast<size_t>(py * f.w + px)] != 0) != in ? 1 : 0;
    }
  return bad;
}
}  // namespace

TEST_CASE("clip: a triangle from beyond the guard band to the far distance keeps its visible part") {
  // One vertex far beyond the left guard plane near the eye, two far away: the guard-band
  // clip distances reach (guard + 1)·2^31 and must not overflow.
  Draw d;
  d.project(90, 64, 48, 0.5, 32000);
  d.look(0, 0, 0, 0, 0, -1);
  const double v[3][3] = {{-20000, 0, -1}, {2000, -3000, -20000}, {2000, 6000, -20000}};
  d.set_mesh(triangle({q16(v[0][0]), q16(v[0][1]), q16(v[0][2])}, {q16(v[1][0]), q16(v[1][1]), q16(v[1][2])},
                      {q16(v[2][0]), q16(v[2][1]), q16(v[2][2])}));
  d.call.options.cull_back = false;
  Frame f(64, 48);
  DrawStats st;
  REQUIRE(d.draw(f, &st) == Status::kOk);
  CHECK(st.triangles_clipped == 1);
  CHECK(f.guards_intact());
  int covered = 0;
  for (uint8_t c : d.counts) covered += c;
  CHECK(covered > 100);
  CHECK(coverage_mismatches(d, f, v) <= 4);
}

TEST_CASE("clip: new vertices lie on the clip plane even when the clip distances pass 2^33") {
  // Guard planes x ≥ −G·w with G up to 8191 and w up to 2^31: dist = x + G·w reaches 2^44,
  // and dist·2^30 overflowed int64, putting the new vertex anywhere.
  using internal::ClipVertex;
  const int32_t big_w = 20000 << 16;
  for (int32_t guard : {1, 24, 127, 1023, 8191}) {
    for (int dir = 0; dir < 2; ++dir) {
      ClipVertex in[3];
      const int32_t c[3][4] = {
          {-20000 * 65536, 0, 0, 1 << 16}, {2000 << 16, -(3000 << 16), 0, big_w}, {2000 << 16, 6000 << 16, 0, big_w}};
      for (int k = 0; k < 3; ++k) {
        const int src = dir == 0 ? k : 2 - k;  // both windings: each edge clipped from both ends
        for (int j = 0; j < 4; ++j) in[k].c[j] = c[src][j];
        for (int j = 0; j < 3; ++j) in[k].bary[j] = j == src ? (1 << 30) : 0;
      }
      ClipVertex out[12];
      const int n = internal::clip_polygon(in, 3, out, 0, 1, guard);
      REQUIRE(n == 4);
      for (int i = 0; i < n; ++i) {
        const int64_t dist = int64_t{out[i].c[0]} + int64_t{guard} * out[i].c[3];
        INFO("guard " << guard << " vertex " << i << " x " << out[i].c[0] << " w " << out[i].c[3]);
        CHECK(dist >= -int64_t{guard} * 4);  // inside the plane, up to rounding of each coordinate
        const bool original = out[i].bary[0] == (1 << 30) || out[i].bary[1] == (1 << 30) || out[i].bary[2] == (1 << 30);
        if (!original) CHECK(dist <= int64_t{guard} * 4 + 4);  // on the plane
      }
    }
  }
}

namespace {
// normal_matrix(m) against the exact cofactor matrix in long double, both scaled so the
// largest entry is 1 (the documented result is the cofactor matrix up to a positive scale).
double normal_matrix_error(const Mat4& m) {
  const NormalMatrix nm = normal_matrix(m);
  long double c[3][3], mx = 0, got_mx = 0;
  auto e = [&](int r, int k) { return static_cast<long double>(m.m[r][k].raw()); };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
      c[i][j] = e(r0, c0) * e(r1, c1) - e(r0, c1) * e(r1, c0);
      mx = std::max(mx, std::fabs(c[i][j]));
      got_mx = std::max<long double>(got_mx, std::fabs(static_cast<long double>(nm.m[i][j].raw())));
    }
  const long double det = e(0, 0) * c[0][0] + e(0, 1) * c[0][1] + e(0, 2) * c[0][2];
  if (got_mx == 0) return det == 0 ? 0 : 1;
  double err = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const long double want = (det < 0 ? -c[i][j] : c[i][j]) / mx;
      err = std::max(err, static_cast<double>(std::fabs(nm.m[i][j].raw() / got_mx - want)));
    }
  return err;
}
}  // namespace

TEST_CASE("mat: the normal matrix of entries at the Q16.16 limits keeps its direction and sign") {
  // A cofactor reaches 2^63 − 2^31: its rounding add overflowed int64.
  Mat4 m = Mat4::identity();
  m.m[0][0] = Q16_16::min();
  m.m[1][1] = Q16_16::min();
  m.m[0][1] = Q16_16::max();
  m.m[1][0] = Q16_16::min();
  m.m[2][2] = Q16_16::one();
  CHECK(normal_matrix_error(m) < 1e-4);
  m.m[2][2] = Q16_16::min();
  CHECK(normal_matrix_error(m) < 1e-4);
  // Tiny entries: cofactors below 2^15 are scaled up (a negative one must not be shifted).
  Mat4 t{};
  t.m[0][0] = Q16_16::from_raw(3);
  t.m[1][1] = Q16_16::from_raw(-2);
  t.m[2][2] = Q16_16::from_raw(5);
  t.m[0][1] = Q16_16::from_raw(1);
  CHECK(normal_matrix_error(t) < 1e-4);
  // A mirroring transform flips the cofactors so normals still point outwards.
  CHECK(normal_matrix_error(fixshade::scale(Q16_16::from_int(-1), Q16_16::one(), Q16_16::one())) < 1e-6);
}

TEST_CASE("out of range: orthographic rejects extents whose scale does not fit Q16.16, never mirrors") {
  Mat4 m;
  // 1/half_w for half_w = 2^-15 is 2^15: just past Q16.16 (it wrapped to −32768: a mirror).
  CHECK(orthographic(Q16_16::from_raw(2), q16(1), q16(0.1), q16(10), &m) == Status::kBadProjection);
  CHECK(orthographic(q16(1), Q16_16::from_raw(2), q16(0.1), q16(10), &m) == Status::kBadProjection);
  CHECK(orthographic(Q16_16::from_raw(1), q16(1), q16(0.1), q16(10), &m) == Status::kBadProjection);
  // −2/(far − near) for far − near = 2^-15 is −2^16: past the range too.
  CHECK(orthographic(q16(1), q16(1), Q16_16::from_raw(0), Q16_16::from_raw(2), &m) == Status::kBadProjection);
  // −(far + near)/(far − near) too large.
  CHECK(orthographic(q16(1), q16(1), q16(30000), q16(30000.01), &m) == Status::kBadProjection);
  // The smallest extents that fit are accepted, with positive scales.
  REQUIRE(orthographic(Q16_16::from_raw(3), Q16_16::from_raw(3), q16(1), q16(2), &m) == Status::kOk);
  CHECK(m.m[0][0].raw() > 0);
  CHECK(m.m[1][1].raw() > 0);
  CHECK(m.m[2][2].raw() < 0);
}

namespace {

struct V3 {
  double x, y, z;
};

// Exact reference for the pipeline's coverage of one eye-space triangle (view = identity):
// a pixel centre is covered when its ray through the eye hits the triangle between the
// near and far planes. Perspective projection decoded from the camera.
struct RayCast {
  double p00, p11, near, far;
  explicit RayCast(const Camera& cam, double n, double f)
      : p00(cam.projection.m[0][0].raw() / 65536.0), p11(cam.projection.m[1][1].raw() / 65536.0), near(n), far(f) {}
  bool hit(const V3 v[3], int32_t w, int32_t h, int32_t px, int32_t py) const {
    const double xn = 2.0 * (px + 0.5) / w - 1, yn = 1 - 2.0 * (py + 0.5) / h;
    const V3 d{xn / p00, yn / p11, -1};
    const V3 e1{v[1].x - v[0].x, v[1].y - v[0].y, v[1].z - v[0].z},
        e2{v[2].x - v[0].x, v[2].y - v[0].y, v[2].z - v[0].z};
    const V3 pv{d.y * e2.z - d.z * e2.y, d.z * e2.x - d.x * e2.z, d.x * e2.y - d.y * e2.x};
    const double det = e1.x * pv.x + e1.y * pv.y + e1.z * pv.z;
    if (std::fabs(det) < 1e-300) return false;
    const V3 tv{-v[0].x, -v[0].y, -v[0].z};
    const double u = (tv.x * pv.x + tv.y * pv.y + tv.z * pv.z) / det;
    const V3 qv{tv.y * e1.z - tv.z * e1.y, tv.z * e1.x - tv.x * e1.z, tv.x * e1.y - tv.y * e1.x};
    const double vv = (d.x * qv.x + d.y * qv.y + d.z * qv.z) / det;
    const double t = (e2.x * qv.x + e2.y * qv.y + e2.z * qv.z) / det;  // z_eye = −t
    return u >= 0 && vv >= 0 && u + vv <= 1 && t >= near && t <= far;
  }
};

struct Mismatch {
  int total = 0, interior = 0;  // interior: not next to a reference edge
};
Mismatch against_raycast(const Draw& d, int32_t w, int32_t h, const V3 v[3], double near, double far) {
  const RayCast rc(d.cam, near, far);
  std::vector<uint8_t> ref(static_cast<size_t>(w * h));
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) ref[static_cast<size_t>(y * w + x)] = rc.hit(v, w, h, x, y) ? 1 : 0;
  Mismatch m;
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y * w + x);
      if ((d.counts[p] != 0) == (ref[p] != 0)) continue;
      ++m.total;
      bool edge = false;
      for (int k = 0; k < 4; ++k) {
        const int32_t nx = x + (k == 0) - (k == 1), ny = y + (k == 2) - (k == 3);
        if (nx >= 0 && ny >= 0 && nx < w && ny < h && ref[static_cast<size_t>(ny * w + nx)] != ref[p]) edge = true;
      }
      m.interior += edge ? 0 : 1;
    }
  return m;
}

Vec3q q3(V3 v) {
  return {q16(v.x), q16(v.y), q16(v.z)};
}

}  // namespace

TEST_CASE("clip: triangles with one or two vertices behind the eye, or at w = 0, keep exactly their visible part") {
  const double near = 0.25, far = 200;
  const V3 cases[][3] = {
      {{-2, -1, -4}, {2, -1, -4}, {0, -1, 3}},                   // one vertex behind the eye (floor under the camera)
      {{-2, -1, 3}, {2, -1, 3}, {0, 1, -6}},                     // two behind
      {{-1, -1, -3}, {1, -1, -3}, {0, 0.5, 0}},                  // one vertex exactly in the eye plane: w = 0
      {{-1, -1, 0}, {1, -1, 0}, {0, 0.5, -3}},                   // two at w = 0
      {{-1, -1, -near}, {1, -1, -3}, {0, 1, -3}},                // a vertex exactly on the near plane
      {{-1, -1, -near + 1.0 / 65536}, {1, -1, -3}, {0, 1, -3}},  // just in front of it
      {{-1, -1, 1.0 / 65536}, {1, 0, -3}, {0, 1, -3}},           // just behind the eye
      {{0, 0, 0}, {1, 0, -3}, {0, 1, -3}},                       // a vertex at the eye itself
      {{-30, -2, 1}, {30, -2, 1}, {0, 30, -0.3}},                // wide, crossing near at a grazing angle
  };
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i) {
    for (int wind = 0; wind < 2; ++wind) {
      V3 v[3] = {cases[i][0], cases[i][wind == 0 ? 1 : 2], cases[i][wind == 0 ? 2 : 1]};
      Draw d;
      d.look(0, 0, 0, 0, 0, -1);
      d.project(90, 64, 48, near, far);
      d.set_mesh(triangle(q3(v[0]), q3(v[1]), q3(v[2])));
      d.call.options.cull_back = false;
      Frame f(64, 48);
      REQUIRE(d.draw(f) == Status::kOk);
      const Mismatch m = against_raycast(d, 64, 48, v, near, far);
      INFO("case " << i << " winding " << wind << ": " << m.total << " mismatches, " << m.interior << " interior");
      CHECK(m.interior == 0);
      CHECK(m.total <= 8);
      CHECK(f.guards_intact());
      for (uint8_t c : d.counts) CHECK(c <= 1);
    }
  }
}

TEST_CASE("clip: triangles far larger than the screen and beyond the guard band keep exactly their visible part") {
  const double near = 0.1, far = 30000;
  const V3 cases[][3] = {
      {{-30000, -30000, -5}, {30000, -30000, -5}, {0, 30000, -5}},              // covers the whole screen
      {{-30000, -20, -1}, {30000, -20, -1}, {0, 30000, -20000}},                // huge and oblique
      {{-20000, 0, -1}, {2000, -3000, -20000}, {2000, 6000, -20000}},           // beyond the left guard plane
      {{-32767, -24575, -0.5}, {32767, -24575, -0.5}, {32767, 24575, -29999}},  // clip x, y at the limits
      {{0.5, 0.5, -1}, {32767, 0.5, -1}, {0.5, 32767, -1}},                     // a corner on screen, the rest far off
  };
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i) {
    const V3* v = cases[i];
    for (int32_t w : {64, 320}) {
      const int32_t h = w * 3 / 4;
      Draw d;
      d.look(0, 0, 0, 0, 0, -1);
      d.project(90, w, h, near, far);
      d.set_mesh(triangle(q3(v[0]), q3(v[1]), q3(v[2])));
      d.call.options.cull_back = false;
      Frame f(w, h);
      DrawStats st;
      REQUIRE(d.draw(f, &st) == Status::kOk);
      const Mismatch m = against_raycast(d, w, h, v, near, far);
      INFO("case " << i << " frame " << w << ": " << m.total << " mismatches, " << m.interior << " interior");
      CHECK(m.interior == 0);
      CHECK(m.total <= w / 8);
      CHECK(f.guards_intact());
      for (uint8_t c : d.counts) CHECK(c <= 1);
    }
  }
}

TEST_CASE("degenerate: zero-area and collinear triangles, in 3D or only on screen, draw nothing and count as culled") {
  Draw d;
  d.call.options.cull_back = false;
  testing::OwnedMesh m;
  m.positions = {{q16(0), q16(0), q16(0)},   {q16(1), q16(1), q16(0)},   {q16(2), q16(2), q16(0)},    // collinear
                 {q16(0.5), q16(0), q16(0)}, {q16(0.5), q16(0), q16(0)}, {q16(0.5), q16(0), q16(0)},  // a point
                 {q16(0), q16(-1), q16(0)},  {q16(0), q16(1), q16(0)},   {q16(0), q16(0), q16(-2)}};  // edge-on
  m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 0, 0, 1};
  d.set_mesh(m);
  d.look(0, 0, 3, 0, 0, 0);  // the third triangle lies in the plane x = 0, through the eye
  for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    d.call.options.shading = mode;
    Frame f(32, 24);
    DrawStats st;
    REQUIRE(d.draw(f, &st) == Status::kOk);
    CHECK(f.written() == 0);
    CHECK(st.pixels_covered == 0);
    CHECK(st.triangles_culled == 4);
    CHECK(f.guards_intact());
  }
}

TEST_CASE(
    "sliver: 1 px wide and 300 px tall covers exactly one pixel per row; thin slivers at 720 angles match the "
    "reference") {
  {
    constexpr int32_t kS = scanline::kSubpixel, kH = scanline::kHalf;
    const int32_t x[3] = {100 * kS + kH, 101 * kS + kH, 100 * kS + kH}, y[3] = {0, 0, 300 * kS};
    // Its left edge runs through the centres of column 100: left edge, so included; the
    // right edge tapers to the bottom vertex, so each row covers exactly one centre.
    std::vector<int> per_row(300, 0);
    scanline::for_each_span(x, y, 200, 0, 300, [&](int32_t py, int32_t x0, int32_t x1) {
      CHECK(x0 == 100);
      per_row[static_cast<size_t>(py)] += x1 - x0;
    });
    for (int r : per_row) CHECK(r == 1);
  }
  int bad = 0;
  for (int k = 0; k < 720; ++k) {
    const double a = k * 3.14159265358979323846 / 360, c = std::cos(a), s = std::sin(a);
    for (double width : {0.05, 0.5, 1.0}) {
      // Long axis 60 px through the window centre, perpendicular width `width` px.
      const double s16 = scanline::kSubpixel / 16.0;  // sixteenths of a pixel
      const double cx = (32 * 16 + 3) * s16, cy = (32 * 16 + 5) * s16, L = 30 * 16 * s16, W = width * 16 * s16;
      const int32_t x[3] = {static_cast<int32_t>(std::lround(cx - L * c)),
                            static_cast<int32_t>(std::lround(cx + L * c - W * s)),
                            static_cast<int32_t>(std::lround(cx + L * c + W * s))};
      const int32_t y[3] = {static_cast<int32_t>(std::lround(cy - L * s)),
                            static_cast<int32_t>(std::lround(cy + L * s + W * c)),
                            static_cast<int32_t>(std::lround(cy + L * s - W * c))};
      std::vector<uint8_t> hit(64 * 64, 0);
      scanline::for_each_span(x, y, 64, 0, 64, [&](int32_t py, int32_t x0, int32_t x1) {
        for (int32_t px = x0; px < x1; ++px) ++hit[static_cast<size_t>(py * 64 + px)];
      });
      for (int32_t py = 0; py < 64; ++py)
        for (int32_t px = 0; px < 64; ++px)
          bad += hit[static_cast<size_t>(py * 64 + px)] != (testing::covers(x, y, px, py) ? 1 : 0) ? 1 : 0;
    }
  }
  CHECK(bad == 0);
}

TEST_CASE("sub-pixel: every triangle on a 7×7 lattice of quarter-pixel points covers exactly the centres it contains") {
  // 49³ = 117,649 triangles inside a 2×2-pixel area, vertices on centres, edges and between.
  int32_t pts[49][2];
  constexpr int32_t q = scanline::kSubpixel / 4;  // a quarter pixel (subpixel_bits ≥ 2)
  for (int i = 0; i < 49; ++i) pts[i][0] = q * (i % 7) + q / 2, pts[i][1] = q * (i / 7) + q / 2;
  int bad = 0;
  for (int a = 0; a < 49; ++a)
    for (int b = 0; b < 49; ++b)
      for (int c = 0; c < 49; ++c) {
        const int32_t x[3] = {pts[a][0], pts[b][0], pts[c][0]}, y[3] = {pts[a][1], pts[b][1], pts[c][1]};
        uint8_t hit[4] = {0, 0, 0, 0};
        scanline::for_each_span(x, y, 2, 0, 2, [&](int32_t py, int32_t x0, int32_t x1) {
          for (int32_t px = x0; px < x1; ++px) ++hit[py * 2 + px];
        });
        for (int p = 0; p < 4; ++p) bad += hit[p] != (testing::covers(x, y, p % 2, p / 2) ? 1 : 0) ? 1 : 0;
      }
  CHECK(bad == 0);
}

namespace {
// Depth of a prepared vertex (z = depth·2^F + 2^(F−1), F = depth_frac_bits).
double depth_of(const PreparedVertex& v) {
  constexpr int kF = BuildPrecision::depth_frac_bits;
  return (static_cast<double>(v.z) - (1 << (kF - 1))) / (1 << kF);
}
int channel(uint16_t c, int k) {
  return k == 0 ? c >> 11 : k == 1 ? (c >> 5) & 63 : c & 31;
}
// A channel of a vertex's lit colour (the packed word's integer part: round(k·c)).
int channel_of(uint32_t packed, int k) {
  return channel(internal::PackedColor::pixel(packed), k);
}
}  // namespace

TEST_CASE(
    "interpolants: Gouraud colours stay within the vertex colours and depth within the vertex depths, slivers "
    "included") {
  // Random single triangles (tiny to huge, slivers, partly off screen) with random vertex
  // normals under a white light: every pixel's channels within [min, max] of the three lit
  // vertex colours in 565 units, and depth within the vertex depths (±1 for rounding).
  std::mt19937 rng(31337u);
  std::uniform_real_distribution<double> u(-1, 1);
  int colour_bad = 0, depth_bad = 0, drawn = 0;
  for (int i = 0; i < 1500; ++i) {
    Draw d;
    d.mesh.material.ambient = rgb_ratio(0, 0, 0, 1);
    d.mesh.material.diffuse = rgb_ratio(1, 1, 1, 1);
    d.mesh.material.specular = rgb_ratio(i % 3 == 0 ? 1 : 0, 1, 1, 2);
    d.mesh.material.shininess = static_cast<uint16_t>(rng() % 200);
    d.call.lighting.global_ambient = rgb_ratio(0, 0, 0, 1);
    Light l;
    l.direction = {q14(0), q14(0), q14(1)};
    l.diffuse = rgb_ratio(1, 1, 1, 1);
    l.specular = rgb_ratio(1, 1, 1, 1);
    d.lights = {l};
    const double scale = std::pow(10.0, u(rng) * 2.5);  // 0.003 .. 300 units
    testing::OwnedMesh m;
    V3 c{u(rng), u(rng), -4 + u(rng)};
    for (int k = 0; k < 3; ++k) {
      m.positions.push_back({q16(c.x + u(rng) * scale), q16(c.y + u(rng) * scale * (i % 4 == 0 ? 0.001 : 1)),
                             q16(std::max(-5000.0, c.z + u(rng) * scale))});
      const double nx = u(rng), ny = u(rng), nz = std::fabs(u(rng)) + 0.05, nl = std::sqrt(nx * nx + ny * ny + nz * nz);
      m.normals.push_back({q14(nx / nl), q14(ny / nl), q14(nz / nl)});
    }
    m.indices = {0, 1, 2};
    d.set_mesh(m);
    d.call.options.cull_back = false;
    d.call.options.dither = false;
    d.project(60, 48, 36, 0.5, 6000);
    Frame f(48, 36);
    REQUIRE(d.draw(f) == Status::kOk);
    if (d.scratch[0].color == internal::kUnlit) continue;  // entirely clipped or off screen
    const auto inside = [&](size_t v) { return d.scratch[v].sy >= -scanline::kMaxCoord; };
    const bool unclipped = inside(0) && inside(1) && inside(2);
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = 99, hi[k] = -1;
      for (int v = 0; v < 3; ++v) {
        const int ch = channel_of(d.scratch[static_cast<size_t>(v)].color, k);
        lo[k] = std::min(lo[k], ch), hi[k] = std::max(hi[k], ch);
      }
    }
    double zlo = 1e9, zhi = -1e9;
    for (int v = 0; v < 3; ++v) {
      zlo = std::min(zlo, depth_of(d.scratch[static_cast<size_t>(v)]));
      zhi = std::max(zhi, depth_of(d.scratch[static_cast<size_t>(v)]));
    }
    for (int32_t y = 0; y < f.h; ++y)
      for (int32_t x = 0; x < f.w; ++x) {
        if (d.counts[static_cast<size_t>(y * f.w + x)] == 0) continue;
        ++drawn;
        for (int k = 0; k < 3; ++k) {
          const int ch = channel(f.c(x, y), k);
          colour_bad += ch < lo[k] || ch > hi[k] ? 1 : 0;
        }
        if (unclipped) depth_bad += f.z(x, y) < zlo - 1 || f.z(x, y) > zhi + 1 ? 1 : 0;
      }
    CHECK(f.guards_intact());
  }
  CHECK(drawn > 50000);
  CHECK(colour_bad == 0);
  CHECK(depth_bad == 0);
}

TEST_CASE("interpolants: a black-to-white sliver one subpixel thick never wraps a colour or the depth") {
  // Extreme gradients: full intensity change across a sliver ~1/16 px wide and 40 px long,
  // from the near plane to the far plane, in both orientations.
  for (int flip = 0; flip < 2; ++flip) {
    Draw d;
    d.mesh.material.ambient = rgb_ratio(0, 0, 0, 1);
    d.call.lighting.global_ambient = rgb_ratio(0, 0, 0, 1);
    Light l;
    l.direction = {q14(0), q14(0), q14(1)};
    l.diffuse = rgb_ratio(1, 1, 1, 1);
    d.lights = {l};
    d.look(0, 0, 0, 0, 0, -1);
    d.project(90, 64, 48, 0.5, 50);
    testing::OwnedMesh m;
    const double s = flip ? -1 : 1;
    m.positions = {
        {q16(-0.5), q16(0.01 * s), q16(-0.5)}, {q16(20), q16(0), q16(-49.9)}, {q16(-0.5), q16(0.0101 * s), q16(-0.5)}};
    m.normals = {{q14(0), q14(0), q14(1)}, {q14(1), q14(0), q14(0)}, {q14(0), q14(0), q14(1)}};  // white, black, white
    m.indices = {0, 1, 2};
    d.set_mesh(m);
    d.call.options.cull_back = false;
    for (ShadingMode mode : {ShadingMode::kGouraud, ShadingMode::kPhong}) {
      d.call.options.shading = mode;
      Frame f(64, 48);
      REQUIRE(d.draw(f) == Status::kOk);
      CHECK(f.guards_intact());
      // Along the sliver the colour falls from white towards black: no pixel may be brighter
      // than its left neighbour by more than 1 LSB (a wrap would jump to white or black).
      for (int32_t y = 0; y < f.h; ++y) {
        int prev = -1;
        for (int32_t x = 0; x < f.w; ++x) {
          if (d.counts[static_cast<size_t>(y * f.w + x)] == 0) continue;
          const int g = channel(f.c(x, y), 1);
          if (prev >= 0) CHECK(g <= prev + 1);
          prev = g;
          CHECK(f.z(x, y) < kDepthClear);
        }
      }
    }
  }
}

TEST_CASE("depth: far from the camera 16-bit depth stays monotonic towards the horizon and never wraps") {
  // A floor from the near plane to the far plane: in each column depth must not decrease
  // going up the screen (further away), and the farthest rows stay below the clear value.
  Draw d;
  d.mesh.material.ambient = rgb_ratio(1, 1, 1, 1);
  testing::OwnedMesh m;
  m.positions = {{q16(-500), q16(-1), q16(0.05)},
                 {q16(500), q16(-1), q16(0.05)},
                 {q16(500), q16(-1), q16(-9999)},
                 {q16(-500), q16(-1), q16(-9999)}};
  m.indices = {0, 1, 2, 0, 2, 3};
  d.set_mesh(m);
  d.look(0, 0, 0, 0, -0.2, -1);
  d.project(90, 64, 48, 0.1, 10000);
  d.call.options.cull_back = false;
  Frame f(64, 48);
  REQUIRE(d.draw(f) == Status::kOk);
  int rows = 0;
  for (int32_t x = 0; x < f.w; ++x) {
    uint32_t prev = 0;
    for (int32_t y = f.h - 1; y >= 0; --y) {
      if (d.counts[static_cast<size_t>(y * f.w + x)] == 0) continue;
      CHECK(f.z(x, y) >= prev);
      CHECK(f.z(x, y) < kDepthClear);
      prev = f.z(x, y);
      ++rows;
    }
  }
  CHECK(rows > 64 * 20);
  // Resolution: two planes 1% apart at z = −10 (Δ = 0.1 > z²/(near·2^16) = 0.015) resolve.
  Draw two;
  two.mesh.material.ambient = rgb_ratio(1, 1, 1, 1);
  testing::OwnedMesh pm;
  pm.positions = {{q16(-50), q16(-50), q16(-10.1)}, {q16(50), q16(-50), q16(-10.1)}, {q16(0), q16(50), q16(-10.1)},
                  {q16(-50), q16(-50), q16(-10)},   {q16(50), q16(-50), q16(-10)},   {q16(0), q16(50), q16(-10)}};
  pm.indices = {0, 1, 2, 3, 4, 5};
  two.set_mesh(pm);
  two.look(0, 0, 0, 0, 0, -1);
  two.project(90, 32, 24, 0.1, 100);
  two.call.options.cull_back = false;
  Frame g(32, 24);
  REQUIRE(two.draw(g) == Status::kOk);
  Draw near_only = two;
  testing::OwnedMesh nm = pm;
  nm.indices = {3, 4, 5};
  near_only.set_mesh(nm);
  Frame h(32, 24);
  REQUIRE(near_only.draw(h) == Status::kOk);
  CHECK(g.color == h.color);  // the nearer plane wins everywhere
}

TEST_CASE("Phong: zero-length and opposite vertex normals fall back to the face normal, never garbage") {
  // Light along the face normal: the face-normal colour is ambient + diffuse = full white.
  for (int kind = 0; kind < 2; ++kind) {
    Draw d;
    d.mesh.material.ambient = rgb_ratio(1, 1, 1, 5);
    d.mesh.material.diffuse = rgb_ratio(4, 4, 4, 5);
    d.call.lighting.global_ambient = rgb_ratio(1, 1, 1, 1);
    Light l;
    l.direction = {q14(0), q14(0), q14(1)};
    l.diffuse = rgb_ratio(1, 1, 1, 1);
    d.lights = {l};
    d.look(0, 0, 0, 0, 0, -1);
    d.project(90, 32, 24, 0.1, 10);
    testing::OwnedMesh m;
    m.positions = {{q16(-1), q16(-1), q16(-1)}, {q16(1), q16(-1), q16(-1)}, {q16(0), q16(1), q16(-1)}};
    if (kind == 0)
      m.normals = {{q14(0), q14(0), q14(0)}, {q14(0), q14(0), q14(0)}, {q14(0), q14(0), q14(0)}};  // zero length
    else
      m.normals = {{q14(1), q14(0), q14(0)}, {q14(-1), q14(0), q14(0)}, {q14(1), q14(0), q14(0)}};  // opposite
    m.indices = {0, 1, 2};
    d.set_mesh(m);
    d.call.options.shading = ShadingMode::kPhong;
    Frame f(32, 24);
    REQUIRE(d.draw(f) == Status::kOk);
    CHECK(f.guards_intact());
    int lit = 0, white = 0;
    for (int32_t y = 0; y < f.h; ++y)
      for (int32_t x = 0; x < f.w; ++x) {
        if (d.counts[static_cast<size_t>(y * f.w + x)] == 0) continue;
        ++lit;
        // Ambient alone is 0.2: nothing darker; the face-normal colour is 1.0.
        CHECK(channel(f.c(x, y), 1) >= 12);
        white += f.c(x, y) == 0xFFFF ? 1 : 0;
      }
    CHECK(lit > 50);
    if (kind == 0) CHECK(white == lit);  // every pixel falls back to the face normal
    // kind 1: the interpolated normal passes through zero along a line; near it the
    // renormalised direction (±x, unlit: 0.2) or the face normal (1.0) is used — the range
    // check above is the promise (no wrap, no division by a zero length).
  }
}

TEST_CASE("lighting: a point light inside a closed mesh lights no outward face — only the ambient terms remain") {
  Draw d;
  d.set_mesh(testing::uv_sphere(1.0, 24, 12));
  d.mesh.material.ambient = rgb_ratio(1, 1, 1, 4);
  d.mesh.material.diffuse = rgb_ratio(1, 1, 1, 1);
  d.mesh.material.specular = rgb_ratio(1, 1, 1, 1);
  d.mesh.material.shininess = 1;
  d.call.lighting.global_ambient = rgb_ratio(0, 0, 0, 1);
  d.look(0, 0, 4, 0, 0, 0);
  Light l;
  l.type = LightType::kPoint;
  l.ambient = rgb_ratio(1, 1, 1, 1);
  l.diffuse = rgb_ratio(1, 1, 1, 1);
  l.specular = rgb_ratio(1, 1, 1, 1);
  l.kc = Q16_16::zero();  // kc = 0 too
  l.kq = q16(1);
  for (double lz : {0.0, 0.999}) {               // at the centre, and just inside the surface
    l.position = {q16(0), q16(0), q16(lz - 4)};  // eye space: the sphere centre is at z = −4
    d.lights = {l};
    for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
      d.call.options.shading = mode;
      Frame f(32, 24);
      REQUIRE(d.draw(f) == Status::kOk);
      int lit = 0;
      const uint16_t amb_max = f.c(16, 12);
      for (int32_t y = 0; y < f.h; ++y)
        for (int32_t x = 0; x < f.w; ++x) {
          if (d.counts[static_cast<size_t>(y * f.w + x)] == 0) continue;
          ++lit;
          // No diffuse or specular: the colour is the attenuated ambient, grey, ≤ the centre's
          // when the light sits at the centre (attenuation equal everywhere).
          const uint16_t c = f.c(x, y);
          CHECK(std::fabs(channel(c, 0) * 63.0 / 31.0 - channel(c, 1)) <= 1.6);
          if (lz == 0.0) CHECK(channel(c, 1) <= channel(amb_max, 1) + 1);
        }
      CHECK(lit > 100);
    }
  }
}

TEST_CASE("camera: up exactly or nearly parallel to the view is rejected; slightly off is accepted") {
  Mat4 m;
  CHECK(look_at({q16(0), q16(0), q16(3)}, {}, {q16(0), q16(0), q16(-5)}, &m) == Status::kDegenerateCamera);
  CHECK(look_at({q16(0), q16(0), q16(3)}, {}, {Q16_16::from_raw(4), q16(0), q16(1)}, &m) == Status::kDegenerateCamera);
  CHECK(look_at({q16(0), q16(0), q16(3)}, {}, {q16(0.01), q16(0), q16(1)}, &m) == Status::kOk);
  CHECK(look_at({q16(5), q16(5), q16(5)}, {q16(5), q16(5), q16(5)}, {q16(0), q16(1), q16(0)}, &m) ==
        Status::kDegenerateCamera);
  CHECK(look_at({Q16_16::from_raw(1), q16(0), q16(0)}, {}, {q16(0), q16(1), q16(0)}, &m) ==
        Status::kOk);  // 2^-16 apart
}

// ---- Out-of-range input, one case per public function (docs/hard-cases.md §3) ----------

TEST_CASE("out of range: Fixed from_int wraps, from_ratio saturates, scale_wrap wraps, add_sat clamps") {
  CHECK(Q16_16::from_int(32768).raw() == INT32_MIN);  // wraps like the integer shift
  CHECK(Q16_16::from_ratio(1, 0x100000).raw() == 0);  // rounds below ½ LSB to 0
  CHECK(Q16_16::from_ratio(int64_t{1} << 40, 1) == Q16_16::max());
  CHECK(Q16_16::from_ratio(-(int64_t{1} << 40), 1) == Q16_16::min());
  CHECK(scale_wrap(Q16_16::from_int(20000), 2).raw() == static_cast<int32_t>(40000u << 16));
  CHECK(add_sat(Q16_16::max(), Q16_16::one()) == Q16_16::max());
  CHECK(sub_sat(Q16_16::min(), Q16_16::one()) == Q16_16::min());
  CHECK(saturate<Q2_14>(Q16_16::from_int(5)) == Q2_14::max());
  CHECK(wrap<Q2_14>(Q16_16::from_int(2)).raw() == INT16_MIN);
  CHECK(mul<Q2_14>(Q16_16::from_int(100), Q16_16::from_int(100)) == Q2_14::max());
}

TEST_CASE("out of range: dot and cross saturate to the output format") {
  const Vec3q big{Q16_16::max(), Q16_16::max(), Q16_16::max()};
  CHECK(dot<Q16_16>(big, big) == Q16_16::max());
  const Vec3q a{Q16_16::max(), Q16_16::zero(), Q16_16::zero()}, b{Q16_16::zero(), Q16_16::max(), Q16_16::zero()};
  CHECK(cross<Q16_16>(a, b).z == Q16_16::max());
  CHECK(cross<Q16_16>(b, a).z == Q16_16::min());
}

TEST_CASE("out of range: Angle::degrees wraps any angle into one turn") {
  CHECK(Angle::degrees(360).units == 0);
  CHECK(Angle::degrees(-90).units == 49152);
  CHECK(Angle::degrees(90 + 360 * 1000).units == 16384);
}

TEST_CASE("out of range: perspective rejects near/far whose depth terms do not fit, and sizes above the limit") {
  Mat4 m;
  CHECK(perspective(Angle::degrees(60), 0, 10, q16(0.1), q16(1), &m) == Status::kBadProjection);
  CHECK(perspective(Angle::degrees(60), kMaxBufferDim + 1, 10, q16(0.1), q16(1), &m) == Status::kBadProjection);
  CHECK(perspective(Angle::degrees(60), 10, 10, q16(0.1), q16(0.1), &m) == Status::kBadProjection);
  // −2·f·n/(f − n) for f, n near 32767: the product passes int64 unless guarded.
  CHECK(perspective(Angle::degrees(60), 10, 10, Q16_16::from_raw(INT32_MAX - 1), Q16_16::max(), &m) ==
        Status::kBadProjection);
  CHECK(perspective(Angle::degrees(60), 10, 10, q16(32000), q16(32767), &m) == Status::kBadProjection);
  // A tiny field of view makes cot(fov/2) too large for Q16.16.
  CHECK(perspective(Angle{1}, 10, 10, q16(0.1), q16(1), &m) == Status::kBadProjection);
}

TEST_CASE("out of range: look_at reports kOutOfRange when the translation does not fit Q16.16") {
  Mat4 m;
  // Looking along the diagonal from (30000, 30000, 0): the eye's distance along the view
  // axis is 30000·√2 = 42426, past Q16.16.
  CHECK(look_at({q16(30000), q16(30000), q16(0)}, {q16(29999), q16(29999), q16(0)}, {q16(0), q16(0), q16(1)}, &m) ==
        Status::kOutOfRange);
  // A huge eye-to-target distance is fine: only the direction is used.
  CHECK(look_at({q16(-32767), q16(0), q16(0)}, {q16(32767), q16(0), q16(0)}, {q16(0), q16(1), q16(0)}, &m) ==
        Status::kOk);
}

TEST_CASE("out of range: views and targets reject bad sizes, strides and bands with a status") {
  uint16_t px[4] = {};
  CHECK((ColorView{nullptr, 1, 1, 1}).validate() == Status::kBadBuffer);
  CHECK((ColorView{px, 0, 1, 1}).validate() == Status::kBadBuffer);
  CHECK((ColorView{px, 2, 2, 1}).validate() == Status::kBadBuffer);
  CHECK((ColorView{px, kMaxBufferDim + 1, 1, kMaxBufferDim + 1}).validate() == Status::kBadBuffer);
  CHECK((ColorView{px, 2, 2, 2}).validate() == Status::kOk);
  Target t{{px, 2, 1, 2}, {px + 2, 2, 1, 2}, 2, 3, 2};
  CHECK(t.validate() == Status::kOk);
  t.band_y = 3;  // band past the frame
  CHECK(t.validate() == Status::kBufferMismatch);
  t.band_y = -1;
  CHECK(t.validate() == Status::kBufferMismatch);
  t.band_y = 0;
  t.depth.width = 1;
  CHECK(t.validate() == Status::kBufferMismatch);
}

TEST_CASE("out of range: lights and materials outside their ranges are rejected; to_eye_space reports saturation") {
  Material m;
  CHECK(validate(m) == Status::kOk);
  m.shininess = kMaxShininess + 1;
  CHECK(validate(m) == Status::kBadMaterial);
  m.shininess = 0;
  m.diffuse.g = Q16_16::from_raw(-1);
  CHECK(validate(m) == Status::kBadMaterial);
  Light l;
  l.direction = {q14(0), q14(0), q14(1)};
  Light e;
  CHECK(to_eye_space(l, Mat4::identity(), &e) == Status::kOk);
  l.direction = {q14(0), q14(0), q14(0.9)};  // not unit
  CHECK(to_eye_space(l, Mat4::identity(), &e) == Status::kBadLight);
  l.type = LightType::kPoint;
  l.position = {q16(30000), q16(0), q16(0)};
  CHECK(to_eye_space(l, translate({q16(30000), q16(0), q16(0)}), &e) == Status::kOutOfRange);
  l.kc = Q16_16::zero();  // kc = kl = kq = 0: no attenuation defined
  l.position = {};
  CHECK(to_eye_space(l, Mat4::identity(), &e) == Status::kBadLight);
  LightingParams p;
  Light many[kMaxLights + 1];
  p.lights = many;
  p.light_count = kMaxLights + 1;
  CHECK(validate(p) == Status::kTooManyLights);
  p.light_count = 1;
  many[0].type = LightType::kSpot;
  many[0].direction = {q14(0), q14(0), q14(1)};
  many[0].spot_direction = {q14(0), q14(0), q14(-1)};
  many[0].cos_cutoff = Q2_14::from_raw(-1);  // cutoff beyond 90°
  CHECK(validate(p) == Status::kBadLight);
  many[0].cos_cutoff = Q2_14::zero();
  many[0].spot_exponent = kMaxSpotExponent + 1;
  CHECK(validate(p) == Status::kBadLight);
  LightingSetup s;
  CHECK(prepare_lighting(p, Material{}, &s) == Status::kBadLight);
}

TEST_CASE("out of range: rsqrt, recip and mant_to_fixed saturate; normalize rejects the zero vector") {
  CHECK(rsqrt(0).mant == UINT32_MAX);
  CHECK(recip(0).mant == UINT32_MAX);
  CHECK(mant_to_fixed(Mant{1u << 30, 0}, 16) == UINT32_MAX);
  CHECK(mant_to_fixed(Mant{1u << 30, 100}, 16) == 0);
  Vec3u n = raw3u(1, 2, 3);
  CHECK(!normalize(0, 0, 0, &n));
  CHECK(n == raw3u(1, 2, 3));                             // untouched
  CHECK(normalize(INT32_MIN, INT32_MIN, INT32_MIN, &n));  // the most negative vector is fine
  CHECK(n.x.raw() < -9000);
  CHECK(!normalize64(0, 0, 0, &n));
  CHECK(mul_q16_sat(UINT32_MAX, UINT32_MAX) == UINT32_MAX);
  CHECK(add_sat_u32(UINT32_MAX, 1) == UINT32_MAX);
  CHECK(make_pow(5000).n == 2048);               // exponents above 2048 clamp
  CHECK(pow_t(make_pow(32), 1u << 29) == 0);     // t ≥ 1 (cos ≤ 0) gives 0
  CHECK(pow_t(make_pow(0), 1u << 30) == 65536);  // 0^0 = 1
}

TEST_CASE("out of range: meshes with null arrays, zero counts or indices past the vertices are rejected") {
  const Vec3q p[3] = {};
  const uint16_t idx[3] = {0, 1, 3};
  Mesh m;
  CHECK(m.validate() == Status::kBadMesh);
  m.positions = p;
  m.indices = idx;
  m.vertex_count = 3;
  m.triangle_count = 1;
  CHECK(m.validate() == Status::kBadMesh);  // index 3 ≥ vertex_count
  const uint16_t ok[3] = {0, 1, 2};
  m.indices = ok;
  CHECK(m.validate() == Status::kOk);
  m.material.shininess = 4000;
  CHECK(m.validate() == Status::kBadMaterial);
}

TEST_CASE("out of range: estimate_normals rejects edges past 256 units and survives 3000 faces at one vertex") {
  Vec3<int32_t> scratch[4];
  Vec3u out[4];
  const Vec3q far_apart[3] = {{q16(0), q16(0), q16(0)}, {q16(300), q16(0), q16(0)}, {q16(0), q16(1), q16(0)}};
  const uint16_t tri[3] = {0, 1, 2};
  CHECK(estimate_normals(far_apart, 3, tri, 1, scratch, out) == Status::kOutOfRange);
  const uint16_t bad[3] = {0, 1, 7};
  CHECK(estimate_normals(far_apart, 3, bad, 1, scratch, out) == Status::kBadMesh);
  // 3000 equal faces of the largest allowed size around vertex 0 (all facing +z): the
  // per-vertex sum of 3000 scaled cross products must not overflow int32.
  const int faces = 3000;
  std::vector<Vec3q> pos = {{q16(0), q16(0), q16(0)}, {q16(255), q16(0), q16(0)}, {q16(0), q16(255), q16(0)}};
  std::vector<uint16_t> idx;
  for (int f = 0; f < faces; ++f) idx.insert(idx.end(), {0, 1, 2});
  std::vector<Vec3<int32_t>> sc(3);
  std::vector<Vec3u> nn(3);
  REQUIRE(estimate_normals(pos.data(), 3, idx.data(), static_cast<uint16_t>(faces), sc.data(), nn.data()) ==
          Status::kOk);
  for (const Vec3u& v : nn) {
    CHECK(v.x.raw() == 0);
    CHECK(v.y.raw() == 0);
    CHECK(v.z.raw() == 16384);
  }
}

TEST_CASE("out of range: for_each_span with an empty width or row range reports nothing") {
  const int32_t x[3] = {0, 1600, 0}, y[3] = {0, 0, 1600};
  int spans = 0;
  scanline::for_each_span(x, y, 0, 0, 100, [&](int32_t, int32_t, int32_t) { ++spans; });
  scanline::for_each_span(x, y, -5, 0, 100, [&](int32_t, int32_t, int32_t) { ++spans; });
  scanline::for_each_span(x, y, 100, 50, 50, [&](int32_t, int32_t, int32_t) { ++spans; });
  scanline::for_each_span(x, y, 100, 80, 10, [&](int32_t, int32_t, int32_t) { ++spans; });
  CHECK(spans == 0);
}

TEST_CASE("out of range: draw, prepare and raster return a status for every bad argument") {
  Draw d;
  d.set_mesh(triangle({q16(-1), q16(-1), q16(0)}, {q16(1), q16(-1), q16(0)}, {q16(0), q16(1), q16(0)}));
  Frame f(16, 12);
  REQUIRE(d.draw(f) == Status::kOk);
  Prepared p;
  CHECK(prepare(d.call, 0, 12, d.scratch.data(), 3, &p) == Status::kBadBuffer);
  CHECK(prepare(d.call, 16, 12, nullptr, 3, &p) == Status::kScratchTooSmall);
  CHECK(prepare(d.call, 16, 12, d.scratch.data(), 2, &p) == Status::kScratchTooSmall);
  DrawCall no_cam = d.call;
  no_cam.camera = nullptr;
  CHECK(prepare(no_cam, 16, 12, d.scratch.data(), 3, &p) == Status::kBadCamera);
  CHECK(prepare(d.call, 16, 12, d.scratch.data(), 3, nullptr) == Status::kBadArgument);
  REQUIRE(prepare(d.call, 16, 12, d.scratch.data(), 3, &p) == Status::kOk);
  Frame other(17, 12);
  CHECK(raster(p, other.target()) == Status::kBufferMismatch);
  CHECK(raster(Prepared{}, f.target()) == Status::kBufferMismatch);
  Light lights[kMaxLights + 1];
  d.call.lighting.lights = lights;
  d.call.lighting.light_count = kMaxLights + 1;
  CHECK(fixshade::draw(d.call, f.target(), d.scratch.data(), 3) == Status::kTooManyLights);
  CHECK(std::string(to_string(static_cast<Status>(200))) == "unknown status");
}
