// SPDX-License-Identifier: MIT
// host_sim/ref_lighting.cpp — see ref_lighting.hpp.
#include "ref_lighting.hpp"

#include <algorithm>
#include <cmath>

#include "host_math.hpp"

namespace fixshade::host {

namespace {

// max(x, 0)^e with 0^0 = 1.
double pow0(double x, double e) {
  return e == 0 ? 1.0 : std::pow(std::max(x, 0.0), e);
}
bool nonzero(V3 a) {
  return a.x != 0 || a.y != 0 || a.z != 0;
}
double max3(V3 a) {
  return std::max({a.x, a.y, a.z});
}
V3 clamp01(V3 c) {
  return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

bool contributes(const MaterialD& m, const LightD& li) {
  return nonzero(mul(m.ambient, li.ambient)) || nonzero(mul(m.diffuse, li.diffuse)) ||
         nonzero(mul(m.specular, li.specular));
}
bool attenuated(const LightD& li) {
  return !(li.kc == 1 && li.kl == 0 && li.kq == 0);
}
bool has_cone(const LightD& li) {
  return li.kind == LightKind::kSpot && li.spot_cutoff_deg < 180;
}

// att = 1/(kc + kl·d + kq·d²); a zero (or negative) denominator gives 1e30 (ref_lighting.hpp).
double attenuation(const LightD& li, double dist) {
  const double den = li.kc + li.kl * dist + li.kq * dist * dist;
  return den > 0 ? 1.0 / den : 1e30;
}

// The light's direction l at p, and att·spot.
struct Incidence {
  V3 l;
  double k;
  double cone_cos;  // −l·s (spot), else 1
};
Incidence incidence(const LightD& li, V3 p) {
  if (li.kind == LightKind::kDirectional) return {normalize(li.direction), 1.0, 1.0};
  const V3 d = li.position - p;
  Incidence in{normalize(d), attenuated(li) ? attenuation(li, length(d)) : 1.0, 1.0};
  if (has_cone(li)) {
    in.cone_cos = -dot(in.l, normalize(li.spot_direction));
    in.k *= in.cone_cos >= std::cos(li.spot_cutoff_deg * kPi / 180.0) ? pow0(in.cone_cos, li.spot_exponent) : 0.0;
  }
  return in;
}

// (n ⊙ h)^s (Blinn) or (r ⊙ v)^s (Phong), for n·l > 0.
double specular_power(const RefLighting& lit, V3 n, V3 l, V3 v) {
  double c;
  if (lit.blinn) {
    const V3 h = l + v;
    c = length(h) > 0 ? dot(n, normalize(h)) : 0.0;
  } else {
    c = dot((2 * dot(n, l)) * n - l, v);
  }
  return pow0(c, lit.material.shininess);
}

V3 viewer(const RefLighting& lit, V3 p) {
  return lit.local_viewer && length(p) > 0 ? normalize(-p) : V3{0, 0, 1};
}

}  // namespace

RefLighting ref_lighting(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m) {
  RefLighting r;
  r.material = m;
  r.lights = eye_lights;
  r.global_ambient = scene.global_ambient;
  r.blinn = scene.blinn;
  r.local_viewer = scene.local_viewer;
  return r;
}

// c = e + a_m·a_global + Σ_i att_i·spot_i·[a_m·a_i + (n ⊙ l_i)·d_m·d_i + f_i·(n ⊙ h_i)^s·s_m·s_i]
V3 ref_shade_unclamped(const RefLighting& lit, V3 p, V3 n) {
  const MaterialD& m = lit.material;
  V3 c = m.emission + mul(m.ambient, lit.global_ambient);
  const V3 v = viewer(lit, p);
  for (const LightD& li : lit.lights) {
    if (!contributes(m, li)) continue;
    const Incidence in = incidence(li, p);
    if (in.k == 0) continue;
    V3 term = mul(m.ambient, li.ambient);
    const double nl = dot(n, in.l);
    if (nl > 0) {  // f_i = 1
      const V3 dif = mul(m.diffuse, li.diffuse), spe = mul(m.specular, li.specular);
      if (nonzero(dif)) term = term + nl * dif;
      if (nonzero(spe)) term = term + specular_power(lit, n, in.l, v) * spe;
    }
    // att·spot may be 1e30 (kc = 0 at d = 0): a zero channel stays 0.
    c = c + V3{term.x > 0 ? in.k * term.x : 0, term.y > 0 ? in.k * term.y : 0, term.z > 0 ? in.k * term.z : 0};
  }
  return c;
}

V3 ref_shade(const RefLighting& lit, V3 p, V3 n) {
  return clamp01(ref_shade_unclamped(lit, p, n));
}

FeatureMask ref_lighting_features(const RefLighting& lit) {
  FeatureMask fx = 0;
  bool specular = false;
  for (const LightD& li : lit.lights) {
    if (!contributes(lit.material, li)) continue;
    if (li.kind != LightKind::kDirectional) {
      fx |= feature::kPointLight;
      if (attenuated(li)) fx |= feature::kAttenuation;
      if (has_cone(li)) fx |= feature::kSpotLight;
    }
    specular = specular || nonzero(mul(lit.material.specular, li.specular));
  }
  if (specular) {
    fx |= feature::kSpecular;
    if (!lit.blinn) fx |= feature::kPhongSpecular;
    if (lit.local_viewer) fx |= feature::kLocalViewer;
  }
  return fx;
}

bool ref_needs_normal(const RefLighting& lit) {
  for (const LightD& li : lit.lights)
    if (contributes(lit.material, li) &&
        (nonzero(mul(lit.material.diffuse, li.diffuse)) || nonzero(mul(lit.material.specular, li.specular))))
      return true;
  return false;
}

bool ref_needs_position(const RefLighting& lit) {
  const FeatureMask f = ref_lighting_features(lit);
  return (f & feature::kPointLight) != 0 || (f & feature::kLocalViewer) != 0;
}

bool ref_near_lighting_edge(const RefLighting& lit, V3 p, V3 n, double tol) {
  constexpr double kHalfLsb = 0.5 / 63;
  const MaterialD& m = lit.material;
  const V3 v = viewer(lit, p);
  for (const LightD& li : lit.lights) {
    if (!contributes(m, li)) continue;
    const V3 spe = mul(m.specular, li.specular);
    const bool cone = has_cone(li);
    if (!nonzero(spe) && !cone) continue;  // neither the n·l switch nor a cone edge can jump
    Incidence in = incidence(li, p);
    bool cone_edge = false;
    if (cone) {
      const double cc = std::cos(li.spot_cutoff_deg * kPi / 180.0);
      cone_edge = std::fabs(in.cone_cos - cc) < tol;
      if (cone_edge)
        in.k = (attenuated(li) ? attenuation(li, length(li.position - p)) : 1.0) * pow0(in.cone_cos, li.spot_exponent);
      if (!cone_edge && in.cone_cos < cc) continue;  // well outside the cone: contributes nothing
    }
    const double nl = dot(n, in.l);
    const double spec = nonzero(spe) ? specular_power(lit, n, in.l, v) * max3(spe) : 0.0;
    if (std::fabs(nl) < tol && in.k * spec > kHalfLsb) return true;
    if (cone_edge) {
      const double term =
          max3(mul(m.ambient, li.ambient) + std::max(nl, 0.0) * mul(m.diffuse, li.diffuse)) + (nl > 0 ? spec : 0.0);
      if (in.k * term > kHalfLsb) return true;
    }
  }
  return false;
}

}  // namespace fixshade::host
