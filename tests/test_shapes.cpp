// SPDX-License-Identifier: MIT
// fixshade/shapes.hpp: the counts and their limits; the statuses (bad parameters, null and short
// buffers, nothing written on error); every vertex of a sweep of spheres, tori, cubes and planes
// against the bounds the header states; closed and consistently wound surfaces, outward normals,
// texture coordinates without a jump and not mirrored; the same triangles as host_sim's double
// primitives; constexpr instances (the benchmark's sphere among them) in static_asserts; drawn
// meshes cover no pixel twice.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "fixshade/buffer.hpp"
#include "fixshade/camera.hpp"
#include "fixshade/render.hpp"
#include "fixshade/shapes.hpp"
#include "primitives.hpp"

using namespace fixshade;

// ---- compile time: a firmware's constexpr meshes ----------------------------------------------

namespace {
constexpr SphereShape kBenchShape{Q16_16::one(), 32, 16, Seam::kShared};
constexpr ShapeCounts kBenchCounts = shape_counts(kBenchShape);
static_assert(kBenchCounts.status == Status::kOk && kBenchCounts.vertices == 482 && kBenchCounts.triangles() == 960);
constexpr auto kBenchSphere = make_shape_data<kBenchCounts.vertices, kBenchCounts.indices>(kBenchShape);
static_assert(kBenchSphere.status == Status::kOk);
static_assert(kBenchSphere.positions[0] == raw3(0, 65536, 0) && kBenchSphere.positions[481] == raw3(0, -65536, 0));
static_assert(kBenchSphere.positions[1] == raw3(12785, 64277, 0));  // ring 1 at 11.25°: sin, cos rounded
static_assert(kBenchSphere.normals[1] == raw3u(3196, 16069, 0));
static_assert(kBenchSphere.indices[0] == 0 && kBenchSphere.indices[1] == 1 && kBenchSphere.indices[2] == 2);
static_assert(kBenchSphere.mesh(Material{}).vertex_count == 482 && kBenchSphere.mesh(Material{}).texcoords == nullptr);

constexpr CubeShape kCubeShape{Q16_16::from_int(2)};
constexpr auto kCube = make_shape_data<24, 36, true>(kCubeShape);
static_assert(kCube.status == Status::kOk && kCube.counts.vertices == 24 && kCube.counts.triangles() == 12);
static_assert(kCube.positions[0] == raw3(65536, -65536, 65536));  // +x face, (s, t) = (0, 0)
static_assert(kCube.texcoords[2].s == Q16_16::one() && kCube.texcoords[2].t == Q16_16::one());
static_assert(kCube.mesh(Material{}).texcoords == kCube.texcoords);

// A bad shape is refused at compile time as well: status set, counts 0.
constexpr auto kBad = make_shape_data<24, 36>(CubeShape{Q16_16::zero()});
static_assert(kBad.status == Status::kBadShape && kBad.counts.vertices == 0);
}  // namespace

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

struct Owned {
  std::vector<Vec3q> positions;
  std::vector<Vec3u> normals;
  std::vector<TexCoord> texcoords;
  std::vector<uint16_t> indices;
  ShapeCounts counts;
  Status status = Status::kOk;
};

template <typename Shape>
Owned generate(const Shape& shape, bool textured) {
  Owned o;
  o.counts = shape_counts(shape);
  REQUIRE(o.counts.status == Status::kOk);
  o.positions.resize(o.counts.vertices);
  o.normals.resize(o.counts.vertices);
  if (textured) o.texcoords.resize(o.counts.vertices);
  o.indices.resize(o.counts.indices);
  o.status = make_shape(shape, {o.positions.data(), o.normals.data(), textured ? o.texcoords.data() : nullptr,
                                o.indices.data(), o.counts.vertices, o.counts.indices});
  REQUIRE(o.status == Status::kOk);
  return o;
}

// Binary angle units nearest to num/den of a turn (the header's rule), computed apart.
uint32_t units_of(uint32_t num, uint32_t den) {
  return static_cast<uint32_t>(std::llround(65536.0L * num / den)) & 0xFFFFu;
}
long double turn(uint32_t units) {
  return 2 * kPi * units / 65536;
}

// Largest errors seen: positions as the share of their bound used and in LSB, normals and
// texture coordinates in LSB of their formats.
struct Worst {
  long double excess = 0;       // max (|p − exact| − ½ LSB) / (size · 2^-30), size = r or R + r
  long double position = 0;     // max |p − exact|, LSB of Q16.16
  long double normal = 0;       // max |n − d|, LSB of Q2.14
  long double unit_length = 0;  // max | |n| − 1 |
  long double texcoord = 0;     // LSB of Q16.16
  void position_error(long double err_raw, long double size_raw) {
    position = std::max(position, err_raw);
    if (size_raw > 0) excess = std::max(excess, (err_raw - 0.5L) / (size_raw * std::ldexp(1.0L, -30)));
  }
};
Worst g_worst;

// size_raw: the shape's size (raw Q16.16) its bound grows with, for the statistics.
void check_position(Vec3q p, long double x, long double y, long double z, long double bound_raw,
                    long double size_raw = 0) {
  const long double e = std::max({std::fabs(p.x.raw() - x), std::fabs(p.y.raw() - y), std::fabs(p.z.raw() - z)});
  g_worst.position_error(e, size_raw);
  if (e > bound_raw) {
    CAPTURE(static_cast<double>(e));
    CAPTURE(static_cast<double>(bound_raw));
    FAIL_CHECK("position outside its bound");
  }
}

// |normal − d| ≤ 2^-15 + 4.6·2^-30 per component, and unit length within √3·2^-15 + 8·2^-30.
void check_normal(Vec3u n, long double x, long double y, long double z) {
  const long double bound = 0.5L + 4.6L * std::ldexp(1.0L, -16);
  const long double e =
      std::max({std::fabs(n.x.raw() - 16384 * x), std::fabs(n.y.raw() - 16384 * y), std::fabs(n.z.raw() - 16384 * z)});
  g_worst.normal = std::max(g_worst.normal, e);
  if (e > bound) FAIL_CHECK("normal outside its bound");
  const long double len =
      std::sqrt(static_cast<long double>(n.x.raw()) * n.x.raw() + static_cast<long double>(n.y.raw()) * n.y.raw() +
                static_cast<long double>(n.z.raw()) * n.z.raw()) /
      16384;
  g_worst.unit_length = std::max(g_worst.unit_length, std::fabs(len - 1));
  if (std::fabs(len - 1) > std::sqrt(3.0L) * std::ldexp(1.0L, -15) + 8 * std::ldexp(1.0L, -30))
    FAIL_CHECK("normal not unit length");
}

void check_texcoord(TexCoord t, long double s_exact, long double t_exact) {
  const long double e = std::max(std::fabs(t.s.raw() - 65536 * s_exact), std::fabs(t.t.raw() - 65536 * t_exact));
  g_worst.texcoord = std::max(g_worst.texcoord, e);
  if (e > 0.5L) FAIL_CHECK("texture coordinate not the nearest Q16.16 value");
}

struct D3 {
  long double x, y, z;
};
D3 pos(const Owned& o, uint32_t v) {
  return {static_cast<long double>(o.positions[v].x.raw()), static_cast<long double>(o.positions[v].y.raw()),
          static_cast<long double>(o.positions[v].z.raw())};
}
D3 cross(D3 a, D3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
D3 sub(D3 a, D3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
long double dotd(D3 a, D3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// Every triangle counter-clockwise seen from the side its vertex normals point to (the face
// normal of its positions agrees with their sum), none degenerate; with `closed`, every edge
// (between positions, so a split seam's twin vertices count as one point) used exactly once in
// each direction: a watertight, consistently wound surface. Returns the edges used once (the
// boundary of an open surface).
size_t check_topology(const Owned& o, bool closed) {
  using Key = std::tuple<int32_t, int32_t, int32_t>;
  auto key = [&](uint32_t v) { return Key{o.positions[v].x.raw(), o.positions[v].y.raw(), o.positions[v].z.raw()}; };
  std::map<std::pair<Key, Key>, int> edges;
  int wrong = 0, degenerate = 0, out_of_range = 0;
  for (uint32_t t = 0; t < o.counts.triangles(); ++t) {
    const uint32_t a = o.indices[3 * t], b = o.indices[3 * t + 1], c = o.indices[3 * t + 2];
    if (a >= o.counts.vertices || b >= o.counts.vertices || c >= o.counts.vertices) {
      ++out_of_range;
      continue;
    }
    const D3 fn = cross(sub(pos(o, b), pos(o, a)), sub(pos(o, c), pos(o, a)));
    const D3 nsum{static_cast<long double>(o.normals[a].x.raw() + o.normals[b].x.raw() + o.normals[c].x.raw()),
                  static_cast<long double>(o.normals[a].y.raw() + o.normals[b].y.raw() + o.normals[c].y.raw()),
                  static_cast<long double>(o.normals[a].z.raw() + o.normals[b].z.raw() + o.normals[c].z.raw())};
    if (key(a) == key(b) || key(b) == key(c) || key(c) == key(a) || dotd(fn, fn) == 0) ++degenerate;
    wrong += dotd(fn, nsum) <= 0;
    ++edges[{key(a), key(b)}];
    ++edges[{key(b), key(c)}];
    ++edges[{key(c), key(a)}];
  }
  CHECK(out_of_range == 0);
  CHECK(degenerate == 0);
  CHECK(wrong == 0);
  size_t boundary = 0;
  int twice = 0;
  for (const auto& [e, n] : edges) {
    twice += n != 1;
    const auto back = edges.find({e.second, e.first});
    boundary += back == edges.end();
  }
  CHECK(twice == 0);
  if (closed) CHECK(boundary == 0);
  // Every vertex is used.
  std::vector<bool> used(o.counts.vertices);
  for (uint16_t i : o.indices) used[i] = true;
  int unused = 0;
  for (bool u : used) unused += !u;
  CHECK(unused == 0);
  return boundary;
}

// Texture coordinates: in [0, 1], and every triangle counter-clockwise in (s, t) as it is in
// space seen from outside (so the image is not mirrored), spanning at most max_span (no jump
// across a seam).
void check_texture_layout(const Owned& o, long double max_span) {
  int clockwise = 0, wide = 0, outside = 0;
  for (const TexCoord& t : o.texcoords)
    outside += t.s.raw() < 0 || t.s.raw() > 65536 || t.t.raw() < 0 || t.t.raw() > 65536;
  for (uint32_t t = 0; t < o.counts.triangles(); ++t) {
    const TexCoord a = o.texcoords[o.indices[3 * t]], b = o.texcoords[o.indices[3 * t + 1]],
                   c = o.texcoords[o.indices[3 * t + 2]];
    const long double area = (static_cast<long double>(b.s.raw()) - a.s.raw()) * (c.t.raw() - a.t.raw()) -
                             (static_cast<long double>(c.s.raw()) - a.s.raw()) * (b.t.raw() - a.t.raw());
    clockwise += area <= 0;
    const int32_t s_span = std::max({a.s.raw(), b.s.raw(), c.s.raw()}) - std::min({a.s.raw(), b.s.raw(), c.s.raw()});
    const int32_t t_span = std::max({a.t.raw(), b.t.raw(), c.t.raw()}) - std::min({a.t.raw(), b.t.raw(), c.t.raw()});
    wide += std::max(s_span, t_span) > 65536 * max_span + 1;
  }
  CHECK(outside == 0);
  CHECK(clockwise == 0);
  CHECK(wide == 0);
}

// The sphere's vertices against the stated bounds, at each vertex's binary angles.
void check_sphere(const SphereShape& s) {
  const bool split = s.seam == Seam::kSplit;
  const Owned o = generate(s, split);
  const uint32_t S = s.slices, T = s.stacks, columns = split ? S + 1 : S, poles = split ? S : 1;
  const long double r = s.radius.raw();
  const long double bound = 0.5L + r * 4.6L * std::ldexp(1.0L, -30);
  CHECK(o.counts.vertices == poles * 2 + (T - 1) * columns);
  for (uint32_t j = 0; j < poles; ++j) {
    const uint32_t south = poles + (T - 1) * columns + j;
    check_position(o.positions[j], 0, r, 0, bound, r);
    check_position(o.positions[south], 0, -r, 0, bound, r);
    check_normal(o.normals[j], 0, 1, 0);
    check_normal(o.normals[south], 0, -1, 0);
    if (split) {
      check_texcoord(o.texcoords[j], (j + 0.5L) / S, 1);
      check_texcoord(o.texcoords[south], (j + 0.5L) / S, 0);
    }
  }
  for (uint32_t i = 1; i < T; ++i)
    for (uint32_t j = 0; j < columns; ++j) {
      const long double th = turn(units_of(i, 2 * T)), ph = turn(units_of(j, S));
      const long double x = std::sin(th) * std::cos(ph), y = std::cos(th), z = -std::sin(th) * std::sin(ph);
      const uint32_t v = poles + (i - 1) * columns + j;
      check_position(o.positions[v], r * x, r * y, r * z, bound, r);
      check_normal(o.normals[v], x, y, z);
      if (split) check_texcoord(o.texcoords[v], static_cast<long double>(j) / S, static_cast<long double>(T - i) / T);
    }
  if (s.radius.raw() >= 65536) check_topology(o, true);
  if (split) check_texture_layout(o, 1.0L / std::min(S, T));
}

void check_torus(const TorusShape& s) {
  const bool split = s.seam == Seam::kSplit;
  const Owned o = generate(s, split);
  const uint32_t A = s.segments, B = s.sides, rows = split ? A + 1 : A, columns = split ? B + 1 : B;
  const long double big = s.major.raw(), small = s.minor.raw();
  const long double bound = 0.5L + (big * 2.1L + small * 4.6L) * std::ldexp(1.0L, -30);
  CHECK(o.counts.vertices == rows * columns);
  for (uint32_t i = 0; i < rows; ++i)
    for (uint32_t j = 0; j < columns; ++j) {
      const long double ph = turn(units_of(i, A)), th = turn(units_of(j, B));
      const long double x = std::cos(th) * std::cos(ph), y = std::sin(th), z = -std::cos(th) * std::sin(ph);
      const uint32_t v = i * columns + j;
      check_position(o.positions[v], big * std::cos(ph) + small * x, small * y, -big * std::sin(ph) + small * z, bound,
                     big + small);
      check_normal(o.normals[v], x, y, z);
      if (split) check_texcoord(o.texcoords[v], static_cast<long double>(i) / A, static_cast<long double>(j) / B);
    }
  if (s.minor.raw() >= 16384) check_topology(o, true);
  if (split) check_texture_layout(o, 1.0L / std::min(A, B));
}

}  // namespace

TEST_CASE("shapes: counts for every tessellation, the 16-bit limits, and bad parameters") {
  for (uint32_t S = 3; S <= 64; ++S)
    for (uint32_t T = 2; T <= 64; ++T) {
      const ShapeCounts a =
          shape_counts(SphereShape{Q16_16::one(), static_cast<uint16_t>(S), static_cast<uint16_t>(T)});
      const ShapeCounts b =
          shape_counts(SphereShape{Q16_16::one(), static_cast<uint16_t>(S), static_cast<uint16_t>(T), Seam::kSplit});
      CHECK(a.vertices == S * (T - 1) + 2);
      CHECK(b.vertices == (S + 1) * (T - 1) + 2 * S);
      CHECK(a.triangles() == 2 * S * (T - 1));
      CHECK(b.indices == a.indices);
      if (T < 3) continue;
      const ShapeCounts t = shape_counts(
          TorusShape{Q16_16::one(), Q16_16::from_ratio(1, 3), static_cast<uint16_t>(S), static_cast<uint16_t>(T)});
      const ShapeCounts ts = shape_counts(TorusShape{Q16_16::one(), Q16_16::from_ratio(1, 3), static_cast<uint16_t>(S),
                                                     static_cast<uint16_t>(T), Seam::kSplit});
      CHECK(t.vertices == S * T);
      CHECK(ts.vertices == (S + 1) * (T + 1));
      CHECK(t.triangles() == 2 * S * T);
      const ShapeCounts p =
          shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), static_cast<uint16_t>(S), static_cast<uint16_t>(T)});
      CHECK(p.vertices == (S + 1) * (T + 1));
      CHECK(p.triangles() == 2 * S * T);
    }
  CHECK(shape_counts(CubeShape{}).vertices == 24);
  CHECK(shape_counts(CubeShape{}).indices == 36);

  // At the limits: vertices ≤ 65535, triangles ≤ 65535.
  CHECK(shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 1, 32766}).status == Status::kOk);  // 65534 vertices
  CHECK(shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 1, 32767}).status == Status::kBadShape);  // 65536
  CHECK(shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 180, 182}).status == Status::kOk);  // 65520 triangles
  CHECK(shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 181, 182}).status == Status::kBadShape);  // 65884
  CHECK(shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 254, 128}).status == Status::kOk);  // 33155 vertices
  CHECK(shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 255, 256}).status ==
        Status::kBadShape);                                                         // 65792 vertices
  CHECK(shape_counts(SphereShape{Q16_16::one(), 32767, 2}).status == Status::kOk);  // 65534 triangles
  CHECK(shape_counts(SphereShape{Q16_16::one(), 32767, 2, Seam::kSplit}).status ==
        Status::kBadShape);                                                               // 98303 vertices
  CHECK(shape_counts(SphereShape{Q16_16::one(), 181, 182}).status == Status::kOk);        // 65522 triangles
  CHECK(shape_counts(SphereShape{Q16_16::one(), 182, 182}).status == Status::kBadShape);  // 65884 triangles
  CHECK(shape_counts(TorusShape{Q16_16::one(), Q16_16::from_ratio(1, 2), 181, 181}).status == Status::kOk);
  CHECK(shape_counts(TorusShape{Q16_16::one(), Q16_16::from_ratio(1, 2), 181, 182}).status == Status::kBadShape);

  // Parameters out of range: counts 0 and a status.
  const ShapeCounts bad[] = {
      shape_counts(SphereShape{Q16_16::one(), 2, 16}),
      shape_counts(SphereShape{Q16_16::one(), 32, 1}),
      shape_counts(SphereShape{Q16_16::zero(), 32, 16}),
      shape_counts(SphereShape{Q16_16::from_int(-1), 32, 16}),
      shape_counts(SphereShape{Q16_16::one(), 32, 16, static_cast<Seam>(7)}),
      shape_counts(TorusShape{Q16_16::one(), Q16_16::one(), 8, 8}),  // minor = major
      shape_counts(TorusShape{Q16_16::one(), Q16_16::zero(), 8, 8}),
      shape_counts(TorusShape{Q16_16::one(), Q16_16::from_ratio(1, 2), 2, 8}),
      shape_counts(TorusShape{Q16_16::one(), Q16_16::from_ratio(1, 2), 8, 2}),
      shape_counts(CubeShape{Q16_16::from_raw(-5)}),
      shape_counts(PlaneShape{Q16_16::zero(), Q16_16::one(), 1, 1}),
      shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 0, 1}),
      shape_counts(PlaneShape{Q16_16::one(), Q16_16::one(), 1, 0}),
  };
  for (const ShapeCounts& c : bad) {
    CHECK(c.status == Status::kBadShape);
    CHECK(c.vertices == 0);
    CHECK(c.indices == 0);
  }
  // Positions past ±32768: major + minor must stay representable.
  CHECK(shape_counts(TorusShape{Q16_16::from_int(30000), Q16_16::from_int(2768), 8, 8}).status == Status::kOutOfRange);
  CHECK(shape_counts(TorusShape{Q16_16::from_int(30000), Q16_16::from_raw((2768 << 16) - 1), 8, 8}).status ==
        Status::kOk);
}

TEST_CASE("shapes: null and short buffers, texture coordinates on a shared seam; nothing written on error") {
  const SphereShape s{Q16_16::one(), 8, 4};
  const ShapeCounts n = shape_counts(s);
  std::vector<Vec3q> p(n.vertices + 1, raw3(7, 7, 7));
  std::vector<Vec3u> nr(n.vertices + 1, raw3u(7, 7, 7));
  std::vector<TexCoord> tc(n.vertices + 1);
  std::vector<uint16_t> ix(n.indices + 1, 7);
  auto untouched = [&] {
    for (const Vec3q& v : p)
      if (v != raw3(7, 7, 7)) return false;
    for (const Vec3u& v : nr)
      if (v != raw3u(7, 7, 7)) return false;
    for (uint16_t i : ix)
      if (i != 7) return false;
    return true;
  };
  CHECK(make_shape(s, {nullptr, nr.data(), nullptr, ix.data(), n.vertices, n.indices}) == Status::kBadArgument);
  CHECK(make_shape(s, {p.data(), nr.data(), nullptr, nullptr, n.vertices, n.indices}) == Status::kBadArgument);
  CHECK(make_shape(s, {p.data(), nr.data(), nullptr, ix.data(), n.vertices - 1, n.indices}) == Status::kBufferTooSmall);
  CHECK(make_shape(s, {p.data(), nr.data(), nullptr, ix.data(), n.vertices, n.indices - 1}) == Status::kBufferTooSmall);
  CHECK(make_shape(s, {p.data(), nr.data(), tc.data(), ix.data(), n.vertices, n.indices}) == Status::kBadShape);
  CHECK(make_shape(SphereShape{Q16_16::one(), 2, 4}, {p.data(), nr.data(), nullptr, ix.data(), 1000, 1000}) ==
        Status::kBadShape);
  const TorusShape t{Q16_16::one(), Q16_16::from_ratio(1, 4), 4, 3};
  CHECK(make_shape(t, {p.data(), nr.data(), tc.data(), ix.data(), 1000, 1000}) == Status::kBadShape);  // kShared
  CHECK(make_shape(CubeShape{}, {p.data(), nr.data(), nullptr, ix.data(), 23, 36}) == Status::kBufferTooSmall);
  CHECK(make_shape(PlaneShape{}, {p.data(), nr.data(), nullptr, ix.data(), 4, 5}) == Status::kBufferTooSmall);
  CHECK(untouched());
  // The exact sizes suffice, normals may be omitted, and nothing past the counts is written.
  CHECK(make_shape(s, {p.data(), nullptr, nullptr, ix.data(), n.vertices, n.indices}) == Status::kOk);
  CHECK(p[n.vertices] == raw3(7, 7, 7));
  CHECK(ix[n.indices] == 7);
  CHECK(nr[0] == raw3u(7, 7, 7));
  CHECK(std::string(to_string(Status::kBadShape)).find("shape") != std::string::npos);
  CHECK(std::string(to_string(Status::kBufferTooSmall)).find("too small") != std::string::npos);
}

TEST_CASE("shapes: spheres, every vertex within the stated bounds; closed, outward, textures continuous") {
  g_worst = {};
  const Q16_16 radii[] = {Q16_16::one(), Q16_16::from_ratio(7, 3), Q16_16::from_int(1000), Q16_16::max(),
                          Q16_16::from_raw(1)};
  for (const Q16_16 r : radii)
    for (uint16_t S = 3; S <= 40; S = static_cast<uint16_t>(S + (S < 12 ? 1 : 7)))
      for (uint16_t T = 2; T <= 24; T = static_cast<uint16_t>(T + (T < 8 ? 1 : 5)))
        for (const Seam seam : {Seam::kShared, Seam::kSplit}) {
          CAPTURE(S);
          CAPTURE(T);
          CAPTURE(r.raw());
          check_sphere({r, S, T, seam});
        }
  check_sphere({Q16_16::one(), 32, 16, Seam::kShared});
  check_sphere({Q16_16::one(), 32, 16, Seam::kSplit});
  check_sphere({Q16_16::from_int(3), 181, 181, Seam::kShared});
  MESSAGE("sphere: position error ½ LSB + r·"
          << static_cast<double>(g_worst.excess) << "·2^-30 at most (bound ½ LSB + r·4.6·2^-30; largest "
          << static_cast<double>(g_worst.position) << " LSB, r ≈ 32768), normal " << static_cast<double>(g_worst.normal)
          << " LSB of Q2.14, | |n| − 1 | " << static_cast<double>(g_worst.unit_length) << ", texcoord "
          << static_cast<double>(g_worst.texcoord) << " LSB");
}

TEST_CASE("shapes: tori, every vertex within the stated bounds; closed, outward, textures continuous") {
  g_worst = {};
  const std::pair<Q16_16, Q16_16> sizes[] = {{Q16_16::one(), Q16_16::from_ratio(1, 4)},
                                             {Q16_16::from_ratio(7, 3), Q16_16::from_ratio(5, 3)},
                                             {Q16_16::from_int(20000), Q16_16::from_int(12767)},
                                             {Q16_16::from_int(3), Q16_16::from_raw(1)}};
  for (const auto& [big, small] : sizes)
    for (uint16_t A = 3; A <= 40; A = static_cast<uint16_t>(A + (A < 10 ? 1 : 9)))
      for (uint16_t B = 3; B <= 24; B = static_cast<uint16_t>(B + (B < 8 ? 1 : 5)))
        for (const Seam seam : {Seam::kShared, Seam::kSplit}) {
          CAPTURE(A);
          CAPTURE(B);
          check_torus({big, small, A, B, seam});
        }
  MESSAGE("torus: position error ½ LSB + (R + r)·"
          << static_cast<double>(g_worst.excess) << "·2^-30 at most (bound ½ LSB + (R·2.1 + r·4.6)·2^-30), normal "
          << static_cast<double>(g_worst.normal) << " LSB of Q2.14, | |n| − 1 | "
          << static_cast<double>(g_worst.unit_length));
}

TEST_CASE("shapes: cubes and planes: exact to ½ LSB, closed cube, every face upright from outside") {
  for (const int32_t raw : {65536, 1, 2, 3, 131071, 0x7FFFFFFF, 12345678}) {
    const Owned o = generate(CubeShape{Q16_16::from_raw(raw)}, true);
    const long double h = raw / 2.0L;
    for (uint32_t v = 0; v < 24; ++v) {
      for (const int32_t c : {o.positions[v].x.raw(), o.positions[v].y.raw(), o.positions[v].z.raw()})
        CHECK(std::fabs(std::fabs(static_cast<long double>(c)) - h) <= 0.5L);
      const Vec3u n = o.normals[v];
      CHECK(std::abs(n.x.raw()) + std::abs(n.y.raw()) + std::abs(n.z.raw()) == 16384);
      // The vertex lies on its face: its coordinate along the normal is +h.
      const int64_t along = (int64_t{n.x.raw()} * o.positions[v].x.raw() + int64_t{n.y.raw()} * o.positions[v].y.raw() +
                             int64_t{n.z.raw()} * o.positions[v].z.raw()) /
                            16384;
      CHECK(along == o.positions[0].x.raw());
    }
    if (raw >= 65536) check_topology(o, true);
    check_texture_layout(o, 1);
  }
  g_worst = {};
  for (const auto& [sx, sz] :
       {std::pair{Q16_16::one(), Q16_16::one()}, std::pair{Q16_16::from_ratio(10, 3), Q16_16::max()},
        std::pair{Q16_16::from_raw(3), Q16_16::from_raw(5)}})
    for (uint16_t cx = 1; cx <= 13; cx = static_cast<uint16_t>(cx + 3))
      for (uint16_t cz = 1; cz <= 9; cz = static_cast<uint16_t>(cz + 2)) {
        const Owned o = generate(PlaneShape{sx, sz, cx, cz}, true);
        for (uint32_t k = 0; k <= cz; ++k)
          for (uint32_t i = 0; i <= cx; ++i) {
            const uint32_t v = k * (cx + 1u) + i;
            const long double x = sx.raw() * (static_cast<long double>(i) / cx - 0.5L),
                              z = sz.raw() * (0.5L - static_cast<long double>(k) / cz);
            check_position(o.positions[v], x, 0, z, 0.5L);
            CHECK(o.positions[v].x.raw() == -o.positions[k * (cx + 1u) + cx - i].x.raw());  // symmetric
            CHECK(o.normals[v] == raw3u(0, 16384, 0));
            check_texcoord(o.texcoords[v], static_cast<long double>(i) / cx, static_cast<long double>(k) / cz);
          }
        if (sx.raw() >= 65536) CHECK(check_topology(o, false) == 2u * (cx + cz));
        check_texture_layout(o, 1);
      }
  MESSAGE("plane: max position error " << static_cast<double>(g_worst.position) << " LSB");
}

TEST_CASE("shapes: the same triangles as host_sim's double primitives, positions within the bound of them") {
  // Power-of-two tessellations, whose angles are exact binary angles: the double primitives'
  // positions are then the exact ones (to 1e-15) at the same angles.
  for (const auto& [S, T] :
       {std::pair{32, 16}, std::pair{16, 8}, std::pair{4, 2}, std::pair{64, 32}, std::pair{8, 64}}) {
    const host::MeshD h = host::make_sphere(2.5, S, T);
    const SphereShape shape{Q16_16::from_ratio(5, 2), static_cast<uint16_t>(S), static_cast<uint16_t>(T)};
    const Owned o = generate(shape, false);
    REQUIRE(h.positions.size() == o.counts.vertices);
    REQUIRE(h.indices.size() == o.counts.indices);
    int differ = 0;
    for (size_t i = 0; i < h.indices.size(); ++i) differ += h.indices[i] != o.indices[i];
    CHECK(differ == 0);
    const long double bound = 0.5L + 2.5L * 65536 * 4.6L * std::ldexp(1.0L, -30) + 1e-6L;
    for (size_t v = 0; v < h.positions.size(); ++v)
      check_position(o.positions[v], 65536.0L * h.positions[v].x, 65536.0L * h.positions[v].y,
                     65536.0L * h.positions[v].z, bound);
  }
  for (const auto& [A, B] : {std::pair{32, 16}, std::pair{8, 4}, std::pair{4, 8}}) {
    const host::MeshD h = host::make_torus(1.5, 0.5, A, B);
    const TorusShape shape{Q16_16::from_ratio(3, 2), Q16_16::from_ratio(1, 2), static_cast<uint16_t>(A),
                           static_cast<uint16_t>(B)};
    const Owned o = generate(shape, false);
    REQUIRE(h.indices.size() == o.counts.indices);
    int differ = 0;
    for (size_t i = 0; i < h.indices.size(); ++i) differ += h.indices[i] != o.indices[i];
    CHECK(differ == 0);
    const long double bound = 0.5L + (1.5L * 2.1L + 0.5L * 4.6L) * 65536 * std::ldexp(1.0L, -30) + 1e-6L;
    for (size_t v = 0; v < h.positions.size(); ++v)
      check_position(o.positions[v], 65536.0L * h.positions[v].x, 65536.0L * h.positions[v].y,
                     65536.0L * h.positions[v].z, bound);
  }
}

TEST_CASE("shapes: drawn, each mesh is valid and covers no pixel twice (closed, outward, back faces culled)") {
  constexpr int32_t kW = 80, kH = 60;
  static ColorBuffer<kW, kH> color;
  static DepthBuffer<kW, kH> depth;
  std::vector<uint8_t> counts(kW * kH);
  std::vector<PreparedVertex> scratch(2000);
  Camera camera;
  REQUIRE(look_at(raw3(0, 0, 5 << 16), raw3(0, 0, 0), raw3(0, 1 << 16, 0), &camera.view) == Status::kOk);
  REQUIRE(perspective(Angle::degrees(50), kW, kH, Q16_16::from_ratio(1, 10), Q16_16::from_int(20),
                      &camera.projection) == Status::kOk);
  const Owned meshes[] = {
      generate(SphereShape{Q16_16::one(), 32, 16, Seam::kShared}, false),
      generate(SphereShape{Q16_16::one(), 24, 12, Seam::kSplit}, true),
      generate(TorusShape{Q16_16::from_ratio(3, 2), Q16_16::from_ratio(1, 2), 32, 16, Seam::kSplit}, true),
      generate(CubeShape{Q16_16::from_int(2)}, true),
  };
  for (const Owned& o : meshes) {
    Mesh m;
    m.positions = o.positions.data();
    m.normals = o.normals.data();
    m.indices = o.indices.data();
    m.vertex_count = static_cast<uint16_t>(o.counts.vertices);
    m.triangle_count = static_cast<uint16_t>(o.counts.triangles());
    m.texcoords = o.texcoords.empty() ? nullptr : o.texcoords.data();
    m.material.emission = rgb_ratio(1, 1, 1, 2);
    REQUIRE(m.validate() == Status::kOk);
    for (const int turn_deg : {0, 30, 75}) {
      std::fill(counts.begin(), counts.end(), 0);
      DrawCall call;
      call.mesh = &m;
      call.camera = &camera;
      call.model = rotate(Axis::kX, Angle::degrees(turn_deg)) * rotate(Axis::kY, Angle::degrees(2 * turn_deg));
      call.options.coverage_counts = counts.data();
      const Target target{color.view(), depth.view(), kW, kH, 0};
      target.depth.fill(kDepthClear);
      DrawStats stats;
      REQUIRE(draw(call, target, scratch.data(), static_cast<uint32_t>(scratch.size()), &stats) == Status::kOk);
      CHECK(stats.pixels_covered > 300);
      int twice = 0;
      for (uint8_t c : counts) twice += c > 1;
      // A torus seen at an angle overlaps itself on screen (its inner side behind its outer):
      // only the convex meshes must cover each pixel at most once.
      if (&o != &meshes[2]) CHECK(twice == 0);
    }
  }
}
