// SPDX-License-Identifier: MIT
// host_sim/ref_lighting.cpp — see ref_lighting.hpp.
#include "ref_lighting.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_math.hpp"

namespace fixshade::host {

namespace {

V3 add(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 sub(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 scale(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
V3 hadamard(V3 a, V3 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
double dot3(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
double len3(V3 a) {
  return std::sqrt(dot3(a, a));
}
V3 unit3(V3 a) {
  const double l = len3(a);
  return l > 0 ? scale(1.0 / l, a) : V3{};
}
// max(x, 0)^e with 0^0 = 1.
double pow0(double x, double e) {
  return e == 0 ? 1.0 : std::pow(std::max(x, 0.0), e);
}
bool nonzero(V3 a) {
  return a.x != 0 || a.y != 0 || a.z != 0;
}

constexpr double kPiRef = 3.14159265358979323846;
static_assert(kPiRef == kPi, "the shading and the near-edge test use the same pi");

V3 clamp01(V3 c) {
  return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

// att = 1/(kc + kl·d + kq·d²); a zero (or negative) denominator gives 1e30 (ref_lighting.hpp).
double attenuation(const LightD& li, double dist) {
  const double den = li.kc + li.kl * dist + li.kq * dist * dist;
  return den > 0 ? 1.0 / den : 1e30;
}

// c + k·term, channels with term ≤ 0 left alone (k may be 1e30: 0·1e30 stays 0).
V3 accumulate(V3 c, double k, V3 term) {
  return add(c, {term.x > 0 ? k * term.x : 0, term.y > 0 ? k * term.y : 0, term.z > 0 ? k * term.z : 0});
}

V3 shade_core(const MaterialD& m, const std::vector<LightD>& lights, V3 global_ambient, bool blinn, bool local_viewer,
              V3 p, V3 n) {
  V3 c = add(m.emission, hadamard(m.ambient, global_ambient));
  V3 v{0, 0, 1};
  if (local_viewer && len3(p) > 0) v = unit3(scale(-1, p));
  for (const LightD& li : lights) {
    V3 l{};
    double att = 1, spot = 1;
    if (li.kind == LightKind::kDirectional) {
      l = unit3(li.direction);
    } else {
      const V3 d = sub(li.position, p);
      const double dist = len3(d);
      l = unit3(d);  // zero when the light is at the point
      att = attenuation(li, dist);
      if (li.kind == LightKind::kSpot && li.spot_cutoff_deg < 180) {
        const double ca = -dot3(l, unit3(li.spot_direction));
        spot = ca >= std::cos(li.spot_cutoff_deg * kPiRef / 180.0) ? pow0(ca, li.spot_exponent) : 0.0;
      }
    }
    const double k = att * spot;
    V3 term = hadamard(m.ambient, li.ambient);
    const double nl = dot3(n, l);
    if (nl > 0) {
      term = add(term, scale(nl, hadamard(m.diffuse, li.diffuse)));
      double cs;
      if (blinn) {
        const V3 hv = add(l, v);
        cs = len3(hv) > 0 ? dot3(n, unit3(hv)) : 0.0;
      } else {
        const V3 r = sub(scale(2 * nl, n), l);
        cs = dot3(r, v);
      }
      term = add(term, scale(pow0(cs, m.shininess), hadamard(m.specular, li.specular)));
    }
    c = accumulate(c, k, term);
  }
  return c;
}

// The near-edge test's own helpers (host_math's normalize/dot; kept apart from the
// shading's so that each form is evaluated by exactly the expressions it always was).
double pow_gl(double x, double e) {
  return e == 0 ? 1.0 : std::pow(std::max(x, 0.0), e);
}
double max3(V3 a) {
  return std::max({a.x, a.y, a.z});
}
constexpr double kHalfLsb = 0.5 / 63;

}  // namespace

V3 ref_shade_unclamped(const RefLighting& lit, V3 p, V3 n) {
  return shade_core(lit.material, lit.lights, lit.global_ambient, lit.blinn, lit.local_viewer, p, n);
}

V3 ref_shade(const RefLighting& lit, V3 p, V3 n) {
  return clamp01(ref_shade_unclamped(lit, p, n));
}

V3 ref_shade(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m, V3 p, V3 n) {
  return clamp01(shade_core(m, eye_lights, scene.global_ambient, scene.blinn, scene.local_viewer, p, n));
}

RefLighting ref_lighting(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m) {
  RefLighting r;
  r.material = m;
  r.lights = eye_lights;
  r.global_ambient = scene.global_ambient;
  r.blinn = scene.blinn;
  r.local_viewer = scene.local_viewer;
  return r;
}

EffectMask ref_lighting_effects(const RefLighting& lit) {
  using namespace effect;
  const MaterialD& m = lit.material;
  EffectMask fx = 0;
  bool ambient = nonzero(m.emission) || nonzero(hadamard(m.ambient, lit.global_ambient));
  for (const LightD& li : lit.lights) {
    const bool amb = nonzero(hadamard(m.ambient, li.ambient));
    const bool dif = nonzero(hadamard(m.diffuse, li.diffuse));
    const bool spe = nonzero(hadamard(m.specular, li.specular));
    if (!amb && !dif && !spe) continue;  // contributes exactly 0
    ambient = ambient || amb;
    if (li.kind != LightKind::kDirectional) {
      fx |= kPositional;
      if (!(li.kc == 1 && li.kl == 0 && li.kq == 0)) fx |= kAttenuation;
      if (li.kind == LightKind::kSpot && li.spot_cutoff_deg < 180) fx |= kSpot;
    }
    if (dif) fx |= kDiffuse;
    if (spe) fx |= kSpecular;
  }
  if (ambient) fx |= kAmbient;
  if (fx & kSpecular) {
    if (lit.blinn) fx |= kBlinn;
    if (lit.local_viewer) fx |= kLocalViewer;
  }
  return fx;
}

bool ref_near_lighting_edge(const RefLighting& lit, V3 p, V3 n, double tol) {
  const MaterialD& m = lit.material;
  const V3 v = lit.local_viewer ? normalize(-p) : V3{0, 0, 1};
  for (const LightD& li : lit.lights) {
    V3 l;
    double att = 1, spot = 1;
    bool spot_edge = false;
    if (li.kind == LightKind::kDirectional) {
      l = normalize(li.direction);
    } else {
      const V3 d = li.position - p;
      const double dist = length(d);
      l = normalize(d);
      att = attenuation(li, dist);
      if (li.kind == LightKind::kSpot && li.spot_cutoff_deg < 180) {
        const double ca = dot(-l, li.spot_direction), cc = std::cos(li.spot_cutoff_deg * kPi / 180.0);
        spot_edge = std::fabs(ca - cc) < tol;
        spot = pow_gl(ca, li.spot_exponent);
        if (!spot_edge && ca < cc) continue;  // well outside the cone: contributes nothing
      }
    }
    const double nl = dot(n, l);
    const double sp =
        lit.blinn ? pow_gl(dot(n, normalize(l + v)), m.shininess) : pow_gl(dot((2 * nl) * n - l, v), m.shininess);
    const double spec = sp * max3(mul(m.specular, li.specular));
    if (std::fabs(nl) < tol && att * spot * spec > kHalfLsb) return true;
    if (spot_edge) {
      const double term =
          max3(mul(m.ambient, li.ambient) + std::max(nl, 0.0) * mul(m.diffuse, li.diffuse)) + (nl > 0 ? spec : 0.0);
      if (att * spot * term > kHalfLsb) return true;
    }
  }
  return false;
}

RefShader::RefShader(RefLighting lighting, bool specialise)
    : lighting_(std::move(lighting)), specialise_(specialise), effects_(ref_lighting_effects(lighting_)) {
  const MaterialD& m = lighting_.material;
  base_ = add(m.emission, hadamard(m.ambient, lighting_.global_ambient));
  for (const LightD& li : lighting_.lights) {
    Light L;
    L.src = &li;
    L.amb = hadamard(m.ambient, li.ambient);
    L.dif = hadamard(m.diffuse, li.diffuse);
    L.spe = hadamard(m.specular, li.specular);
    L.diffuse = nonzero(L.dif);
    L.specular = nonzero(L.spe);
    if (!nonzero(L.amb) && !L.diffuse && !L.specular) continue;
    L.directional = li.kind == LightKind::kDirectional;
    if (L.directional) {
      L.l = unit3(li.direction);
      const V3 hv = add(L.l, V3{0, 0, 1});
      L.h_valid = len3(hv) > 0;
      if (L.h_valid) L.h = unit3(hv);
    } else {
      L.attenuated = !(li.kc == 1 && li.kl == 0 && li.kq == 0);
      L.cone = li.kind == LightKind::kSpot && li.spot_cutoff_deg < 180;
      if (L.cone) {
        L.spot_dir = unit3(li.spot_direction);
        L.cos_cutoff = std::cos(li.spot_cutoff_deg * kPiRef / 180.0);
      }
    }
    lights_.push_back(L);
  }
  // No light term depends on p or n: the sum of the general form with att = spot = 1.
  constant_ = base_;
  for (const Light& L : lights_) constant_ = accumulate(constant_, 1.0 * 1.0, L.amb);
}

V3 RefShader::shade(V3 p, V3 n) const {
  return clamp01(shade_unclamped(p, n));
}

V3 RefShader::shade_unclamped(V3 p, V3 n) const {
  if (!specialise_) return ref_shade_unclamped(lighting_, p, n);
  if (constant()) return constant_;
  const bool local = (effects_ & effect::kLocalViewer) != 0;  // only with specular
  const bool blinn = lighting_.blinn;
  V3 v{0, 0, 1};
  if (local && len3(p) > 0) v = unit3(scale(-1, p));
  V3 c = base_;
  for (const Light& L : lights_) {
    V3 l{};
    double att = 1, spot = 1;
    if (L.directional) {
      l = L.l;
    } else {
      const LightD& li = *L.src;
      const V3 d = sub(li.position, p);
      if (L.attenuated) {
        att = attenuation(li, len3(d));
      }
      l = unit3(d);
      if (L.cone) {
        const double ca = -dot3(l, L.spot_dir);
        spot = ca >= L.cos_cutoff ? pow0(ca, li.spot_exponent) : 0.0;
      }
    }
    const double k = att * spot;
    if (k == 0) continue;  // every term is finite: k·term = 0 adds nothing
    V3 term = L.amb;
    if (L.diffuse || L.specular) {
      const double nl = dot3(n, l);
      if (nl > 0) {
        if (L.diffuse) term = add(term, scale(nl, L.dif));
        if (L.specular) {
          double cs;
          if (blinn) {
            if (L.directional && !local) {
              cs = L.h_valid ? dot3(n, L.h) : 0.0;
            } else {
              const V3 hv = add(l, v);
              cs = len3(hv) > 0 ? dot3(n, unit3(hv)) : 0.0;
            }
          } else {
            const V3 r = sub(scale(2 * nl, n), l);
            cs = dot3(r, v);
          }
          term = add(term, scale(pow0(cs, lighting_.material.shininess), L.spe));
        }
      }
    }
    c = accumulate(c, k, term);
  }
  return c;
}

bool RefShader::near_lighting_edge(V3 p, V3 n, double tol) const {
  if (!specialise_) return ref_near_lighting_edge(lighting_, p, n, tol);
  if (!has_edges()) return false;
  const MaterialD& m = lighting_.material;
  const bool local = (effects_ & effect::kLocalViewer) != 0;
  const V3 v = local ? normalize(-p) : V3{0, 0, 1};
  for (const Light& L : lights_) {
    // Without specular the n·l switch adds 0; without a cone there is no cone edge.
    if (!L.specular && !L.cone) continue;
    const LightD& li = *L.src;
    V3 l;
    double att = 1, spot = 1;
    bool spot_edge = false;
    if (L.directional) {
      l = normalize(li.direction);
    } else {
      const V3 d = li.position - p;
      if (L.attenuated) {
        att = attenuation(li, length(d));
      }
      l = normalize(d);
      if (L.cone) {
        // L.cos_cutoff is the general form's cc: kPiRef and kPi are the same double.
        const double ca = dot(-l, li.spot_direction), cc = L.cos_cutoff;
        spot_edge = std::fabs(ca - cc) < tol;
        spot = pow_gl(ca, li.spot_exponent);
        if (!spot_edge && ca < cc) continue;
      }
    }
    const double nl = dot(n, l);
    double spec = 0;
    if (L.specular) {
      const double sp = lighting_.blinn ? pow_gl(dot(n, normalize(l + v)), m.shininess)
                                        : pow_gl(dot((2 * nl) * n - l, v), m.shininess);
      spec = sp * max3(L.spe);
      if (std::fabs(nl) < tol && att * spot * spec > kHalfLsb) return true;
    }
    if (spot_edge) {
      const double term = max3(L.amb + std::max(nl, 0.0) * L.dif) + (nl > 0 ? spec : 0.0);
      if (att * spot * term > kHalfLsb) return true;
    }
  }
  return false;
}

}  // namespace fixshade::host
