// SPDX-License-Identifier: MIT
// internal/area.hpp and the area-light terms of shade(): the angle table and atan2 against
// std::atan over their stated bounds, Lambert's polygon formula against the double formula, every
// estimate (exact, sampled, representative point, sampled specular) against the same estimate in
// double (ref_lighting), the model errors against dense integration, and the hard cases: a point on
// the light's plane, behind it, a light straddling the horizon, a tiny light (the point light of the
// same power), a huge light, grazing angles, a light touching the surface.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "fixshade/internal/area.hpp"
#include "fixshade/internal/lighting.hpp"
#include "host_math.hpp"
#include "ref_lighting.hpp"

using namespace fixshade;
using host::LightD;
using host::LightKind;
using host::V3;

namespace {

constexpr double kPi = 3.14159265358979323846;

Q16_16 q16(double v) {
  return Q16_16::from_raw(static_cast<int32_t>(std::lround(v * 65536.0)));
}
V3 dq(Vec3q p) {
  return {p.x.raw() / 65536.0, p.y.raw() / 65536.0, p.z.raw() / 65536.0};
}
Vec3q qp(V3 a) {
  return {q16(a.x), q16(a.y), q16(a.z)};
}
Vec3u qu(V3 a) {
  const V3 u = host::normalize(a);
  const auto c = [](double x) { return static_cast<int16_t>(std::lround(x * 16384.0)); };
  return raw3u(c(u.x), c(u.y), c(u.z));
}
V3 du(Vec3u v) {
  return host::normalize({v.x.raw() / 16384.0, v.y.raw() / 16384.0, v.z.raw() / 16384.0});
}
V3 rgb(Rgb c) {
  return {c.r.raw() / 65536.0, c.g.raw() / 65536.0, c.b.raw() / 65536.0};
}

// One area light of radiance (L, L, L) on a grey material, in both worlds. The light's state is
// shared by copies of the case (setup points at it).
struct Case {
  std::shared_ptr<AreaLightState> state = std::make_shared<AreaLightState>();
  Light light{};
  Material material{};
  LightingSetup setup{};
  host::RefLighting ref{};
};

Case make_case(const Light& l, double kd, double ks, uint16_t shiny, bool blinn = true) {
  Case c;
  c.light = l;
  c.light.area_state = c.state.get();
  c.material.diffuse = {q16(kd), q16(kd), q16(kd)};
  c.material.specular = {q16(ks), q16(ks), q16(ks)};
  c.material.shininess = shiny;
  LightingParams params{};
  params.lights = &c.light;
  params.light_count = 1;
  params.specular = blinn ? SpecularModel::kBlinnPhong : SpecularModel::kPhong;
  REQUIRE(prepare_lighting(params, c.material, &c.setup) == Status::kOk);
  c.ref.material.ambient = {};
  c.ref.material.diffuse = {kd, kd, kd};
  c.ref.material.specular = {ks, ks, ks};
  c.ref.material.shininess = shiny;
  c.ref.global_ambient = {};
  c.ref.blinn = blinn;
  LightD d;
  d.kind = l.type == LightType::kRectangle ? LightKind::kRectangle : LightKind::kDisc;
  d.view_space = true;
  d.position = dq(l.position);
  d.edge_u = dq(l.edge_u);
  d.edge_v = dq(l.edge_v);
  d.radius = l.radius.raw() / 65536.0;
  d.spot_direction = du(l.spot_direction);
  d.ambient = {};
  d.diffuse = rgb(l.diffuse);
  d.specular = rgb(l.specular);
  d.area_exact = l.area_diffuse == AreaDiffuse::kExact;
  d.area_spec_sampled = l.area_specular == AreaSpecular::kSampled;
  d.area_samples = l.area_samples;
  c.ref.lights = {d};
  return c;
}

Light rectangle(V3 centre, V3 u, V3 v, double radiance) {
  Light l{};
  l.type = LightType::kRectangle;
  l.position = qp(centre);
  l.edge_u = qp(u);
  l.edge_v = qp(v);
  l.diffuse = l.specular = {q16(radiance), q16(radiance), q16(radiance)};
  return l;
}
Light disc(V3 centre, V3 normal, double r, double radiance) {
  Light l{};
  l.type = LightType::kDisc;
  l.position = qp(centre);
  l.spot_direction = qu(normal);
  l.radius = q16(r);
  l.diffuse = l.specular = {q16(radiance), q16(radiance), q16(radiance)};
  return l;
}

// Unclamped channel r of shade() (the test keeps sums below 1) and of the double reference.
double fixed_r(const Case& c, V3 p, V3 n) {
  return shade(c.setup, qp(p), qu(n)).r.raw() / 65536.0;
}
double ref_r(const Case& c, V3 p, V3 n) {
  return host::ref_shade(c.ref, dq(qp(p)), du(qu(n))).x;
}

V3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return host::normalize({g(rng), g(rng), g(rng)});
}

}  // namespace

TEST_CASE("atan_unit: within 2.0e-5 rad of atan on [0, 1], and within 8.2e-5·t + 2^-30 near 0") {
  double worst = 0, worst_rel = 0;
  for (uint64_t t = 0; t <= (uint64_t{1} << 32); t += 4099) {
    const double x = static_cast<double>(t) / 4294967296.0;
    const double e = std::fabs(internal::atan_unit(t) / 1073741824.0 - std::atan(x));
    worst = std::max(worst, e);
    if (x > 0 && x < 1.0 / 64) worst_rel = std::max(worst_rel, (e - std::ldexp(1.0, -30)) / x);
  }
  MESSAGE("atan_unit max error ", worst, " rad, relative below 1/64: ", worst_rel);
  CHECK(worst <= 2.0e-5);
  CHECK(worst_rel <= 8.2e-5);
  for (int i = 0; i <= 64; ++i)  // the table entries
    CHECK(std::fabs(internal::area_detail::kAtan.v[i] / 1073741824.0 - std::atan(i / 64.0)) <= std::ldexp(1.0, -28));
}

TEST_CASE("atan2_q30: within 2.2e-5 rad over all quadrants and scales") {
  std::mt19937_64 rng(11);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const int sy = static_cast<int>(rng() % 62), sx = static_cast<int>(rng() % 62);
    const uint64_t y = rng() >> (2 + sy);
    int64_t x = static_cast<int64_t>(rng() >> (2 + sx));
    if (rng() & 1) x = -x;
    const double a = internal::atan2_q30(y, x) / 1073741824.0;
    worst = std::max(worst, std::fabs(a - std::atan2(static_cast<double>(y), static_cast<double>(x))));
  }
  MESSAGE("atan2_q30 max error ", worst, " rad");
  CHECK(worst <= 2.2e-5);
  CHECK(internal::atan2_q30(0, -5) == internal::kPiQ30);
  CHECK(internal::atan2_q30(0, 5) == 0);
  CHECK(internal::atan2_q30(7, 0) == internal::kHalfPiQ30);
}

TEST_CASE("polygon_irradiance: Lambert's formula within 2e-4 of the double formula, horizon clipping included") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  int clipped = 0;
  for (int it = 0; it < 20000; ++it) {
    // A random convex quadrilateral (a parallelogram) in front of the origin, normal n random.
    const V3 c{u(rng) * 2, u(rng) * 2, 0.5 + 2 * (u(rng) + 1)};
    const V3 a{u(rng), u(rng), u(rng) * 0.3}, b{u(rng), u(rng), u(rng) * 0.3};
    const V3 n = random_unit(rng);
    // Order: counter-clockwise seen from the origin (the formula's orientation).
    V3 q[4] = {c + a + b, c + a - b, c - a - b, c - a + b};
    if (host::dot(host::cross(q[1] - q[0], q[2] - q[0]), c) > 0) std::swap(q[1], q[3]);
    internal::Dir d[4];
    std::vector<double> hv;
    for (int k = 0; k < 4; ++k) {
      const auto r = [](double x) { return static_cast<int64_t>(std::llround(x * 65536.0)); };
      d[k] = internal::to_dir(r(q[k].x), r(q[k].y), r(q[k].z));
      hv.push_back(host::dot(n, q[k]));
    }
    const Vec3u nq = qu(n);
    const double g = internal::polygon_irradiance(d, 4, nq) / 1073741824.0;
    // The double formula on the same (decoded) directions and normal.
    std::vector<V3> dd;
    for (const internal::Dir& x : d) dd.push_back({double(x.x), double(x.y), double(x.z)});
    const V3 nd = du(nq);
    std::vector<V3> poly;
    for (int k = 0; k < 4; ++k) {
      const V3 p0 = dd[static_cast<size_t>(k)], p1 = dd[static_cast<size_t>((k + 1) % 4)];
      const double h0 = host::dot(nd, p0), h1 = host::dot(nd, p1);
      if (h0 >= 0) poly.push_back(p0);
      if ((h0 > 0 && h1 < 0) || (h0 < 0 && h1 > 0)) poly.push_back(p0 + (h0 / (h0 - h1)) * (p1 - p0));
    }
    double ge = 0;
    for (size_t k = 0; poly.size() >= 3 && k < poly.size(); ++k) {
      const V3 a0 = poly[k], b0 = poly[(k + 1) % poly.size()];
      const V3 cr = host::cross(a0, b0);
      const double lc = host::length(cr);
      if (lc > 0) ge += std::atan2(lc, host::dot(a0, b0)) * host::dot(nd, cr) / lc;
    }
    ge = std::clamp(ge / 2, 0.0, kPi);
    if (std::any_of(hv.begin(), hv.end(), [](double h) { return h < 0; }) &&
        std::any_of(hv.begin(), hv.end(), [](double h) { return h > 0; }))
      ++clipped;
    worst = std::max(worst, std::fabs(g - ge));
  }
  MESSAGE("polygon_irradiance max |ΔG| ", worst, " over 20000 polygons, ", clipped, " straddling the horizon");
  CHECK(worst <= 2e-4);
  CHECK(clipped > 1000);
}

TEST_CASE("area lights: every estimate within 1/1024 of the same estimate in double") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int mode = 0; mode < 4; ++mode) {
    double worst = 0;
    for (int it = 0; it < 1500; ++it) {
      const bool is_disc = (it & 1) != 0;
      const V3 centre{u(rng), 2 + u(rng) * 0.5, u(rng)};
      Light l = is_disc ? disc(centre, {u(rng) * 0.3, -1, u(rng) * 0.3}, 0.2 + 0.5 * (u(rng) + 1), 0.3)
                        : rectangle(centre, {0.2 + 0.4 * (u(rng) + 1), 0, 0}, {0, 0, 0.2 + 0.3 * (u(rng) + 1)}, 0.3);
      l.area_diffuse = (mode & 1) ? AreaDiffuse::kSampled : AreaDiffuse::kExact;
      l.area_specular = (mode & 2) ? AreaSpecular::kSampled : AreaSpecular::kRepresentative;
      l.area_samples = static_cast<uint8_t>(1 + it % kMaxAreaSamples);
      const Case c = make_case(l, 0.6, 0.3, static_cast<uint16_t>(1 + it % 64));
      const V3 p{u(rng) * 2, u(rng) * 0.5, u(rng) * 2};
      V3 n = random_unit(rng);
      if (n.y < -0.2) n.y = -n.y;
      worst = std::max(worst, std::fabs(fixed_r(c, p, n) - ref_r(c, p, n)));
    }
    MESSAGE("mode ", mode, " (bit 0 sampled diffuse, bit 1 sampled specular): max error ", worst);
    CHECK(worst <= 1.0 / 1024);
  }
}

TEST_CASE("area lights: a point on the light's plane, or behind it, receives nothing") {
  const Light l = rectangle({0, 1, 0}, {0.5, 0, 0}, {0, 0, 0.5}, 1.0);  // emits along x × z = −y
  const Case c = make_case(l, 0.8, 0.5, 8);
  CHECK(fixed_r(c, {2, 1, 0}, {0, 1, 0}) == 0);     // on the plane, outside the light
  CHECK(fixed_r(c, {0.1, 1, 0}, {0, -1, 0}) == 0);  // on the plane, inside its outline
  CHECK(fixed_r(c, {0, 1.5, 0}, {0, -1, 0}) == 0);  // behind
  CHECK(fixed_r(c, {0, 0.5, 0}, {0, 1, 0}) > 0.1);  // in front
}

TEST_CASE("area lights: straddling the horizon, exact form within 1/1024 of double and 1/256 of the integral") {
  // A vertical panel half above, half below the surface's horizon plane y = 0.
  Light l = rectangle({0, 0, -1}, {0.8, 0, 0}, {0, 0.6, 0}, 0.5);  // emits along x × y = +z, towards the origin
  const Case c = make_case(l, 1.0, 0.0, 0);
  for (double y = -0.5; y <= 0.5; y += 0.125) {
    const V3 p{0.1, y * 0.1, 0}, n = host::normalize({0, 1, 0.05 * y});
    const double f = fixed_r(c, p, n), r = ref_r(c, p, n);
    host::RefLighting ideal = c.ref;
    ideal.ideal = true;
    const double i = host::ref_shade(ideal, dq(qp(p)), du(qu(n))).x;
    CHECK(std::fabs(f - r) <= 1.0 / 1024);
    CHECK(std::fabs(r - i) <= 1.0 / 256);
  }
}

TEST_CASE("area lights: a tiny light converges to the point light of the same power") {
  // A square of half-edge h at distance 2 facing the point: G·L → A·L·cosθ_s/d², A = 4h².
  const V3 p{0, 0, 0}, n = host::normalize({0.3, 1, 0.1});
  double prev = 1;
  for (double h : {0.25, 0.0625, 1.0 / 64, 1.0 / 256}) {
    const double radiance = 0.25 / (4 * h * h);  // the power stays 0.25
    Light l = rectangle({0, 2, 0}, {h, 0, 0}, {0, 0, h}, radiance);
    const Case area = make_case(l, 1.0, 0.0, 0);
    const double a = fixed_r(area, p, n);
    const double point = 0.25 * host::dot(n, {0, 1, 0}) / 4;  // A·L·cosθ_s/d²
    // The library's own point light of colour A·L and attenuation 1/d².
    Light pl{};
    pl.type = LightType::kPoint;
    pl.position = qp({0, 2, 0});
    pl.diffuse = {q16(0.25), q16(0.25), q16(0.25)};
    pl.specular = {};
    pl.kc = Q16_16::zero();
    pl.kq = Q16_16::one();
    const Case pc = make_case(l, 1.0, 0.0, 0);
    LightingParams params{};
    params.lights = &pl;
    params.light_count = 1;
    LightingSetup ps{};
    REQUIRE(prepare_lighting(params, pc.material, &ps) == Status::kOk);
    const double lib_point = shade(ps, qp(p), qu(n)).r.raw() / 65536.0;
    const double rel = std::fabs(a - point) / point;
    MESSAGE("half-edge ", h, ": area ", a, ", point ", point, " (library ", lib_point, "), relative ", rel);
    CHECK(rel <= std::max(prev, 3e-3));  // shrinks with the light, down to the arithmetic floor
    CHECK(std::fabs(a - lib_point) <= std::max(0.5 * h * h, 2e-4));
    prev = std::max(rel * 1.05, 3e-3);
  }
  CHECK(prev <= 5e-3);
}

TEST_CASE("area lights: a huge light overhead gives G → π·(the clipped hemisphere)") {
  // 2000 × 2000 units at height 1: the whole upper hemisphere, G = π within the polygon's 2e-4 and
  // the light's finite size (solid-angle deficit ~ 1e-6).
  const Light l = rectangle({0, 1, 0}, {1000, 0, 0}, {0, 0, 1000}, 0.25);
  const Case c = make_case(l, 1.0, 0.0, 0);
  CHECK(fixed_r(c, {0, 0, 0}, {0, 1, 0}) == doctest::Approx(0.25 * kPi).epsilon(1e-3));
  // Tilted by 60°: the horizon clips the light, G = π·cos(0)… still the full hemisphere above the
  // light's plane minus the part below the surface: the double formula decides.
  const V3 n = host::normalize({std::sin(kPi / 3), std::cos(kPi / 3), 0});
  CHECK(std::fabs(fixed_r(c, {0, 0, 0}, n) - ref_r(c, {0, 0, 0}, n)) <= 1.0 / 1024);
}

TEST_CASE("area lights: grazing angles and a light touching the surface stay within the double bound") {
  const Light l = rectangle({0, 0.5, 0}, {0.5, 0, 0}, {0, 0, 0.5}, 0.5);
  const Case c = make_case(l, 1.0, 0.4, 32);
  for (double a = 0; a <= 1; a += 0.05) {  // n from up to almost perpendicular to the light
    const V3 n = host::normalize({std::cos(a * kPi / 2 * 0.999), std::sin(a * kPi / 2 * 0.999), 0});
    CHECK(std::fabs(fixed_r(c, {1.5, 0, 0}, n) - ref_r(c, {1.5, 0, 0}, n)) <= 1.0 / 1024);
  }
  // Touching: the light's edge at y = 0 meets the receiving plane.
  const Light t = rectangle({0, 0.5, 1}, {0, 0.5, 0}, {0.5, 0, 0}, 0.5);  // vertical, emits along y × x = −z
  const Case ct = make_case(t, 1.0, 0.0, 0);
  for (double x = -1; x <= 1; x += 0.25) {
    const V3 p{x, 0, 0.5};
    CHECK(std::fabs(fixed_r(ct, p, {0, 1, 0}) - ref_r(ct, p, {0, 1, 0})) <= 1.0 / 1024);
  }
}

TEST_CASE(
    "area lights: the model errors against dense integration (disc as a 12-gon, k² samples, representative point)") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double disc_worst = 0, sampled_worst[kMaxAreaSamples + 1] = {};
  for (int it = 0; it < 300; ++it) {
    const V3 centre{u(rng), 1.5 + 0.5 * u(rng), u(rng)};
    const V3 p{u(rng), 0, u(rng)};
    V3 n = random_unit(rng);
    if (n.y < 0) n.y = -n.y;
    Light d = disc(centre, {0.2 * u(rng), -1, 0.2 * u(rng)}, 0.5, 0.3);
    const Case c = make_case(d, 1.0, 0.0, 0);
    host::RefLighting ideal = c.ref;
    ideal.ideal = true;
    disc_worst = std::max(disc_worst, std::fabs(ref_r(c, p, n) - host::ref_shade(ideal, dq(qp(p)), du(qu(n))).x));
    for (int k = 1; k <= kMaxAreaSamples; ++k) {
      Light s = rectangle(centre, {0.5, 0, 0}, {0, 0, 0.5}, 0.3);
      s.area_diffuse = AreaDiffuse::kSampled;
      s.area_samples = static_cast<uint8_t>(k);
      const Case cs = make_case(s, 1.0, 0.0, 0);
      host::RefLighting ideal_s = cs.ref;
      ideal_s.ideal = true;
      sampled_worst[k] =
          std::max(sampled_worst[k], std::fabs(ref_r(cs, p, n) - host::ref_shade(ideal_s, dq(qp(p)), du(qu(n))).x));
    }
  }
  MESSAGE("disc as a 12-gon vs the disc: max ", disc_worst, " (radiance 0.3, radius 0.5, distance ≥ 1)");
  for (int k = 1; k <= kMaxAreaSamples; ++k) MESSAGE("sampled k = ", k, ": max ", sampled_worst[k]);
  CHECK(disc_worst <= 2e-3);
  CHECK(sampled_worst[8] < sampled_worst[1]);
  CHECK(sampled_worst[8] <= 5e-3);
}

TEST_CASE("area lights: the geometry lives in the caller's AreaLightState, and a light without one is refused") {
  Light l = rectangle({0.2, 2, 0.1}, {0.4, 0, 0}, {0, 0, 0.4}, 2.5);
  l.area_diffuse = AreaDiffuse::kSampled;
  l.area_samples = 3;
  Material m{};
  m.diffuse = {q16(0.7), q16(0.7), q16(0.7)};
  LightingParams params{};
  params.lights = &l;
  params.light_count = 1;
  LightingSetup setup{};
  CHECK(prepare_lighting(params, m, &setup) == Status::kBadArgument);
  CHECK(setup.extra_count == 0);
  // Without products the light is dropped, but it still needs its state (one rule for every area light).
  m.diffuse = {};
  CHECK(prepare_lighting(params, m, &setup) == Status::kBadArgument);
  m.diffuse = {q16(0.7), q16(0.7), q16(0.7)};

  // Two draws sharing the light share its state: both point at it, and the second prepare writes
  // the bytes the first wrote.
  AreaLightState state{};
  l.area_state = &state;
  REQUIRE(prepare_lighting(params, m, &setup) == Status::kOk);
  REQUIRE(setup.extra_count == 1);
  CHECK(setup.extra[0].area == &state.geometry);
  CHECK(state.geometry.k == 3);
  CHECK(!state.geometry.exact);
  CHECK(state.geometry.centre == l.position);
  const Rgb first = shade(setup, qp({0, 0, 0}), qu({0, 1, 0}));
  CHECK(first.r.raw() > 0);
  Material other = m;
  other.shininess = 40;
  LightingSetup second{};
  REQUIRE(prepare_lighting(params, other, &second) == Status::kOk);
  CHECK(second.extra[0].area == &state.geometry);
  CHECK(shade(setup, qp({0, 0, 0}), qu({0, 1, 0})) == first);
  // A LightingSetup (and so a Prepared) holds no area geometry, only a pointer per extra light.
  static_assert(sizeof(ExtraLight) == sizeof(const ShadowMap*) + sizeof(const internal::AreaGeometry*),
                "an extra light is two pointers");
}
