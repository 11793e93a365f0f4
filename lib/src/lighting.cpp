// SPDX-License-Identifier: MIT
// Lighting: validation, the per-draw products and flags, and shade().
#include "fixshade/internal/lighting.hpp"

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

constexpr bool kHasSpecular = compiled(feature::kSpecular);
constexpr bool kHasPhongSpecular = kHasSpecular && compiled(feature::kPhongSpecular);
constexpr bool kHasLocalViewer = kHasSpecular && compiled(feature::kLocalViewer);
constexpr bool kHasPositional = compiled(feature::kPointLight);
constexpr bool kHasSpot = kHasPositional && compiled(feature::kSpotLight);
constexpr bool kHasAttenuation = kHasPositional && compiled(feature::kAttenuation);

}  // namespace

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

  FeatureMask fx = 0;
  bool specular = false, positional = false, oriented = false;
  for (int i = 0; i < params.light_count; ++i) {
    const Light& src = params.lights[i];
    PreparedLight L{};
    L.type = src.type;
    products(material.ambient, src.ambient, L.amb);
    products(material.diffuse, src.diffuse, L.dif);
    products(material.specular, src.specular, L.spe);
    if (!any(L.amb) && !any(L.dif) && !any(L.spe)) continue;  // contributes exactly 0
    L.diffuse = any(L.dif);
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
      L.ambient = any(L.amb);
      L.position = src.position;
      L.kc = u(src.kc), L.kl = u(src.kl), L.kq = u(src.kq);
      L.attenuated = !(L.kc == 65536 && L.kl == 0 && L.kq == 0);
      positional = true;
      fx |= feature::kPointLight;
      if (L.attenuated) fx |= feature::kAttenuation;
      if (L.type == LightType::kSpot) {
        fx |= feature::kSpotLight;
        L.spot = true;
        L.spot_dir = src.spot_direction;
        // −l·s ≥ cos_cutoff ⇔ |l + s|²/2 ≤ 1 − cos_cutoff (unit vectors), in Q3.29.
        L.spot_tcut = static_cast<uint32_t>(16384 - src.cos_cutoff.raw()) << 15;
        L.spot_pow = make_pow(src.spot_exponent);
      }
    }
    oriented = oriented || L.diffuse || L.specular;
    specular = specular || L.specular;
    st.lights[st.count++] = L;
  }
  if (specular) {
    fx |= feature::kSpecular;
    if (!st.blinn) fx |= feature::kPhongSpecular;
    if (st.local_viewer) fx |= feature::kLocalViewer;
  }
  st.needs_normal = oriented;
  st.needs_position = positional || (specular && st.local_viewer);
  st.features = fx;
  *out = st;
  return Status::kOk;
}

FeatureMask lighting_features(const LightingSetup& setup) {
  return setup.features;
}

Rgb shade(const LightingSetup& setup, Vec3q p, Vec3u n) {
  using namespace lighting_detail;
  uint64_t r = setup.base[0], g = setup.base[1], b = setup.base[2];  // terms < 2^48 each: no overflow
  const auto add3 = [&r, &g, &b](const uint32_t c[3], uint32_t k) {
    r += mul_q16_wide(c[0], k), g += mul_q16_wide(c[1], k), b += mul_q16_wide(c[2], k);
  };
  Vec3u v = raw3u(0, 0, 16384);
  if constexpr (kHasLocalViewer) {
    if (setup.local_viewer) {
      Vec3u pv{};
      if (normalize(p, &pv)) v = -pv;  // towards the eye; the eye itself keeps (0,0,1)
    }
  }
  const int count = setup.count;
  for (int i = 0; i < count; ++i) {
    const PreparedLight& L = setup.lights[i];
    Vec3u l = L.l;
    bool l_valid = true;
    bool positional = false;
    uint32_t s = 65536;  // att·spot, Q16.16
    if constexpr (kHasPositional) {
      if (L.type != LightType::kDirectional) {
        positional = true;
        const int64_t dx = int64_t{L.position.x.raw()} - p.x.raw();
        const int64_t dy = int64_t{L.position.y.raw()} - p.y.raw();
        const int64_t dz = int64_t{L.position.z.raw()} - p.z.raw();
        const bool need_len = kHasAttenuation && L.attenuated;
        VecLength len{};
        l_valid = normalize_len64(dx, dy, dz, &l, need_len ? &len : nullptr);
        if constexpr (kHasAttenuation) {
          if (need_len) s = attenuation(L, l_valid ? &len : nullptr);
        }
        if constexpr (kHasSpot) {
          if (L.spot) {
            const uint32_t ts = l_valid ? sum2(l, L.spot_dir) : (1u << 29);  // −l·s = 0 if l = 0
            const uint32_t spot = ts <= L.spot_tcut ? pow_t(L.spot_pow, ts) : 0;
            s = mul_q16_small(s, spot);
          }
        }
        if (L.ambient) add3(L.amb, s);
      }
    }
    if (!L.diffuse && !L.specular) continue;
    if (!l_valid) continue;
    const int32_t ndl = dot_q28(n, l);
    if (ndl <= 0) continue;                                                  // f_i = 0: no diffuse, no specular
    const uint32_t ndl16 = (static_cast<uint32_t>(ndl) + (1u << 11)) >> 12;  // Q.16
    if (L.diffuse) add3(L.dif, mul_q16_small(s, min_u32(ndl16, 65536)));
    if constexpr (kHasSpecular) {
      if (!L.specular) continue;
      uint32_t t = 1u << 29;  // cos = 0 where h is undefined
      if (!kHasPhongSpecular || setup.blinn) {
        if (!positional && !(kHasLocalViewer && setup.local_viewer)) {
          if (L.h_valid) t = dist2(n, L.h);
        } else {
          // l and v are unit only within ~2^-14; h = normalize(l + v) amplifies that by
          // 1/|l + v|, so both are rescaled to unit length first (first order, in Q.28).
          const Vec3i28 lu = unit_q28(l), vu = unit_q28(v);
          Vec3u h{};
          if (normalize(lu.x + vu.x, lu.y + vu.y, lu.z + vu.z, &h)) t = dist2(n, h);
        }
      } else {
        // r = 2(n·l)n − l: ndl16·n_i ≤ (2^16 + 64)(2^15) < 2^31 (ndl16 ≤ 2^16 + 16 for
        // near-unit input; the clamp only keeps garbage input defined).
        const int32_t k = static_cast<int32_t>(min_u32(ndl16, 65600));
        const auto refl = [k](Q2_14 nc, Q2_14 lc) {
          return static_cast<int16_t>(((k * nc.raw() + (1 << 14)) >> 15) - lc.raw());
        };
        t = dist2(raw3u(refl(n.x, l.x), refl(n.y, l.y), refl(n.z, l.z)), v);
      }
      add3(L.spe, mul_q16_small(s, pow_t(setup.shiny, t)));
    }
  }
  const auto out = [](uint64_t a) { return Q16_16::from_raw(static_cast<int32_t>(a > 65536 ? 65536 : a)); };
  return {out(r), out(g), out(b)};
}

}  // namespace fixshade
