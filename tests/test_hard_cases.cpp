// Numerically hard cases (issue 3 §1, §3): each TEST_CASE holds one promise listed in
// docs/hard-cases.md. Host-side test code: double is allowed here, never in lib/.
#include <doctest/doctest.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "fixshade/camera.hpp"
#include "fixshade/internal/pipeline.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/render.hpp"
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
      : w(w_), h(h_), stride(w_ + 5), color(static_cast<size_t>(stride * h + 2 * kPad), kGuard), depth(color.size(), kGuard) {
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
    *sx = std::llround(8.0 * w * (cx / cw + 1));
    *sy = std::llround(8.0 * h * (1 - cy / cw));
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
      const int64_t cx = int64_t{px} * 16 + 8, cy = int64_t{py} * 16 + 8;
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
      const int32_t c[3][4] = {{-20000 * 65536, 0, 0, 1 << 16}, {2000 << 16, -(3000 << 16), 0, big_w},
                               {2000 << 16, 6000 << 16, 0, big_w}};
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
