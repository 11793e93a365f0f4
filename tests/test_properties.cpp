// SPDX-License-Identifier: MIT
// Property tests (docs/hard-cases.md): seeded random inputs, a few thousand per property in CI;
// FIXSHADE_PROPERTY_CASES=N multiplies the counts for a longer run on demand (N = 1 is the
// CI default, e.g. N = 100 for a long run). Each failure prints the seed and the case.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "fixshade/camera.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/render.hpp"
#include "raster_reference.hpp"
#include "test_meshes.hpp"

using namespace fixshade;
using fixshade::scanline::for_each_span;
using fixshade::scanline::kMaxCoord;
constexpr int32_t kS = fixshade::scanline::kSubpixel, kH = fixshade::scanline::kHalf;
using fixshade::testing::covers;
using fixshade::testing::q14;
using fixshade::testing::q16;

namespace {

int scale_factor() {
  const char* s = std::getenv("FIXSHADE_PROPERTY_CASES");
  const int n = s != nullptr ? std::atoi(s) : 1;
  return n < 1 ? 1 : n;
}
int cases(int base) {
  return base * scale_factor();
}

int32_t clamp_coord(int64_t v) {
  return static_cast<int32_t>(std::clamp<int64_t>(v, -kMaxCoord, kMaxCoord));
}

// A random coordinate around `centre`, at a random scale from sub-pixel to the whole
// representable range, sometimes snapped to a pixel centre or a pixel edge, sometimes at
// the limits exactly.
int32_t random_coord(std::mt19937& rng, int32_t centre) {
  const int mode = static_cast<int>(rng() % 8);
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  switch (mode) {
    case 0:
      return clamp_coord(uni(-kMaxCoord, kMaxCoord));
    case 1:
      return clamp_coord(centre + uni(-32, 32));
    case 2:
      return clamp_coord(centre + uni(-512, 512));
    case 3:
      return clamp_coord(centre + uni(-8192, 8192));
    case 4:
      return clamp_coord(centre + uni(-64, 64) * kS + kH);  // pixel centre
    case 5:
      return clamp_coord(centre + uni(-64, 64) * kS);  // pixel edge
    case 6:
      return (rng() & 1) != 0 ? kMaxCoord : -kMaxCoord;
    default:
      return clamp_coord(centre + uni(-2048, 2048));
  }
}

struct Tri {
  int32_t x[3], y[3];
};

// Compares for_each_span with the reference over the window [0, w) × [rb, rb + h). Returns
// the number of differing pixels (0 expected) and checks the span contract on the way.
int compare_window(const Tri& t, int32_t w, int32_t rb, int32_t h) {
  std::vector<uint8_t> hit(static_cast<size_t>(w * h), 0);
  int contract = 0;
  int32_t last = INT32_MIN;
  for_each_span(t.x, t.y, w, rb, rb + h, [&](int32_t py, int32_t x0, int32_t x1) {
    if (py < rb || py >= rb + h || x0 < 0 || x1 > w || x0 >= x1 || py <= last) {
      ++contract;
      return;
    }
    last = py;
    for (int32_t px = x0; px < x1; ++px) ++hit[static_cast<size_t>((py - rb) * w + px)];
  });
  int bad = contract;
  for (int32_t py = rb; py < rb + h; ++py)
    for (int32_t px = 0; px < w; ++px) {
      const int got = hit[static_cast<size_t>((py - rb) * w + px)];
      const int want = covers(t.x, t.y, px, py) ? 1 : 0;
      bad += got != want ? 1 : 0;
    }
  return bad;
}

}  // namespace

TEST_CASE("property: random triangles over the whole representable range match the exact 64-bit rule pixel for pixel") {
  std::mt19937 rng(20240601u);
  const int n = cases(3000);
  int failures = 0;
  for (int i = 0; i < n && failures < 5; ++i) {
    // The window: 48×48 pixels at columns [0, 48), rows anywhere in the range.
    const int32_t w = 48, h = 48;
    const int32_t rb = std::uniform_int_distribution<int32_t>(-4096, 4096 - h)(rng);
    const int32_t cx = (rng() % 4 == 0) ? std::uniform_int_distribution<int32_t>(-kMaxCoord, kMaxCoord)(rng) : w * kH;
    const int32_t cy =
        (rng() % 4 == 0) ? std::uniform_int_distribution<int32_t>(-kMaxCoord, kMaxCoord)(rng) : (rb + h / 2) * kS;
    Tri t;
    for (int k = 0; k < 3; ++k) {
      t.x[k] = random_coord(rng, cx);
      t.y[k] = random_coord(rng, cy);
    }
    if (i % 16 == 0) {  // collinear: the third vertex on the line through the first two
      const int64_t dx = t.x[1] - t.x[0], dy = t.y[1] - t.y[0];
      const int64_t k = static_cast<int64_t>(rng() % 3) - 1;
      t.x[2] = clamp_coord(t.x[0] + k * dx / 2 * 2);
      t.y[2] = clamp_coord(t.y[0] + k * dy / 2 * 2);
    }
    const int bad = compare_window(t, w, rb, h);
    if (bad != 0) {
      ++failures;
      INFO("case " << i << ": (" << t.x[0] << "," << t.y[0] << ") (" << t.x[1] << "," << t.y[1] << ") (" << t.x[2]
                   << "," << t.y[2] << ") rows " << rb << "+" << h);
      CHECK(bad == 0);
    }
  }
  CHECK(failures == 0);
}

TEST_CASE("property: the rasteriser's row and width clipping never changes which pixels are covered") {
  // The same triangle drawn into a large window and into random sub-windows (narrower width,
  // other row ranges) reports the same pixels inside the sub-window.
  std::mt19937 rng(77u);
  const int n = cases(400);
  for (int i = 0; i < n; ++i) {
    Tri t;
    for (int k = 0; k < 3; ++k) {
      t.x[k] = random_coord(rng, 64 * 8);
      t.y[k] = random_coord(rng, 64 * 8);
    }
    std::vector<uint8_t> big(128 * 128, 0);
    for_each_span(t.x, t.y, 128, 0, 128, [&](int32_t py, int32_t x0, int32_t x1) {
      for (int32_t px = x0; px < x1; ++px) big[static_cast<size_t>(py * 128 + px)] = 1;
    });
    const int32_t w = std::uniform_int_distribution<int32_t>(1, 128)(rng);
    const int32_t r0 = std::uniform_int_distribution<int32_t>(0, 127)(rng);
    const int32_t r1 = std::uniform_int_distribution<int32_t>(r0 + 1, 128)(rng);
    std::vector<uint8_t> sub(128 * 128, 0);
    for_each_span(t.x, t.y, w, r0, r1, [&](int32_t py, int32_t x0, int32_t x1) {
      for (int32_t px = x0; px < x1; ++px) sub[static_cast<size_t>(py * 128 + px)] = 1;
    });
    int bad = 0;
    for (int32_t py = 0; py < 128; ++py)
      for (int32_t px = 0; px < 128; ++px) {
        const bool inside = px < w && py >= r0 && py < r1;
        const uint8_t want = inside ? big[static_cast<size_t>(py * 128 + px)] : 0;
        bad += sub[static_cast<size_t>(py * 128 + px)] != want ? 1 : 0;
      }
    INFO("case " << i);
    REQUIRE(bad == 0);
  }
}

namespace {

struct V3d {
  double x, y, z;
};

// Rotation by random angles about x, y and z, then a translation.
struct Pose {
  double r[3][3];
  V3d t;
  V3d apply(V3d p) const {
    return {r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z + t.x, r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z + t.y,
            r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z + t.z};
  }
};
Pose random_pose(std::mt19937& rng, V3d t) {
  std::uniform_real_distribution<double> ang(0, 6.283185307179586);
  const double a = ang(rng), b = ang(rng), c = ang(rng);
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
  // Rz(c)·Ry(b)·Rx(a)
  Pose p{{{cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa},
          {sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa},
          {-sb, cb * sa, cb * ca}},
         t};
  return p;
}

// Counts per pixel of a list of screen triangles drawn with for_each_span.
struct Counts {
  int32_t w, h;
  std::vector<int> n;
  Counts(int32_t w_, int32_t h_) : w(w_), h(h_), n(static_cast<size_t>(w_ * h_), 0) {}
  void draw(const int32_t x[3], const int32_t y[3]) {
    for_each_span(x, y, w, 0, h, [&](int32_t py, int32_t x0, int32_t x1) {
      for (int32_t px = x0; px < x1; ++px) ++n[static_cast<size_t>(py * w + px)];
    });
  }
  int at(int32_t px, int32_t py) const { return n[static_cast<size_t>(py * w + px)]; }
};

// Eye-space point → subpixels with a 90° perspective over a w×h frame, rounded.
void project(V3d e, int32_t w, int32_t h, int32_t* sx, int32_t* sy) {
  const double xn = e.x / -e.z, yn = e.y / -e.z * w / h;
  *sx = clamp_coord(std::llround(kH * double(w) * (xn + 1)));
  *sy = clamp_coord(std::llround(kH * double(h) * (1 - yn)));
}

testing::OwnedMesh torus(double R, double r, int seg, int sides) {
  testing::OwnedMesh m;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < seg; ++i)
    for (int j = 0; j < sides; ++j) {
      const double u = 2 * pi * i / seg, v = 2 * pi * j / sides;
      m.positions.push_back(
          {q16((R + r * std::cos(v)) * std::cos(u)), q16(r * std::sin(v)), q16(-(R + r * std::cos(v)) * std::sin(u))});
      m.normals.push_back({q14(std::cos(v) * std::cos(u)), q14(std::sin(v)), q14(-std::cos(v) * std::sin(u))});
    }
  auto id = [&](int i, int j) { return static_cast<uint16_t>((i % seg) * sides + (j % sides)); };
  for (int i = 0; i < seg; ++i)
    for (int j = 0; j < sides; ++j) {
      const uint16_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

V3d pos_of(const testing::OwnedMesh& m, size_t i) {
  return {m.positions[i].x.raw() / 65536.0, m.positions[i].y.raw() / 65536.0, m.positions[i].z.raw() / 65536.0};
}

}  // namespace

// Snapping vertices to 1/16 pixel can flip the winding of a sliver that is nearly edge-on
// (at a silhouette, near the horizon): it then overlaps its neighbours. What stays exact is
// the signed count: front-facing minus back-facing triangles covering a centre is the
// winding number of the snapped surface — 0 outside and inside a closed surface's image
// when seen from outside, ±1 on a single-layer surface. So a closed mesh covers each pixel
// an even number of times, half of them by front faces.
TEST_CASE("property: a closed mesh covers every pixel an even number of times, exactly half of them by front faces") {
  std::mt19937 rng(4242u);
  const int n = cases(40);
  const testing::OwnedMesh sphere = testing::uv_sphere(1.0, 32, 16);
  const testing::OwnedMesh ring = torus(1.0, 0.35, 24, 12);
  int64_t more_than_twice = 0, covered_total = 0;
  for (int i = 0; i < n; ++i) {
    const bool convex = i % 2 == 0;
    const testing::OwnedMesh& m = convex ? sphere : ring;
    std::uniform_real_distribution<double> off(-2.5, 2.5), dist(2.2, 12.0);
    const Pose pose = random_pose(rng, {off(rng), off(rng), -dist(rng)});
    const int32_t w = 64 + static_cast<int32_t>(rng() % 64), h = 48 + static_cast<int32_t>(rng() % 48);
    std::vector<int32_t> sx(m.positions.size()), sy(m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) project(pose.apply(pos_of(m, v)), w, h, &sx[v], &sy[v]);
    Counts all(w, h), front(w, h);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const int32_t x[3] = {sx[m.indices[t]], sx[m.indices[t + 1]], sx[m.indices[t + 2]]};
      const int32_t y[3] = {sy[m.indices[t]], sy[m.indices[t + 1]], sy[m.indices[t + 2]]};
      all.draw(x, y);
      const int64_t area2 = int64_t{x[1] - x[0]} * (y[2] - y[0]) - int64_t{x[2] - x[0]} * (y[1] - y[0]);
      if (area2 < 0) front.draw(x, y);  // counter-clockwise in y-up NDC: front
    }
    int bad = 0;
    size_t first = 0;
    for (size_t p = 0; p < all.n.size(); ++p) {
      if (front.n[p] * 2 != all.n[p] && bad++ == 0) first = p;
      covered_total += all.n[p] != 0 ? 1 : 0;
      more_than_twice += convex && all.n[p] > 2 ? 1 : 0;
    }
    INFO("case " << i << " " << std::string(convex ? "sphere" : "torus") << " frame " << w << "x" << h
                 << "; first bad pixel " << first % static_cast<size_t>(w) << "," << first / static_cast<size_t>(w)
                 << ": " << all.n[first] << " hits, " << front.n[first] << " front");
    CHECK(bad == 0);
  }
  // Folded slivers are rare: a convex mesh covers almost every pixel of its image exactly twice.
  MESSAGE("convex mesh pixels covered more than twice: " << more_than_twice << " of " << covered_total);
  CHECK(more_than_twice * 200 < covered_total);
}

TEST_CASE("property: fans of 64 to 400 slivers around a shared vertex, and jittered grids, cover each pixel once") {
  std::mt19937 rng(5150u);
  const int n = cases(120);
  for (int i = 0; i < n; ++i) {
    const int32_t w = 48, h = 40;
    Counts c(w, h);
    if (i % 2 == 0) {
      // Fan: centre anywhere in the frame (sometimes exactly on a centre or an edge), rim on a
      // circle large enough to enclose the frame, 64..400 slivers.
      int32_t cx = static_cast<int32_t>(rng() % (w * kS)), cy = static_cast<int32_t>(rng() % (h * kS));
      if (i % 6 == 0) cx = cx / kS * kS + kH, cy = cy / kS * kS + kH;
      if (i % 6 == 2) cx = cx / kS * kS, cy = cy / kS * kS;
      const int k = 64 + static_cast<int>(rng() % 337);
      const double r = kS * static_cast<double>(80 + rng() % 4000), phase = static_cast<double>(rng() % 1000) / 1000.0;
      std::vector<int32_t> rx(static_cast<size_t>(k)), ry(static_cast<size_t>(k));
      for (int j = 0; j < k; ++j) {
        const double a = 6.283185307179586 * (j + phase) / k;
        rx[static_cast<size_t>(j)] = clamp_coord(std::llround(cx + r * std::cos(a)));
        ry[static_cast<size_t>(j)] = clamp_coord(std::llround(cy + r * std::sin(a)));
      }
      for (int j = 0; j < k; ++j) {
        const size_t a = static_cast<size_t>(j), b = static_cast<size_t>((j + 1) % k);
        const int32_t x[3] = {cx, rx[a], rx[b]}, y[3] = {cy, ry[a], ry[b]};
        c.draw(x, y);
      }
    } else {
      // Grid: (N+1)² vertices jittered by up to ±0.2 cell (quads stay convex), rotated, enclosing the frame.
      const int N = 6 + static_cast<int>(rng() % 20);
      const double cell = kS * (140.0 / N), ang = static_cast<double>(rng() % 6283) / 1000.0;
      std::uniform_real_distribution<double> jit(-0.2, 0.2);
      std::vector<int32_t> gx(static_cast<size_t>((N + 1) * (N + 1))), gy(gx.size());
      for (int a = 0; a <= N; ++a)
        for (int b = 0; b <= N; ++b) {
          const bool edge = a == 0 || b == 0 || a == N || b == N;
          const double u = (b - N / 2.0 + (edge ? 0 : jit(rng))) * cell,
                       v = (a - N / 2.0 + (edge ? 0 : jit(rng))) * cell;
          gx[static_cast<size_t>(a * (N + 1) + b)] =
              clamp_coord(std::llround(w * kH + u * std::cos(ang) - v * std::sin(ang)));
          gy[static_cast<size_t>(a * (N + 1) + b)] =
              clamp_coord(std::llround(h * kH + u * std::sin(ang) + v * std::cos(ang)));
        }
      auto g = [&](int a, int b) { return static_cast<size_t>(a * (N + 1) + b); };
      for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b) {
          // Alternate the diagonal, so both kinds of shared edge occur.
          const bool flip = (a + b) % 2 == 0;
          const size_t p0 = g(a, b), p1 = g(a, b + 1), p2 = g(a + 1, b + 1), p3 = g(a + 1, b);
          const size_t t1[3] = {p0, p1, flip ? p2 : p3}, t2[3] = {flip ? p0 : p1, p2, p3};
          for (const size_t* t : {t1, t2}) {
            const int32_t x[3] = {gx[t[0]], gx[t[1]], gx[t[2]]}, y[3] = {gy[t[0]], gy[t[1]], gy[t[2]]};
            c.draw(x, y);
          }
        }
    }
    int bad = 0;
    for (int v : c.n) bad += v == 1 ? 0 : 1;
    INFO("case " << i << " " << std::string(i % 2 == 0 ? "fan" : "grid"));
    CHECK(bad == 0);
  }
}

namespace {

// A frame with guard words before, after and between rows (stride > width).
struct GuardedFrame {
  static constexpr uint16_t kGuard = 0xA5C3;
  static constexpr int32_t kPad = 40;
  int32_t w, h, stride;
  std::vector<uint16_t> color, depth;
  GuardedFrame(int32_t w_, int32_t h_, int32_t extra)
      : w(w_),
        h(h_),
        stride(w_ + extra),
        color(static_cast<size_t>(stride * h + 2 * kPad), kGuard),
        depth(color.size(), kGuard) {
    view_c().fill(0);
    view_d().fill(kDepthClear);
  }
  ColorView view_c() { return {color.data() + kPad, w, h, stride}; }
  DepthView view_d() { return {depth.data() + kPad, w, h, stride}; }
  Target target() { return {view_c(), view_d(), w, h, 0}; }
  int outside_writes() const {
    int bad = 0;
    for (size_t i = 0; i < color.size(); ++i) {
      const bool inside = i >= size_t{kPad} && i < size_t{kPad} + static_cast<size_t>(stride * h) &&
                          static_cast<int32_t>(i - size_t{kPad}) % stride < w;
      if (!inside) bad += (color[i] != kGuard ? 1 : 0) + (depth[i] != kGuard ? 1 : 0);
    }
    return bad;
  }
};

struct Scene {
  testing::OwnedMesh owned;
  Mesh mesh;
  Camera cam;
  Light light;
  DrawCall call;
  std::vector<PreparedVertex> scratch;
  std::vector<uint8_t> counts;

  explicit Scene(testing::OwnedMesh m) : owned(std::move(m)) {
    mesh = owned.mesh();
    mesh.material.ambient = rgb_ratio(1, 1, 1, 4);
    mesh.material.diffuse = rgb_ratio(3, 2, 1, 4);
    mesh.material.specular = rgb_ratio(1, 1, 1, 2);
    mesh.material.shininess = 20;
    light.type = LightType::kDirectional;
    light.direction = {q14(0), q14(0.6), q14(0.8)};
    light.diffuse = rgb_ratio(1, 1, 1, 1);
    light.specular = rgb_ratio(1, 1, 1, 1);
    call.mesh = &mesh;
    call.camera = &cam;
    call.lighting.global_ambient = rgb_ratio(1, 1, 1, 1);
    call.lighting.lights = &light;
    call.lighting.light_count = 1;
    scratch.resize(mesh.vertex_count);
  }
  bool look(V3d eye, V3d target, V3d up = {0, 1, 0}) {
    return look_at({q16(eye.x), q16(eye.y), q16(eye.z)}, {q16(target.x), q16(target.y), q16(target.z)},
                   {q16(up.x), q16(up.y), q16(up.z)}, &cam.view) == Status::kOk;
  }
  void perspective_(int deg, int32_t w, int32_t h, double n, double f) {
    REQUIRE(perspective(Angle::degrees(deg), w, h, q16(n), q16(f), &cam.projection) == Status::kOk);
  }
  Status draw(GuardedFrame& f) {
    counts.assign(static_cast<size_t>(f.w * f.h), 0);
    call.options.coverage_counts = counts.data();
    return fixshade::draw(call, f.target(), scratch.data(), static_cast<uint32_t>(scratch.size()));
  }
};

V3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  for (;;) {
    const V3d v{g(rng), g(rng), g(rng)};
    const double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (l > 1e-3) return {v.x / l, v.y / l, v.z / l};
  }
}

// A flat square grid of (n+1)² vertices in the plane y = 0, side 2·half, facing +y.
testing::OwnedMesh floor_grid(int n, double half) {
  testing::OwnedMesh m;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      m.positions.push_back({q16(-half + 2 * half * b / n), q16(0), q16(-half + 2 * half * a / n)});
      m.normals.push_back({q14(0), q14(1), q14(0)});
    }
  auto id = [&](int a, int b) { return static_cast<uint16_t>(a * (n + 1) + b); };
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      m.indices.insert(m.indices.end(),
                       {id(a, b), id(a + 1, b), id(a + 1, b + 1), id(a, b), id(a + 1, b + 1), id(a, b + 1)});
  return m;
}

}  // namespace

namespace {

// Records the triangles the pipeline rasterised.
struct Recorder final : TriangleSink {
  std::vector<TracedTriangle> tris;
  void triangle(const TracedTriangle& t) override { tris.push_back(t); }
};

// Per pixel: covering traced triangles, and their signed count (+1 front, −1 back).
struct Winding {
  std::vector<int> count, sign;
  Winding(const std::vector<TracedTriangle>& tris, int32_t w, int32_t h)
      : count(static_cast<size_t>(w * h), 0), sign(count.size(), 0) {
    for (const TracedTriangle& t : tris) {
      const int64_t area2 = int64_t{t.x[1] - t.x[0]} * (t.y[2] - t.y[0]) - int64_t{t.x[2] - t.x[0]} * (t.y[1] - t.y[0]);
      for (int32_t py = 0; py < h; ++py)
        for (int32_t px = 0; px < w; ++px)
          if (covers(t.x, t.y, px, py)) {
            ++count[static_cast<size_t>(py * w + px)];
            sign[static_cast<size_t>(py * w + px)] += area2 < 0 ? 1 : -1;
          }
    }
  }
};

}  // namespace

TEST_CASE(
    "property: through the whole pipeline a sphere's coverage is the exact coverage of its traced triangles, with "
    "winding 0 outside and 1 inside") {
  std::mt19937 rng(8086u);
  const int n = cases(60);
  Scene s(testing::uv_sphere(1.0, 24, 12));
  s.call.options.shading = ShadingMode::kFlat;
  for (int i = 0; i < n; ++i) {
    const int32_t w = 40 + static_cast<int32_t>(rng() % 50), h = 30 + static_cast<int32_t>(rng() % 40);
    GuardedFrame f(w, h, 3);
    const bool inside = i % 3 == 2;
    const V3d dir = random_unit(rng);
    const double dist = inside ? 0.5 * std::uniform_real_distribution<double>(0, 1)(rng)
                               : std::uniform_real_distribution<double>(1.3, 14)(rng);
    const V3d eye{dir.x * dist, dir.y * dist, dir.z * dist};
    const V3d aim = random_unit(rng);
    const V3d target = inside ? V3d{eye.x + aim.x, eye.y + aim.y, eye.z + aim.z}
                              : V3d{aim.x * 0.8, aim.y * 0.8, aim.z * 0.8};  // sphere partly off screen
    if (!s.look(eye, target) && !s.look(eye, target, {1, 0, 0})) continue;
    s.perspective_(40 + static_cast<int>(rng() % 100), w, h, inside ? 0.05 : 0.1, 100);
    Recorder rec;
    s.call.options.trace = &rec;
    s.call.options.cull_back = false;
    REQUIRE(s.draw(f) == Status::kOk);
    const std::vector<uint8_t> both = s.counts;
    const Winding wn(rec.tris, w, h);
    s.call.options.cull_back = true;
    Recorder rec_front;
    s.call.options.trace = &rec_front;
    GuardedFrame g(w, h, 3);
    REQUIRE(s.draw(g) == Status::kOk);
    s.call.options.trace = nullptr;
    const Winding wf(rec_front.tris, w, h);
    int bad_cover = 0, bad_winding = 0, bad_cull = 0;
    for (size_t p = 0; p < both.size(); ++p) {
      bad_cover += both[p] != wn.count[p] || s.counts[p] != wf.count[p] ? 1 : 0;
      bad_winding += wn.sign[p] != (inside ? -1 : 0) ? 1 : 0;  // from inside every face is a back face
      bad_cull += !inside && s.counts[p] * 2 != both[p] ? 1 : 0;
    }
    INFO("case " << i << " eye " << eye.x << "," << eye.y << "," << eye.z << " frame " << w << "x" << h);
    CHECK(bad_cover == 0);
    CHECK(bad_winding == 0);
    CHECK(bad_cull == 0);
    CHECK(f.outside_writes() == 0);
    CHECK(g.outside_writes() == 0);
  }
}

TEST_CASE(
    "property: a floor the camera cuts through (near-plane and guard-band crossings) has winding 0 or 1 and no holes") {
  std::mt19937 rng(1999u);
  const int n = cases(60);
  Scene s(floor_grid(16, 40.0));
  s.call.options.shading = ShadingMode::kGouraud;
  s.call.options.cull_back = false;
  int64_t doubles_total = 0, covered_total = 0;
  for (int i = 0; i < n; ++i) {
    const int32_t w = 48 + static_cast<int32_t>(rng() % 40), h = 36 + static_cast<int32_t>(rng() % 30);
    GuardedFrame f(w, h, 2);
    // The eye just above, on or just below the plane, looking along it or through it.
    std::uniform_real_distribution<double> u(-1, 1);
    const V3d eye{u(rng) * 10, u(rng) * 0.3, u(rng) * 10};
    const V3d d = random_unit(rng);
    const V3d target{eye.x + d.x, eye.y + d.y * 0.5, eye.z + d.z};
    if (!s.look(eye, target) && !s.look(eye, target, {1, 0, 0})) continue;
    s.perspective_(50 + static_cast<int>(rng() % 90), w, h, 0.05 + 0.5 * (u(rng) + 1), 200);
    Recorder rec;
    s.call.options.trace = &rec;
    REQUIRE(s.draw(f) == Status::kOk);
    s.call.options.trace = nullptr;
    const Winding wn(rec.tris, w, h);
    const int side = eye.y >= 0 ? 1 : -1;  // seen from above the floor is front-facing
    int bad_cover = 0, bad_winding = 0, holes = 0;
    auto c = [&](int32_t x, int32_t y) { return s.counts[static_cast<size_t>(y * w + x)]; };
    for (int32_t y = 0; y < h; ++y)
      for (int32_t x = 0; x < w; ++x) {
        const size_t p = static_cast<size_t>(y * w + x);
        bad_cover += c(x, y) != wn.count[p] ? 1 : 0;
        // Winding 0 or 1 (a folded sliver at the floor's far edge adds a front and a back hit).
        bad_winding += wn.sign[p] != 0 && wn.sign[p] != side ? 1 : 0;
        bad_winding += (c(x, y) - (wn.sign[p] != 0 ? 1 : 0)) % 2 != 0 ? 1 : 0;
        doubles_total += c(x, y) > 1 ? 1 : 0;
        covered_total += c(x, y) != 0 ? 1 : 0;
        // The visible floor is convex on screen: an uncovered centre between two covered
        // neighbours (in a row or a column) is a hole.
        if (c(x, y) == 0 &&
            ((x > 0 && x + 1 < w && c(x - 1, y) && c(x + 1, y)) || (y > 0 && y + 1 < h && c(x, y - 1) && c(x, y + 1))))
          ++holes;
      }
    INFO("case " << i << " eye " << eye.x << "," << eye.y << "," << eye.z << " frame " << w << "x" << h << ": "
                 << bad_cover << " coverage, " << bad_winding << " winding, " << holes << " holes");
    CHECK(bad_cover == 0);
    CHECK(bad_winding == 0);
    CHECK(holes == 0);
    CHECK(f.outside_writes() == 0);
  }
  MESSAGE("floor pixels covered twice (a folded sliver at the horizon): " << doubles_total << " of " << covered_total);
}
