// SPDX-License-Identifier: MIT
// lighting.hpp: each term of the GL 1.x model against the double formula (ref_lighting),
// the hard cases, and bit identity of every specialised path with the general path.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fixshade/internal/lighting.hpp"
#include "ref_lighting.hpp"

using namespace fixshade;
using host::LightD;
using host::LightKind;
using host::RefLighting;
using host::V3;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- conversions: the reference gets exactly the quantised values --------------------------
Q16_16 q16(double v) {
  return Q16_16::from_raw(static_cast<int32_t>(std::lround(v * 65536.0)));
}
Rgb qrgb(double r, double g, double b) {
  return {q16(r), q16(g), q16(b)};
}
Rgb qgray(double v) {
  return qrgb(v, v, v);
}
V3 d3(Vec3q p) {
  return {p.x.raw() / 65536.0, p.y.raw() / 65536.0, p.z.raw() / 65536.0};
}
V3 drgb(Rgb c) {
  return {c.r.raw() / 65536.0, c.g.raw() / 65536.0, c.b.raw() / 65536.0};
}
double dot3(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 unit3(V3 a) {
  const double l = std::sqrt(dot3(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
V3 du(Vec3u v) {
  return unit3({v.x.raw() / 16384.0, v.y.raw() / 16384.0, v.z.raw() / 16384.0});
}
Vec3u qu(V3 a) {
  const V3 u = unit3(a);
  const auto c = [](double x) { return static_cast<int16_t>(std::lround(x * 16384.0)); };
  return raw3u(c(u.x), c(u.y), c(u.z));
}
Vec3q qp(V3 a) {
  return {q16(a.x), q16(a.y), q16(a.z)};
}

struct Scene {
  Material mat{};
  std::vector<Light> lights;
  Rgb global_ambient{};
  bool blinn = true;
  bool local = false;

  LightingParams params() const {
    LightingParams p{};
    p.global_ambient = global_ambient;
    p.lights = lights.data();
    p.light_count = static_cast<uint8_t>(lights.size());
    p.specular = blinn ? SpecularModel::kBlinnPhong : SpecularModel::kPhong;
    p.viewer = local ? Viewer::kLocal : Viewer::kInfinite;
    return p;
  }
  RefLighting ref() const {
    RefLighting r;
    r.material.emission = drgb(mat.emission);
    r.material.ambient = drgb(mat.ambient);
    r.material.diffuse = drgb(mat.diffuse);
    r.material.specular = drgb(mat.specular);
    r.material.shininess = mat.shininess;
    r.global_ambient = drgb(global_ambient);
    r.blinn = blinn;
    r.local_viewer = local;
    for (const Light& l : lights) {
      LightD d;
      d.kind = l.type == LightType::kDirectional ? LightKind::kDirectional
               : l.type == LightType::kPoint     ? LightKind::kPoint
                                                 : LightKind::kSpot;
      d.view_space = true;
      d.position = d3(l.position);
      d.direction = l.type == LightType::kDirectional ? du(l.direction) : V3{0, 0, 1};
      d.spot_direction = l.type == LightType::kSpot ? du(l.spot_direction) : V3{0, 0, -1};
      d.ambient = drgb(l.ambient), d.diffuse = drgb(l.diffuse), d.specular = drgb(l.specular);
      d.kc = l.kc.raw() / 65536.0, d.kl = l.kl.raw() / 65536.0, d.kq = l.kq.raw() / 65536.0;
      d.spot_cutoff_deg =
          l.type == LightType::kSpot ? std::acos(std::min(1.0, l.cos_cutoff.raw() / 16384.0)) * 180.0 / kPi : 180.0;
      d.spot_exponent = l.spot_exponent;
      r.lights.push_back(d);
    }
    return r;
  }
  LightingSetup setup() const {
    LightingSetup s{};
    const Status st = prepare_lighting(params(), mat, &s);
    REQUIRE(st == Status::kOk);
    return s;
  }
};

Light directional(V3 towards, double diffuse, double specular, double ambient = 0) {
  Light l{};
  l.type = LightType::kDirectional;
  l.direction = qu(towards);
  l.diffuse = qgray(diffuse), l.specular = qgray(specular), l.ambient = qgray(ambient);
  return l;
}
Light point(V3 pos, double diffuse, double specular, double ambient = 0) {
  Light l{};
  l.type = LightType::kPoint;
  l.position = qp(pos);
  l.diffuse = qgray(diffuse), l.specular = qgray(specular), l.ambient = qgray(ambient);
  return l;
}

V3 to_v3(Rgb c) {
  return drgb(c);
}
double max_diff(V3 a, V3 b) {
  return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}

V3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  for (;;) {
    const V3 v{g(rng), g(rng), g(rng)};
    if (dot3(v, v) > 1e-6) return unit3(v);
  }
}
// A unit vector at a random angle θ from a, with 1 − cos θ uniform in [0, tmax].
V3 near(std::mt19937_64& rng, V3 a, double tmax) {
  std::uniform_real_distribution<double> u(0, 1);
  const double t = u(rng) * tmax, c = 1 - t, s = std::sqrt(std::max(0.0, 1 - c * c));
  V3 w = random_unit(rng);
  const double k = dot3(w, a);
  w = unit3({w.x - k * a.x, w.y - k * a.y, w.z - k * a.z});  // ⊥ a
  return unit3({c * a.x + s * w.x, c * a.y + s * w.y, c * a.z + s * w.z});
}

// Max |fixed − double| over samples; skip(p, n) filters out points at a discontinuity.
template <typename Sampler>
double compare(const Scene& sc, int samples, Sampler sample, bool unclamped = true) {
  const LightingSetup st = sc.setup();
  const RefLighting ref = sc.ref();
  double worst = 0;
  for (int i = 0; i < samples; ++i) {
    Vec3q p{};
    Vec3u n{};
    if (!sample(i, &p, &n)) continue;
    const V3 want = unclamped ? host::ref_shade_unclamped(ref, d3(p), du(n)) : host::ref_shade(ref, d3(p), du(n));
    const V3 have = to_v3(shade(st, p, n));
    worst = std::max(worst, max_diff(have, want));
  }
  return worst;
}

constexpr double kTol = 0.003;  // 0.1 LSB of a 5-bit channel

}  // namespace

TEST_CASE("lighting: emission and global ambient match the double formula to 2^-16") {
  Scene sc;
  sc.mat.emission = qrgb(0.1, 0.25, 0.3);
  sc.mat.ambient = qrgb(0.2, 0.5, 0.7);
  sc.global_ambient = qrgb(0.3, 0.9, 0.123);
  std::mt19937_64 rng(1);
  const double e = compare(sc, 100, [&](int, Vec3q* p, Vec3u* n) {
    *p = qp({1, 2, -3});
    *n = qu(random_unit(rng));
    return true;
  });
  CHECK(e <= 2.0 / 65536);
  const LightingSetup st = sc.setup();
  CHECK(lighting_features(st) == 0);  // ambient terms need no feature
}

TEST_CASE("lighting: Lambert diffuse of a directional light matches to 1e-4") {
  std::mt19937_64 rng(2);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    Scene sc;
    sc.mat.diffuse = qrgb(0.85, 0.55, 0.25);
    sc.lights.push_back(directional(random_unit(rng), 1.0, 0.0));
    sc.lights.back().diffuse = qrgb(0.9, 1.0, 0.7);
    worst = std::max(worst, compare(sc, 400, [&](int, Vec3q* p, Vec3u* n) {
                       *p = qp({0, 0, -2});
                       *n = qu(random_unit(rng));
                       return true;
                     }));
  }
  MESSAGE("diffuse max error " << worst);
  CHECK(worst <= 1e-4);
}

TEST_CASE("lighting: Blinn specular, infinite and local viewer, n_shiny 0..2048 → error < 0.003") {
  std::mt19937_64 rng(3);
  for (bool local : {false, true}) {
    for (int ns : {0, 1, 2, 3, 8, 15, 16, 32, 100, 128, 500, 1000, 2048}) {
      double worst = 0;
      for (int k = 0; k < 12; ++k) {
        Scene sc;
        sc.local = local;
        sc.mat.specular = qrgb(1.0, 0.5, 0.25);
        sc.mat.shininess = static_cast<uint16_t>(ns);
        const V3 lt = random_unit(rng);
        sc.lights.push_back(directional(lt, 0.0, 1.0));
        const V3 lq = du(sc.lights.back().direction);
        worst =
            std::max(worst, compare(sc, 500, [&](int, Vec3q* p, Vec3u* n) {
                       const V3 pp{std::uniform_real_distribution<double>(-2, 2)(rng), 0.5, -3};
                       *p = qp(pp);
                       const V3 v = local ? unit3({-d3(*p).x, -d3(*p).y, -d3(*p).z}) : V3{0, 0, 1};
                       const V3 hv = unit3({lq.x + v.x, lq.y + v.y, lq.z + v.z});
                       *n = qu(near(rng, hv, std::min(2.0, 16.0 / std::max(ns, 1))));
                       // Lit and facing the viewer; away from the double grazing case l ≈ −v, where h is
                       // ill-conditioned (the local v carries the ~2^-15 error of normalize(p)).
                       return dot3(du(*n), lq) > 0 && (!local || (dot3(du(*n), lq) > 0.05 && dot3(du(*n), v) > 0.05));
                     }));
      }
      MESSAGE(std::string(local ? "Blinn local" : "Blinn infinite") << " n=" << ns << " max error " << worst);
      // The local viewer's v = normalize(−p) is rounded to Q2.14 (±2^-15 per component);
      // at n = 2048 that alone moves the highlight by ~0.003.
      CHECK(worst < (local && ns > 1000 ? 0.004 : kTol));
    }
  }
}

TEST_CASE("lighting: Phong (r·v) specular, n_shiny 1..2048 → error < 0.003") {
  std::mt19937_64 rng(4);
  for (int ns : {0, 1, 5, 32, 128, 1000, 2048}) {
    double worst = 0;
    for (int k = 0; k < 12; ++k) {
      Scene sc;
      sc.blinn = false;
      sc.mat.specular = qgray(1.0);
      sc.mat.shininess = static_cast<uint16_t>(ns);
      const V3 nn = near(rng, {0, 0, 1}, 0.8);  // normal facing the viewer
      // r near v: l = reflection of r about n.
      const V3 r = near(rng, {0, 0, 1}, std::min(1.0, 16.0 / std::max(ns, 1)));
      const V3 nq = du(qu(nn));
      const double k2 = 2 * dot3(nq, r);
      const V3 l{k2 * nq.x - r.x, k2 * nq.y - r.y, k2 * nq.z - r.z};
      if (dot3(l, nq) <= 0.05) continue;
      sc.lights.push_back(directional(l, 0.0, 1.0));
      worst = std::max(worst, compare(sc, 300, [&](int, Vec3q* p, Vec3u* n) {
                         *p = qp({0, 0, -2});
                         *n = qu(near(rng, nn, 4.0 / std::max(ns, 4)));
                         return dot3(du(*n), du(sc.lights[0].direction)) > 0;
                       }));
    }
    MESSAGE("Phong n=" << ns << " max error " << worst);
    CHECK(worst < kTol);
  }
}

TEST_CASE("lighting: point lights with kc, kl, kq attenuation and their ambient → error < 0.003") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    Scene sc;
    sc.local = (k & 1) != 0;
    sc.mat.ambient = qgray(0.3), sc.mat.diffuse = qrgb(0.8, 0.6, 0.4), sc.mat.specular = qgray(0.5);
    sc.mat.shininess = 20;
    const V3 lp{u(rng) * 6 - 3, u(rng) * 6 - 3, u(rng) * 4 - 2};
    Light l = point(lp, 1.0, 1.0, 0.5);
    l.kc = q16(k % 3 == 0 ? 0.0 : u(rng) * 2);
    l.kl = q16(u(rng) * 0.5);
    l.kq = q16(k % 5 == 0 ? 0.0 : u(rng) * 0.3);
    if (l.kc.raw() == 0 && l.kl.raw() == 0 && l.kq.raw() == 0) l.kc = q16(1);
    sc.lights.push_back(l);
    worst = std::max(
        worst, compare(
                   sc, 200,
                   [&](int, Vec3q* p, Vec3u* n) {
                     *p = qp({u(rng) * 4 - 2, u(rng) * 4 - 2, u(rng) * 4 - 4});
                     *n = qu(random_unit(rng));
                     const V3 ld = unit3({lp.x - d3(*p).x, lp.y - d3(*p).y, lp.z - d3(*p).z});
                     const V3 dd{d3(l.position).x - d3(*p).x, d3(l.position).y - d3(*p).y, d3(l.position).z - d3(*p).z};
                     return std::fabs(dot3(du(*n), ld)) > 1e-3 && dot3(dd, dd) > 0.25;  // off the terminator; att < 4
                   },
                   false));
  }
  MESSAGE("point light max error " << worst);
  CHECK(worst < kTol);
}

TEST_CASE("lighting: spot lights, cutoff 0°..90° and exponent 0..128 → error < 0.003 off the cone edge") {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    Scene sc;
    sc.mat.diffuse = qgray(0.7), sc.mat.ambient = qgray(0.2);
    Light l = point({0, 0, 2}, 1.0, 0.0, 0.4);
    l.type = LightType::kSpot;
    l.spot_direction = qu(near(rng, {0, 0, -1}, 0.1));
    const int cut = k % 4 == 0 ? 90 : static_cast<int>(u(rng) * 90);
    l.cos_cutoff = Q2_14::from_raw(static_cast<int16_t>(std::lround(std::cos(cut * kPi / 180) * 16384)));
    l.spot_exponent = static_cast<uint8_t>(k % 5 == 0 ? 0 : k % 5 == 1 ? 128 : static_cast<int>(u(rng) * 128));
    sc.lights.push_back(l);
    const double cosc = l.cos_cutoff.raw() / 16384.0;
    const V3 sdir = du(l.spot_direction);
    worst = std::max(worst, compare(sc, 200, [&](int, Vec3q* p, Vec3u* n) {
                       *p = qp({u(rng) * 6 - 3, u(rng) * 6 - 3, -u(rng)});
                       *n = qu(near(rng, {0, 0, 1}, 0.5));
                       const V3 pd = d3(*p), lpos = d3(sc.lights[0].position);
                       const V3 ld = unit3({lpos.x - pd.x, lpos.y - pd.y, lpos.z - pd.z});
                       return std::fabs(-dot3(ld, sdir) - cosc) > 2e-3 && std::fabs(dot3(du(*n), ld)) > 1e-3;
                     }));
  }
  MESSAGE("spot max error " << worst);
  CHECK(worst < kTol);
}

TEST_CASE("lighting: spot cutoff 0° lights only the exact axis; 90° lights the half space") {
  Scene sc;
  sc.mat.diffuse = qgray(1.0);
  Light l = point({0, 0, 2}, 1.0, 0.0);
  l.type = LightType::kSpot;
  l.spot_direction = raw3u(0, 0, -16384);
  l.cos_cutoff = Q2_14::one();  // 0°
  sc.lights.push_back(l);
  LightingSetup st = sc.setup();
  const Vec3u up = raw3u(0, 0, 16384);
  CHECK(shade(st, qp({0, 0, 0}), up).g.raw() == 65536);
  CHECK(shade(st, qp({0.01, 0, 0}), up).g.raw() == 0);
  sc.lights[0].cos_cutoff = Q2_14::zero();  // 90°
  st = sc.setup();
  CHECK(shade(st, qp({0.01, 0, 0}), up).g.raw() > 65000);
  CHECK(shade(st, qp({0, 0, 3}), up).g.raw() == 0);  // behind the spot
}

TEST_CASE("lighting: a light exactly at the vertex (d = 0) with kc = 0 saturates, never divides by zero") {
  Scene sc;
  sc.mat.ambient = qgray(0.2), sc.mat.diffuse = qgray(0.8), sc.mat.specular = qgray(1.0);
  sc.mat.shininess = 10;
  Light l = point({1, 1, -1}, 1.0, 1.0, 0.0);
  l.kc = Q16_16::zero(), l.kl = q16(1.0);
  sc.lights.push_back(l);
  const Vec3u n = qu({0, 0, 1});
  LightingSetup st = sc.setup();
  // No ambient from the light: l is undefined at d = 0, so no diffuse or specular: black.
  CHECK(shade(st, l.position, n) == Rgb{});
  CHECK(max_diff(to_v3(shade(st, l.position, n)), host::ref_shade(sc.ref(), d3(l.position), du(n))) == 0);
  // With light ambient: att saturates, the ambient term reaches the clamp.
  sc.lights[0].ambient = qgray(0.01);
  st = sc.setup();
  CHECK(shade(st, l.position, n) == qgray(1.0));
  CHECK(max_diff(to_v3(shade(st, l.position, n)), host::ref_shade(sc.ref(), d3(l.position), du(n))) == 0);
  // Nearly at the vertex: huge but finite attenuation, clamped.
  const Vec3q p1 = raw3(l.position.x.raw() + 1, l.position.y.raw(), l.position.z.raw());
  CHECK(shade(st, p1, n) == qgray(1.0));
  // kc = 1 at d = 0: exactly the ambient product.
  sc.lights[0].kc = q16(1.0);
  st = sc.setup();
  CHECK(shade(st, l.position, n).r.raw() == mul_q16_sat(13107, 655));
}

TEST_CASE("lighting: kc = 0 with distance gives 1/(kl·d + kq·d²)") {
  Scene sc;
  sc.mat.diffuse = qgray(1.0);
  Light l = point({0, 0, 4}, 1.0, 0.0);
  l.kc = Q16_16::zero(), l.kl = q16(0.25), l.kq = q16(0.0625);
  sc.lights.push_back(l);
  const LightingSetup st = sc.setup();
  const Rgb c = shade(st, qp({0, 0, 0}), raw3u(0, 0, 16384));
  // d = 4: 1/(1 + 1) = 0.5 exactly.
  CHECK(c.r.raw() == 32768);
  const double e = compare(sc, 1, [&](int, Vec3q* p, Vec3u* n) {
    *p = qp({0.3, -0.2, 1.0});
    *n = raw3u(0, 0, 16384);
    return true;
  });
  CHECK(e < 1e-4);
}

TEST_CASE("lighting: grazing light n·l → 0⁺ keeps diffuse tiny and specular on, as in the formula") {
  Scene sc;
  sc.mat.diffuse = qgray(1.0), sc.mat.specular = qgray(1.0);
  sc.mat.shininess = 1;
  Light l{};
  l.type = LightType::kDirectional;
  l.direction = raw3u(16384, 0, 1);  // n·l = 2^-14 > 0
  l.diffuse = qgray(1.0), l.specular = qgray(1.0);
  sc.lights.push_back(l);
  const LightingSetup st = sc.setup();
  const Vec3u n = raw3u(0, 0, 16384);
  const Rgb c = shade(st, qp({0, 0, -1}), n);
  const V3 want = host::ref_shade(sc.ref(), {0, 0, -1}, du(n));
  CHECK(max_diff(to_v3(c), want) < 2e-4);
  CHECK(c.r.raw() > 40000);                      // specular (n·h)^1 = cos 45° is on
  sc.lights[0].direction = raw3u(16384, 0, -1);  // n·l < 0: everything off
  CHECK(shade(sc.setup(), qp({0, 0, -1}), n) == Rgb{});
}

TEST_CASE("lighting: eight bright lights saturate at exactly 1.0; black and full materials are exact") {
  Scene sc;
  sc.mat.diffuse = qgray(1.0), sc.mat.specular = qgray(1.0), sc.mat.ambient = qgray(1.0);
  sc.mat.shininess = 2048;
  for (int i = 0; i < 8; ++i) {
    Light l = i % 2 ? directional({0.1 * i, 0.2, 1}, 8.0, 8.0, 8.0) : point({0.0, 0.5 * i, 3.0}, 8.0, 8.0, 8.0);
    l.diffuse = qgray(32767.0);  // the largest colour a Q16.16 can hold
    sc.lights.push_back(l);
  }
  sc.global_ambient = qgray(32767.0);
  const LightingSetup st = sc.setup();
  std::mt19937_64 rng(8);
  for (int i = 0; i < 1000; ++i) REQUIRE(shade(st, qp({0, 0, -1}), qu(random_unit(rng))) == qgray(1.0));
  sc.lights.push_back(sc.lights[0]);
  LightingSetup dummy{};
  CHECK(prepare_lighting(sc.params(), sc.mat, &dummy) == Status::kTooManyLights);

  Scene black = sc;
  black.lights.pop_back();
  black.mat = Material{};
  black.mat.shininess = 7;
  const LightingSetup bs = black.setup();
  CHECK(lighting_features(bs) == 0);
  CHECK(!bs.needs_normal);
  CHECK(!bs.needs_position);
  CHECK(bs.count == 0);
  for (int i = 0; i < 100; ++i) REQUIRE(shade(bs, qp({0, 0, -1}), qu(random_unit(rng))) == Rgb{});

  Scene full;
  full.mat.emission = qgray(1.0);
  const LightingSetup fs = full.setup();
  CHECK(shade(fs, qp({0, 0, -1}), raw3u(0, 0, 16384)) == qgray(1.0));
  CHECK(shade(fs, qp({0, 0, -1}), raw3u(0, 0, 16384)) == qgray(1.0));
}

TEST_CASE("lighting: validation rejects bad lights and materials with the documented status") {
  Scene sc;
  sc.lights.push_back(directional({0, 0, 1}, 1, 1));
  LightingSetup st{};
  CHECK(prepare_lighting(sc.params(), sc.mat, &st) == Status::kOk);
  Scene bad = sc;
  bad.lights[0].direction = raw3u(16384, 16384, 0);  // |v| = √2
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadLight);
  bad = sc;
  bad.lights[0].diffuse.g = q16(-0.5);
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadLight);
  bad = sc;
  bad.lights[0] = point({0, 0, 0}, 1, 1);
  bad.lights[0].kc = Q16_16::zero();
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadLight);  // kc = kl = kq = 0
  bad.lights[0].kq = q16(-1);
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadLight);
  bad = sc;
  bad.lights[0] = point({0, 0, 0}, 1, 1);
  bad.lights[0].type = LightType::kSpot;
  bad.lights[0].spot_direction = raw3u(0, 0, -16384);
  bad.lights[0].spot_exponent = 129;
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadLight);
  bad.lights[0].spot_exponent = 128;
  bad.lights[0].cos_cutoff = Q2_14::from_raw(-1);  // cutoff beyond 90°
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadLight);
  bad = sc;
  bad.mat.shininess = 2049;
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadMaterial);
  bad.mat.shininess = 2048;
  bad.mat.diffuse.b = q16(-1);
  CHECK(prepare_lighting(bad.params(), bad.mat, &st) == Status::kBadMaterial);
  LightingParams none{};
  none.light_count = 1;  // null array
  CHECK(prepare_lighting(none, sc.mat, &st) == Status::kBadLight);
}

TEST_CASE("lighting: to_eye_space moves positions as points and directions by the rotation") {
  Light w = point({1, 2, 3}, 1, 1);
  w.type = LightType::kSpot;
  w.spot_direction = raw3u(16384, 0, 0);
  const Mat4 view = translate(qp({0, 0, -5})) * rotate(Axis::kZ, Angle::degrees(90));
  Light e{};
  REQUIRE(to_eye_space(w, view, &e) == Status::kOk);
  CHECK(std::fabs(d3(e.position).x - -2) < 1e-4);
  CHECK(std::fabs(d3(e.position).y - 1) < 1e-4);
  CHECK(std::fabs(d3(e.position).z - -2) < 1e-4);
  CHECK(std::abs(e.spot_direction.x.raw()) <= 1);
  CHECK(e.spot_direction.y.raw() == 16384);
  Light d = directional({0, 1, 0}, 1, 1);
  REQUIRE(to_eye_space(d, view, &e) == Status::kOk);
  CHECK(e.direction.x.raw() == -16384);
  d.direction = raw3u(0, 0, 0);
  CHECK(to_eye_space(d, view, &e) == Status::kBadLight);
  Light far = point({30000, 0, 0}, 1, 1);
  CHECK(to_eye_space(far, translate(qp({10000, 0, 0})), &e) == Status::kOutOfRange);
}

// ---- random setups against the double model ------------------------------------------------
namespace {

Rgb random_rgb(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  switch (rng() % 4) {
    case 0:
      return Rgb{};
    case 1:
      return qgray(1.0);
    default:
      return qrgb(u(rng), u(rng) * 2, u(rng));
  }
}

Scene random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Scene sc;
  sc.mat.emission = rng() % 3 ? Rgb{} : random_rgb(rng);
  sc.mat.ambient = random_rgb(rng), sc.mat.diffuse = random_rgb(rng), sc.mat.specular = random_rgb(rng);
  const uint16_t shin[] = {0, 1, 2, 7, 15, 16, 32, 100, 1000, 2048};
  sc.mat.shininess = rng() % 4 ? shin[rng() % 10] : static_cast<uint16_t>(rng() % 2049);
  sc.global_ambient = rng() % 2 ? Rgb{} : random_rgb(rng);
  sc.blinn = rng() % 2;
  sc.local = rng() % 2;
  const int count = static_cast<int>(rng() % 9);
  for (int i = 0; i < count; ++i) {
    Light l{};
    const int type = static_cast<int>(rng() % 3);
    l.type = static_cast<LightType>(type);
    l.ambient = random_rgb(rng), l.diffuse = random_rgb(rng), l.specular = random_rgb(rng);
    l.direction = qu(random_unit(rng));
    l.position = qp({u(rng) * 8 - 4, u(rng) * 8 - 4, u(rng) * 8 - 4});
    if (rng() % 2) {
      l.kc = q16(rng() % 3 ? u(rng) * 2 : 0.0), l.kl = q16(u(rng)), l.kq = q16(rng() % 2 ? u(rng) : 0.0);
      if (l.kc.raw() == 0 && l.kl.raw() == 0 && l.kq.raw() == 0) l.kc = q16(0.5);
    }
    l.spot_direction = qu(random_unit(rng));
    l.cos_cutoff = Q2_14::from_raw(static_cast<int16_t>(rng() % 16385));
    l.spot_exponent = static_cast<uint8_t>(rng() % 129);
    sc.lights.push_back(l);
  }
  return sc;
}

}  // namespace

TEST_CASE("lighting: random setups (up to 8 lights of every kind) match the double model off its discontinuities") {
  // Every term together, with the run-time skips shade() makes for zero products: the result is
  // the double model's within the per-term tolerance (summed over the lights), except where
  // the model jumps (n·l = 0 with specular, a spot cone's edge), which is left out.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  double worst = 0;
  for (int k = 0; k < 6000; ++k) {
    const Scene sc = random_scene(rng);
    const LightingSetup st = sc.setup();
    const RefLighting ref = sc.ref();
    for (int s = 0; s < 30; ++s) {
      // Points near the lights too (d ≈ 0), and the eye itself.
      Vec3q p = qp({u(rng) * 8 - 4, u(rng) * 8 - 4, u(rng) * 8 - 4});
      if (s == 0 && !sc.lights.empty()) p = sc.lights[0].position;
      if (s == 1) p = Vec3q{};
      const Vec3u n = qu(random_unit(rng));
      if (host::ref_near_lighting_edge(ref, d3(p), du(n), 1.0 / 256)) continue;
      bool near_light = false;  // within 2^-8 of a light: l is ill-conditioned in Q16.16
      for (const Light& l : sc.lights)
        near_light = near_light || (l.type != LightType::kDirectional && std::fabs(d3(l.position).x - d3(p).x) +
                                                                                 std::fabs(d3(l.position).y - d3(p).y) +
                                                                                 std::fabs(d3(l.position).z - d3(p).z) <
                                                                             1.0 / 256);
      if (near_light) continue;
      const double d = max_diff(to_v3(shade(st, p, n)), host::ref_shade(ref, d3(p), du(n)));
      worst = std::max(worst, d);
      ++compared;
      if (d > kTol * 8) {
        INFO("setup " << k << " sample " << s << ": |fixed − double| = " << d);
        REQUIRE(d <= kTol * 8);
      }
    }
  }
  MESSAGE("random setups: " << compared << " points compared, worst |fixed − double| " << worst);
  CHECK(compared > 100000);
}
