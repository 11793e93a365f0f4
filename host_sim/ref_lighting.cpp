// host_sim/ref_lighting.cpp — see ref_lighting.hpp.
#include "ref_lighting.hpp"

#include <algorithm>
#include <cmath>

namespace fixshade::host {

namespace {

V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 scale(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
V3 hadamard(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
double dot3(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len3(V3 a) { return std::sqrt(dot3(a, a)); }
V3 unit3(V3 a) {
  const double l = len3(a);
  return l > 0 ? scale(1.0 / l, a) : V3{};
}
// max(x, 0)^e with 0^0 = 1.
double pow0(double x, double e) { return e == 0 ? 1.0 : std::pow(std::max(x, 0.0), e); }

constexpr double kPiRef = 3.14159265358979323846;

V3 clamp01(V3 c) { return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)}; }

V3 shade_core(const MaterialD& m, const std::vector<LightD>& lights, V3 global_ambient, bool blinn,
              bool local_viewer, V3 p, V3 n) {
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
      const double den = li.kc + li.kl * dist + li.kq * dist * dist;
      att = den > 0 ? 1.0 / den : 1e30;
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
    // k may be 1e30: skip zero terms so that 0·1e30 stays 0.
    c = add(c, {term.x > 0 ? k * term.x : 0, term.y > 0 ? k * term.y : 0, term.z > 0 ? k * term.z : 0});
  }
  return c;
}

}  // namespace

V3 ref_shade_unclamped(const RefLighting& lit, V3 p, V3 n) {
  return shade_core(lit.material, lit.lights, lit.global_ambient, lit.blinn, lit.local_viewer, p, n);
}

V3 ref_shade(const RefLighting& lit, V3 p, V3 n) { return clamp01(ref_shade_unclamped(lit, p, n)); }

V3 ref_shade(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m, V3 p, V3 n) {
  return clamp01(shade_core(m, eye_lights, scene.global_ambient, scene.blinn, scene.local_viewer, p, n));
}

}  // namespace fixshade::host
