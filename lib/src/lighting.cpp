// SPDX-License-Identifier: MIT
// Lighting setup: validation, the per-draw products, the effect bits; and the general
// instantiation of shade().
#include "fixshade/lighting.hpp"

#include "fixshade/internal/imath.hpp"

namespace fixshade {

namespace {

uint32_t u(Q16_16 v) {
  return static_cast<uint32_t>(v.raw());
}  // validated ≥ 0

void products(Rgb m, Rgb l, uint32_t out[3]) {
  out[0] = mul_q16_sat(u(m.r), u(l.r));
  out[1] = mul_q16_sat(u(m.g), u(l.g));
  out[2] = mul_q16_sat(u(m.b), u(l.b));
}

bool any(const uint32_t c[3]) {
  return (c[0] | c[1] | c[2]) != 0;
}

}  // namespace

template Rgb shade<effect::kGeneral>(const LightingSetup&, Vec3q, Vec3u);

Status prepare_lighting(const LightingParams& params, const Material& material, LightingSetup* out) {
  if (const Status s = validate(params); s != Status::kOk) return s;
  if (const Status s = validate(material); s != Status::kOk) return s;
  LightingSetup st{};
  st.params = params;
  st.material = material;
  st.blinn = params.specular == SpecularModel::kBlinnPhong;
  st.local_viewer = params.viewer == Viewer::kLocal;
  make_specular_pow(material.shininess, &st.shiny);

  uint32_t ag[3];
  products(material.ambient, params.global_ambient, ag);
  st.base[0] = add_sat_u32(u(material.emission.r), ag[0]);
  st.base[1] = add_sat_u32(u(material.emission.g), ag[1]);
  st.base[2] = add_sat_u32(u(material.emission.b), ag[2]);

  EffectMask fx = 0;
  for (int i = 0; i < params.light_count; ++i) {
    const Light& src = params.lights[i];
    PreparedLight L{};
    L.type = src.type;
    products(material.ambient, src.ambient, L.amb);
    products(material.diffuse, src.diffuse, L.dif);
    products(material.specular, src.specular, L.spe);
    if (!any(L.amb) && !any(L.dif) && !any(L.spe)) continue;  // contributes exactly 0
    L.specular = any(L.spe);
    if (L.type == LightType::kDirectional) {
      // att = spot = 1: the ambient product is a constant of the draw.
      for (int c = 0; c < 3; ++c) st.base[c] = add_sat_u32(st.base[c], L.amb[c]), L.amb[c] = 0;
      L.l = src.direction;
      // h = normalize(l/|l| + (0,0,1)) with l made exactly unit first (in Q.30): the Q2.14 l
      // is only unit within 2^-12, and h is ill-conditioned when l is near −v.
      const int64_t lx = src.direction.x.raw(), ly = src.direction.y.raw(), lz = src.direction.z.raw();
      const uint64_t r = internal::isqrt64(static_cast<uint64_t>(lx * lx + ly * ly + lz * lz) << 32);  // |l|·2^16
      const int64_t k = int64_t{1} << 46;
      const auto unit30 = [&](int64_t c) { return c * k / static_cast<int64_t>(r); };  // l̂·2^30
      L.h_valid = normalize64(unit30(lx), unit30(ly), unit30(lz) + (int64_t{1} << 30), &L.h);
    } else {
      L.position = src.position;
      L.kc = u(src.kc), L.kl = u(src.kl), L.kq = u(src.kq);
      L.attenuated = !(L.kc == 65536 && L.kl == 0 && L.kq == 0);
      fx |= effect::kPositional;
      if (L.attenuated) fx |= effect::kAttenuation;
      if (any(L.amb)) fx |= effect::kAmbient;
      if (L.type == LightType::kSpot) {
        fx |= effect::kSpot;
        L.spot_dir = src.spot_direction;
        // −l·s ≥ cos_cutoff ⇔ |l + s|²/2 ≤ 1 − cos_cutoff (unit vectors), in Q3.29.
        L.spot_tcut = static_cast<uint32_t>(16384 - src.cos_cutoff.raw()) << 15;
        L.spot_pow = make_pow(src.spot_exponent);
      }
    }
    if (any(L.dif)) fx |= effect::kDiffuse;
    if (L.specular) fx |= effect::kSpecular;
    st.lights[st.count++] = L;
  }
  if (any(st.base)) fx |= effect::kAmbient;
  if (fx & effect::kSpecular) {
    if (st.blinn) fx |= effect::kBlinn;
    if (st.local_viewer) fx |= effect::kLocalViewer;
  }
  st.effects = fx;
  *out = st;
  return Status::kOk;
}

EffectMask lighting_effects(const LightingSetup& setup) {
  return setup.effects;
}

}  // namespace fixshade
