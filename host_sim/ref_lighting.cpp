// SPDX-License-Identifier: MIT
// host_sim/ref_lighting.cpp — see ref_lighting.hpp.
#include "ref_lighting.hpp"

#include <algorithm>
#include <cmath>

#include "fixshade/shadow.hpp"
#include "host_math.hpp"
#include "raycast.hpp"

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
bool is_area(const LightD& li) {
  return li.kind == LightKind::kRectangle || li.kind == LightKind::kDisc;
}

// An area light's frame: centre, the two in-plane vectors (rectangle: the half-edges; disc:
// orthogonal radius vectors, w = e × u, as the library builds them), the emitting normal, area.
struct AreaFrame {
  V3 c, u, w, e;
  double area;
};
AreaFrame area_frame(const LightD& li) {
  AreaFrame f{li.position, li.edge_u, li.edge_v, {}, 0};
  if (li.kind == LightKind::kRectangle) {
    const V3 x = cross(li.edge_u, li.edge_v);
    f.e = normalize(x);
    f.area = 4 * length(x);
  } else {
    f.e = normalize(li.spot_direction);
    const double ax = std::fabs(f.e.x), ay = std::fabs(f.e.y), az = std::fabs(f.e.z);
    const V3 t = ax <= ay && ax <= az ? V3{1, 0, 0} : (ay <= az ? V3{0, 1, 0} : V3{0, 0, 1});
    const V3 pu = normalize(cross(f.e, t));
    f.u = li.radius * pu;
    f.w = li.radius * cross(f.e, pu);
    f.area = kPi * li.radius * li.radius;
  }
  return f;
}

// (n⊙h)^s or (r⊙v)^s for n·l > 0.
double lobe(const RefLighting& lit, V3 n, V3 l, V3 v);

// Lambert's formula: ½·Σ θ_e·(n·γ_e) over the polygon of points q (from p), clipped to n·x ≥ 0.
double polygon_g(const std::vector<V3>& q, V3 p, V3 n) {
  std::vector<V3> d, poly;
  for (const V3& x : q) d.push_back(x - p);
  const size_t m = d.size();
  for (size_t k = 0; k < m; ++k) {
    const V3 a = d[k], b = d[(k + 1) % m];
    const double ha = dot(n, a), hb = dot(n, b);
    if (ha >= 0) poly.push_back(a);
    if ((ha > 0 && hb < 0) || (ha < 0 && hb > 0)) poly.push_back(a + (ha / (ha - hb)) * (b - a));
  }
  if (poly.size() < 3) return 0;
  double sum = 0;
  for (size_t k = 0; k < poly.size(); ++k) {
    const V3 a = poly[k], b = poly[(k + 1) % poly.size()];
    const V3 c = cross(a, b);
    const double lc = length(c);
    if (lc == 0) continue;
    sum += std::atan2(lc, dot(a, b)) * dot(n, c) / lc;
  }
  return std::clamp(sum / 2, 0.0, kPi);
}

// The point of stratum (i, j) of k² on the light (the library's layout, lighting.hpp).
V3 stratum_point(const LightD& li, const AreaFrame& f, int i, int j, int k) {
  if (li.kind == LightKind::kRectangle) return f.c + ((2.0 * i + 1 - k) / k) * f.u + ((2.0 * j + 1 - k) / k) * f.w;
  const double rho = std::sqrt((i + 0.5) / k), phi = 2 * kPi * (j + 0.5) / k;
  return f.c + (rho * std::cos(phi)) * f.u + (rho * std::sin(phi)) * f.w;
}

// Exact visibility of the segment p → q (ideal shadows).
bool visible(const RefLighting& lit, V3 p, V3 q) {
  if (lit.occluders == nullptr) return true;
  const V3 d = q - p;
  const double len = length(d);
  return len == 0 || !lit.occluders->blocked(p, (1 / len) * d, len);
}

double representative_s(const RefLighting& lit, const LightD& li, const AreaFrame& f, V3 p, V3 n, V3 v) {
  const V3 r = 2 * dot(n, v) * n - v;
  const V3 rel = f.c - p;
  const double re = dot(r, f.e), dist = -dot(rel, f.e);
  V3 off;
  if (re < 0) {
    off = (dist / -re) * r - rel;
  } else {
    off = 262144.0 * (r - re * f.e);  // the library's 2^18: far outside, in r's in-plane direction
  }
  V3 pt;
  if (li.kind == LightKind::kRectangle) {
    const double su = std::clamp(dot(off, f.u) / dot(f.u, f.u), -1.0, 1.0);
    const double sw = std::clamp(dot(off, f.w) / dot(f.w, f.w), -1.0, 1.0);
    pt = f.c + su * f.u + sw * f.w;
  } else {
    const double lo = length(off);
    pt = f.c + (lo > li.radius ? (li.radius / lo) * off : off);
  }
  const V3 l = normalize(pt - p);
  if (dot(n, l) <= 0) return 0;
  const double lb = lobe(lit, n, l, v);
  const double cosc = -dot(f.e, normalize(rel));
  if (lb == 0 || cosc <= 0) return 0;
  const double om = f.area * cosc / (dot(rel, rel) + f.area / (2 * kPi));
  const double ol = 8 * kPi / (lit.material.shininess + 4);
  return std::min(lb * om * ol / (om + ol), 2 * kPi);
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

double lobe(const RefLighting& lit, V3 n, V3 l, V3 v);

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

double lobe(const RefLighting& lit, V3 n, V3 l, V3 v) {
  return specular_power(lit, n, l, v);
}

V3 viewer(const RefLighting& lit, V3 p) {
  return lit.local_viewer && length(p) > 0 ? normalize(-p) : V3{0, 0, 1};
}

}  // namespace

AreaFactors ref_area_factors(const RefLighting& lit, const LightD& li, V3 p, V3 n, bool ideal) {
  AreaFactors out;
  const AreaFrame f = area_frame(li);
  if (dot(f.c - p, f.e) >= 0) return out;  // on the plane or behind
  const V3 v = viewer(lit, p);
  const bool want_s = nonzero(mul(lit.material.specular, li.specular));
  const int k = ideal ? kIdealSamples : li.area_samples;
  const bool sample_g = ideal || !li.area_exact, sample_s = want_s && (ideal || li.area_spec_sampled);
  if (!sample_g) {
    std::vector<V3> q;
    if (li.kind == LightKind::kRectangle) {
      const int su[4] = {1, 1, -1, -1}, sw[4] = {1, -1, -1, 1};
      for (int i = 0; i < 4; ++i) q.push_back(f.c + double(su[i]) * f.u + double(sw[i]) * f.w);
    } else {
      const int N = kDiscSides;
      const double kappa = std::sqrt(2 * kPi / (N * std::sin(2 * kPi / N)));
      for (int i = N - 1; i >= 0; --i)
        q.push_back(f.c + (kappa * std::cos(2 * kPi * i / N)) * f.u + (kappa * std::sin(2 * kPi * i / N)) * f.w);
    }
    out.g = polygon_g(q, p, n);
  }
  if (sample_g || sample_s) {
    const double wa = f.area / (double(k) * k);
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const V3 q = stratum_point(li, f, i, j, k);
        const V3 d = q - p;
        const double r2 = dot(d, d);
        if (r2 == 0) continue;
        const V3 l = (1 / std::sqrt(r2)) * d;
        const double cl = -dot(f.e, l), cs = dot(n, l);
        if (cl <= 0 || cs <= 0) continue;
        if (ideal && li.shadow.enabled && !visible(lit, p, q)) continue;
        const double w = wa * cl / r2;
        if (sample_g) out.g += w * cs;
        if (sample_s) out.s += w * lobe(lit, n, l, v);
      }
    out.g = std::min(out.g, kPi);
    out.s = std::min(out.s, 2 * kPi);
  }
  if (want_s && !sample_s) out.s = representative_s(lit, li, f, p, n, v);
  return out;
}

double ref_shadow_visibility(const ShadowLookupD& m, V3 p_eye, double cos_nl) {
  const V3 q = transform_point(m.eye_to_light, p_eye);
  const double w = -q.z;
  if (w < m.near || w > m.far) return 1;
  const double p00 = m.projection[0][0], p11 = m.projection[1][1];
  const double xn = m.perspective ? p00 * q.x / w : p00 * q.x + m.projection[0][3];
  const double yn = m.perspective ? p11 * q.y / w : p11 * q.y + m.projection[1][3];
  const double tx = (xn + 1) * m.width / 2, ty = (1 - yn) * m.height / 2;
  if (tx < 0 || ty < 0 || tx >= m.width || ty >= m.height) return 1;
  const double scale = 65535 / (m.far - m.near);
  const double dr = (w - m.near) * scale;
  const double pmin = std::min(p00 * m.width, p11 * m.height);
  const auto texel = [&](double at) { return (m.perspective ? 2 * at : 2.0) / pmin; };
  const double c = std::max(cos_nl, 1.0 / 65536);
  const double tan_t = std::min(std::sqrt(std::max(0.0, 1 - c * c)) / c, 16.0);
  const double tau_d = texel(w) * scale;
  const auto bias = [&](double radius) {
    return m.bias_constant * scale + m.bias_slope * tau_d * tan_t * (1 + radius);
  };
  const auto taps = [&](int k, double radius, double thr, double* sum) {
    const double step = k > 0 ? radius / k : 0;
    int blocked = 0;
    for (int j = -k; j <= k; ++j) {
      const double sy = std::floor(ty + j * step);
      if (sy < 0 || sy >= m.height) continue;
      for (int i = -k; i <= k; ++i) {
        const double sx = std::floor(tx + i * step);
        if (sx < 0 || sx >= m.width) continue;
        const uint16_t t = m.texels[static_cast<size_t>(sy) * static_cast<size_t>(m.width) + static_cast<size_t>(sx)];
        if (t < thr) {
          ++blocked;
          if (sum) *sum += t;
        }
      }
    }
    return blocked;
  };
  const auto visibility = [&](int k, double radius) {
    const int n = (2 * k + 1) * (2 * k + 1);
    return double(n - taps(k, radius, dr - bias(radius), nullptr)) / n;
  };
  if (m.light_size == 0) return visibility(m.filter, m.filter);
  const int k = std::max(m.filter, 1);
  const auto clampr = [&](double r) { return std::clamp(r, double(k), double(fixshade::kMaxShadowRadius)); };
  const double rs = clampr(m.light_size * (w - m.near) / w / texel(m.near));
  double sum = 0;
  const int nb = taps(k, rs, dr - bias(rs), &sum);
  if (nb == 0) return 1;
  const double wb = m.near + sum / nb / scale;
  if (wb <= 0) return 0;
  const double rp = clampr(m.light_size * std::max(w - wb, 0.0) / wb / texel(w) / 2);
  return visibility(k, rp);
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

// c = e + a_m·a_global + Σ_i att_i·spot_i·[a_m·a_i + (n ⊙ l_i)·d_m·d_i + f_i·(n ⊙ h_i)^s·s_m·s_i]
V3 ref_shade_unclamped(const RefLighting& lit, V3 p, V3 n) {
  const MaterialD& m = lit.material;
  V3 c = m.emission + mul(m.ambient, lit.global_ambient);
  const V3 v = viewer(lit, p);
  for (const LightD& li : lit.lights) {
    if (!contributes(m, li)) continue;
    const V3 dif = mul(m.diffuse, li.diffuse), spe = mul(m.specular, li.specular);
    const bool shadowed = li.shadow.enabled && (nonzero(dif) || nonzero(spe));
    if (is_area(li)) {
      c = c + mul(m.ambient, li.ambient);
      if (!nonzero(dif) && !nonzero(spe)) continue;
      const AreaFactors a = ref_area_factors(lit, li, p, n, lit.ideal);
      double vis = 1;
      if (shadowed && !lit.ideal && li.shadow_lookup != nullptr && (a.g > 0 || a.s > 0))
        vis = ref_shadow_visibility(*li.shadow_lookup, p, dot(n, normalize(li.position - p)));
      c = c + (vis * a.g) * dif + (vis * a.s) * spe;
      continue;
    }
    const Incidence in = incidence(li, p);
    if (in.k == 0) continue;
    V3 term = mul(m.ambient, li.ambient);
    const double nl = dot(n, in.l);
    if (nl > 0) {  // f_i = 1
      double vis = 1;
      if (shadowed && lit.ideal) {
        vis = li.kind == LightKind::kDirectional ? (lit.occluders && lit.occluders->blocked(p, in.l, INFINITY) ? 0 : 1)
                                                 : (visible(lit, p, li.position) ? 1 : 0);
      } else if (shadowed && li.shadow_lookup != nullptr) {
        vis = ref_shadow_visibility(*li.shadow_lookup, p, nl);
      }
      if (nonzero(dif)) term = term + (vis * nl) * dif;
      if (nonzero(spe)) term = term + (vis * specular_power(lit, n, in.l, v)) * spe;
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
    const bool oriented =
        nonzero(mul(lit.material.diffuse, li.diffuse)) || nonzero(mul(lit.material.specular, li.specular));
    if (li.shadow.enabled && oriented) fx |= feature::kShadow;
    if (is_area(li)) {
      fx |= feature::kAreaLight;
    } else if (li.kind != LightKind::kDirectional) {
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
  if ((f & (feature::kShadow | feature::kAreaLight)) != 0) {
    for (const LightD& li : lit.lights)
      if (contributes(lit.material, li) && (is_area(li) || li.shadow.enabled) &&
          (nonzero(mul(lit.material.diffuse, li.diffuse)) || nonzero(mul(lit.material.specular, li.specular))))
        return true;
  }
  return (f & feature::kPointLight) != 0 || (f & feature::kLocalViewer) != 0;
}

bool ref_near_lighting_edge(const RefLighting& lit, V3 p, V3 n, double tol) {
  constexpr double kHalfLsb = 0.5 / 63;
  const MaterialD& m = lit.material;
  const V3 v = viewer(lit, p);
  for (const LightD& li : lit.lights) {
    if (!contributes(m, li)) continue;
    if (li.shadow.enabled && li.shadow_lookup != nullptr &&
        (nonzero(mul(m.diffuse, li.diffuse)) || nonzero(mul(m.specular, li.specular)))) {
      // A shadow lookup is a step function of the point (a tap crossing a texel edge or its depth
      // threshold): near a step when moving p by tol·(its distance) or cos(n, l) by tol changes it.
      const V3 toward = li.kind == LightKind::kDirectional ? normalize(li.direction) : normalize(li.position - p);
      const double c = dot(n, toward);
      if (c > 0) {
        const double base = ref_shadow_visibility(*li.shadow_lookup, p, c);
        const double d = tol * std::max(length(p), 1.0) / 64;
        const V3 offs[6] = {{d, 0, 0}, {-d, 0, 0}, {0, d, 0}, {0, -d, 0}, {0, 0, d}, {0, 0, -d}};
        for (const V3& o : offs)
          if (ref_shadow_visibility(*li.shadow_lookup, p + o, c) != base) return true;
        if (ref_shadow_visibility(*li.shadow_lookup, p, c + tol) != base ||
            ref_shadow_visibility(*li.shadow_lookup, p, std::max(c - tol, 1e-6)) != base)
          return true;
      }
    }
    if (is_area(li)) continue;  // an area light's own terms are continuous off its plane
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
