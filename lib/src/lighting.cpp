// SPDX-License-Identifier: MIT
// Lighting: validation, the per-draw products and flags, and shade().
#include "fixshade/internal/lighting.hpp"

#include <new>  // placement new: constructs in the caller's memory, allocates nothing

#include "fixshade/internal/imath.hpp"
#include "fixshade/shadow.hpp"

namespace fixshade {

// internal/area.hpp's angle table: its one definition (constant-initialised, read-only).
const internal::area_detail::AtanTable internal::area_detail::kAtan = internal::area_detail::make_atan_table();
#if FIXSHADE_COMPACT_CODE
// internal/area.hpp's atan2_q30 on Armv6-M: its one out-of-line copy.
uint32_t internal::area_detail::atan2_q30_outline(uint64_t y, int64_t x) {
  return atan2_q30_of(y, x);
}
#endif

using internal::AreaGeometry;

namespace {

uint32_t u(Q16_16 v) {
  return static_cast<uint32_t>(v.raw());
}  // validated ≥ 0

// out[c] = m_c·l_c (saturated); true if some channel is non-zero. Out of line on Armv6-M:
// prepare_lighting forms four of these per light, once per draw.
FIXSHADE_V6M_OUTLINE bool products(const Rgb& m, const Rgb& l, uint32_t out[3]) {
  out[0] = mul_q16_sat(u(m.r), u(l.r));
  out[1] = mul_q16_sat(u(m.g), u(l.g));
  out[2] = mul_q16_sat(u(m.b), u(l.b));
  return (out[0] | out[1] | out[2]) != 0;
}

// base[c] += amb[c] saturated, and amb zeroed: an ambient product that is a constant of the draw.
[[gnu::noinline]] void fold_ambient(uint32_t base[3], uint32_t amb[3]) {
  for (int c = 0; c < 3; ++c) base[c] = add_sat_u32(base[c], amb[c]), amb[c] = 0;
}

constexpr bool kHasSpecular = compiled(feature::kSpecular);
constexpr bool kHasPhongSpecular = kHasSpecular && compiled(feature::kPhongSpecular);
constexpr bool kHasLocalViewer = kHasSpecular && compiled(feature::kLocalViewer);
constexpr bool kHasPositional = compiled(feature::kPointLight);
constexpr bool kHasSpot = kHasPositional && compiled(feature::kSpotLight);
constexpr bool kHasAttenuation = kHasPositional && compiled(feature::kAttenuation);
constexpr bool kHasArea = compiled(feature::kAreaLight);
constexpr bool kHasShadow = compiled(feature::kShadow);

bool is_area(LightType t) {
  return t == LightType::kRectangle || t == LightType::kDisc;
}

// Some |component| ≥ 2^bit.
bool any_reaches(int64_t x, int64_t y, int64_t z, int bit) {
  using math_detail::abs_u64;
  return ((abs_u64(x) | abs_u64(y) | abs_u64(z)) >> bit) != 0;
}

// |v|² and |v| of an int64 vector as Fl (raw units²; relative error ≤ 2^-28).
internal::Fl length_sq(int64_t x, int64_t y, int64_t z) {
  int sh = 0;
  while (any_reaches(x, y, z, 30)) x >>= 1, y >>= 1, z >>= 1, ++sh;
  return internal::fl_from_u64(static_cast<uint64_t>(x * x + y * y + z * z), 2 * sh);
}

// normalize64 (math.hpp), one out-of-line copy for the set-up and area-light code here.
[[gnu::noinline]] bool unit64(int64_t x, int64_t y, int64_t z, Vec3u* out) {
  return normalize64(x, y, z, out);
}

// The set-up's floating-point forms, one out-of-line copy each (shade() keeps its inline ones).
[[gnu::noinline]] internal::Fl fl_of(uint64_t v, int32_t e) {
  return internal::fl_from_u64(v, e);
}
// a / d for an integer d ≠ 0, as a·fl_recip(d).
[[gnu::noinline]] internal::Fl fl_over(internal::Fl a, uint64_t d) {
  return internal::fl_mul(a, internal::fl_recip(internal::fl_from_u64(d)));
}

// make_pow, one out-of-line copy for the spot and (PowN) specular exponents.
[[gnu::noinline]] PowN prepared_pow(uint32_t n) {
  return make_pow(n);
}
[[maybe_unused]] void prepare_specular_pow(uint32_t n, PowN* out) {  // unused where the shininess table is uniform
  *out = prepared_pow(n);
}
template <int N, bool Lerp>
void prepare_specular_pow(uint32_t n, UniformPow<N, Lerp>* out) {
  make_uniform_pow(n, out);
}

// A disc's stratum coefficients for every sample count k in 1 .. kMaxAreaSamples, row k at
// k(k − 1)/2: ring[i] = sqrt((i + ½)/k) and (c, s)[i] = (cos, sin)(2π(i + ½)/k), Q.14 (rounded),
// computed at compile time (make_area copies a row; 2·3·36 bytes instead of sincos code).
constexpr int kStrataRows = kMaxAreaSamples * (kMaxAreaSamples + 1) / 2;
struct DiscStrata {
  int16_t ring[kStrataRows], c[kStrataRows], s[kStrataRows];
};
constexpr DiscStrata make_disc_strata() {
  DiscStrata d{};
  for (uint32_t k = 1; k <= kMaxAreaSamples; ++k) {
    for (uint32_t i = 0; i < k; ++i) {
      const uint32_t o = k * (k - 1) / 2 + i;
      // sqrt((i + ½)/k) in Q.14 = sqrt((2i + 1)·2^27/k).
      d.ring[o] = static_cast<int16_t>(internal::isqrt64_round((uint64_t{2u * i + 1u} << 27) / uint64_t{k}));
      const internal::SinCos sc = internal::sincos_binary(static_cast<uint16_t>((65536u * (2u * i + 1u)) / (2u * k)));
      d.c[o] = static_cast<int16_t>(detail::shift_round(sc.cos_q30, 16));
      d.s[o] = static_cast<int16_t>(detail::shift_round(sc.sin_q30, 16));
    }
  }
  return d;
}
constexpr DiscStrata kDiscStrata = make_disc_strata();

// Sample coefficients and area of an area light (internal/area.hpp AreaGeometry); false if degenerate.
bool make_area(const Light& src, AreaGeometry* a) {
  using namespace internal;
  a->centre = src.position;
  a->disc = src.type == LightType::kDisc;
  a->exact = src.area_diffuse == AreaDiffuse::kExact;
  a->spec_sampled = src.area_specular == AreaSpecular::kSampled;
  a->k = src.area_samples;
  const int k = a->k;
  if (!a->disc) {
    a->u = src.edge_u;
    a->w = src.edge_v;
    const Vec3q& u = src.edge_u;
    const Vec3q& v = src.edge_v;
    const int32_t ur[3] = {u.x.raw(), u.y.raw(), u.z.raw()}, vr[3] = {v.x.raw(), v.y.raw(), v.z.raw()};
    int64_t uv[3];
    detail::cross_exact(ur, vr, uv);
    int64_t cx = uv[0], cy = uv[1], cz = uv[2];
    const Fl c2 = length_sq(cx, cy, cz);  // |u × v|² in raw⁴
    if (c2.m == 0) return false;
    // A = 4·|u × v| = 4·sqrt(c2): sqrt of the mantissa with an even exponent.
    uint64_t m = c2.m;
    int e = c2.e;
    if (e & 1) m <<= 1, e -= 1;
    a->area = fl_of(uint64_t{isqrt64(m << 30)}, e / 2 - 15 + 2);
    while (any_reaches(cx, cy, cz, 61)) cx >>= 1, cy >>= 1, cz >>= 1;
    if (!unit64(cx, cy, cz, &a->e)) return false;
    // û, ŵ and |u|, |w| (at least 1), for the two edges in turn.
    const Vec3q* const edge[2] = {&u, &v};
    Vec3u* const hat[2] = {&a->uhat, &a->what};
    int64_t len[2];
    for (int j = 0; j < 2; ++j) {
      VecLength l{};
      if (!normalize_len64(edge[j]->x.raw(), edge[j]->y.raw(), edge[j]->z.raw(), hat[j], &l)) return false;
      const auto d = static_cast<int64_t>(l.exp >= 0 ? uint64_t{l.mant} << l.exp : uint64_t{l.mant} >> -l.exp);
      len[j] = d > 0 ? d : 1;
    }
    a->ulen = len[0];
    a->wlen = len[1];
    for (int i = 0; i < k; ++i) {
      a->ca[i] = static_cast<int16_t>(div_round(int64_t{2 * i + 1 - k} * 16384, k));
      a->cb[i] = a->ca[i];
      a->ring[i] = 16384;
    }
  } else {
    a->e = src.spot_direction;
    // u = R·normalize(e × t) with t the axis least aligned with e; w = e × u (|w| = R).
    const int32_t e[3] = {a->e.x.raw(), a->e.y.raw(), a->e.z.raw()};
    const int32_t ax = e[0] < 0 ? -e[0] : e[0], ay = e[1] < 0 ? -e[1] : e[1], az = e[2] < 0 ? -e[2] : e[2];
    int32_t t[3] = {0, 0, 0};
    t[ax <= ay && ax <= az ? 0 : ay <= az ? 1 : 2] = 1;
    int64_t pe[3];
    detail::cross_exact(e, t, pe);
    Vec3u pu{};
    if (!unit64(pe[0], pe[1], pe[2], &pu)) return false;
    const int64_t r = src.radius.raw();
    a->ulen = a->wlen = r;
    a->uhat = pu;
    const int32_t pr[3] = {pu.x.raw(), pu.y.raw(), pu.z.raw()};
    int64_t w[3];  // e × u/|u|, Q.28, |w| = 1
    detail::cross_exact(e, pr, w);
    int32_t ur[3], wr[3];
    for (int c = 0; c < 3; ++c)
      ur[c] = static_cast<int32_t>((r * pr[c]) >> 14), wr[c] = static_cast<int32_t>((r * w[c]) >> 28);
    a->u = raw3(ur[0], ur[1], ur[2]);
    a->w = raw3(wr[0], wr[1], wr[2]);
    // A = π·R² (the disc; the exact form's polygon has the same area).
    a->area = fl_mul(fl_of(static_cast<uint64_t>(r * r), 0), fl_from_u64(kPiQ30, -30));
    const int o = k * (k - 1) / 2;  // the table's row for k
    for (int i = 0; i < k; ++i)
      a->ring[i] = kDiscStrata.ring[o + i], a->ca[i] = kDiscStrata.c[o + i], a->cb[i] = kDiscStrata.s[o + i];
  }
  a->area_n = fl_over(a->area, static_cast<uint64_t>(k * k));
  a->area_2pi = fl_mul(a->area, fl_recip(fl_from_u64(uint64_t{kPiQ30} * 2, -30)));
  return true;
}

}  // namespace

FIXSHADE_V6M_COLD Status prepare_lighting(const LightingParams& params, const Material& material, LightingSetup* out) {
  if (const Status s = validate(params); s != Status::kOk) return s;
  if (const Status s = validate(material); s != Status::kOk) return s;
  LightingSetup& st = *::new (static_cast<void*>(out)) LightingSetup{};  // reset in place
  st.blinn = params.specular == SpecularModel::kBlinnPhong;
  st.local_viewer = params.viewer == Viewer::kLocal;
  prepare_specular_pow(material.shininess, &st.shiny);

  uint32_t ag[3];
  products(material.ambient, params.global_ambient, ag);
  st.base[0] = u(material.emission.r), st.base[1] = u(material.emission.g), st.base[2] = u(material.emission.b);
  fold_ambient(st.base, ag);

  FeatureMask fx = 0;
  bool specular = false, positional = false, oriented = false;
  for (int i = 0; i < params.light_count; ++i) {
    const Light& src = params.lights[i];
    const bool area = kHasArea && is_area(src.type);
    if (area && src.area_state == nullptr) return Status::kBadArgument;
    PreparedLight L{};
    L.type = src.type;
    const bool ambient = products(material.ambient, src.ambient, L.amb);
    L.diffuse = products(material.diffuse, src.diffuse, L.dif);
    L.specular = products(material.specular, src.specular, L.spe);
    const bool lit = L.diffuse || L.specular;
    if (!ambient && !lit) continue;  // contributes exactly 0
    const bool shadowed = src.shadow != nullptr && lit;
    // Without its feature a light's shadow map is only recorded (prepare() refuses the draw naming
    // it) and an area light is skipped once its feature is, so none of the area or shadow set-up
    // below is linked without them.
    if (shadowed) fx |= feature::kShadow;
    if (!kHasArea && is_area(L.type)) {
      fx |= feature::kAreaLight;
      continue;
    }
    // An area light or a shadowed light: shade()'s second loop (extra[], the top of lights[]).
    const bool extra = area || (kHasShadow && shadowed);
    ExtraLight* X = nullptr;
    if (extra) {
      if (st.extra_count >= kMaxAreaLights) return Status::kTooManyLights;
      X = &st.extra[st.extra_count < kExtraSlots ? st.extra_count : 0];
      *X = ExtraLight{};
      X->shadow = shadowed ? src.shadow : nullptr;
    }
    if (area) {
      fx |= feature::kAreaLight;
      fold_ambient(st.base, L.amb);  // unattenuated ambient: a constant of the draw
      // The geometry goes into the caller's state: the setup only points at it.
      AreaGeometry& geo = src.area_state->geometry;
      if (kExtraSlots > 1 && !make_area(src, &geo)) return Status::kBadLight;
      X->area = &geo;
      // The lobe's solid angle 8π/(n + 4) for the representative-point estimate (only here: a
      // draw without area lights does not compute it).
      if (kExtraSlots > 1 && L.specular && st.lobe.m == 0)
        st.lobe = fl_over(internal::fl_from_u64(uint64_t{internal::kPiQ30} * 8, -30), uint64_t{material.shininess} + 4);
      positional = positional || lit;
    } else if (L.type == LightType::kDirectional) {
      fold_ambient(st.base, L.amb);  // att = spot = 1: the ambient product is a constant of the draw
      L.l = src.direction;
      // h = normalize(l/|l| + (0,0,1)) with l made exactly unit first (in Q.30): the Q2.14 l
      // is only unit within 2^-12, and h is ill-conditioned when l is near −v.
      const int32_t lx = src.direction.x.raw(), ly = src.direction.y.raw(), lz = src.direction.z.raw();
      // Each square ≤ 2^30, their sum < 2^32: exact in uint32.
      const uint32_t l2 =
          static_cast<uint32_t>(lx * lx) + static_cast<uint32_t>(ly * ly) + static_cast<uint32_t>(lz * lz);
      const auto r = static_cast<int64_t>(internal::isqrt64(uint64_t{l2} << 32));  // |l|·2^16
      const auto unit30 = [&](int64_t c) { return c * (int64_t{1} << 46) / r; };   // l̂·2^30
      // |l̂| ≤ 2^30 + 1 (r is |l|·2^16 rounded down, |l| ≥ 16380), so h's x and y fit int32 and
      // only z (≤ 2^31 + 1) may not. Then all three are halved (towards zero), which drops a bit
      // far below where normalize rounds magnitudes to 15 bits (17 bits down at least): the
      // rounded magnitudes, the signs of the non-zero ones and h are normalize64's, bit for bit,
      // by the 32-bit normalize.
      auto x = static_cast<int32_t>(unit30(lx)), y = static_cast<int32_t>(unit30(ly));
      const int64_t z = unit30(lz) + (int64_t{1} << 30);
      if constexpr (kCompactCode) {
        // Armv6-M: normalize64's one copy, the same h (above) in less flash (per draw).
        L.h_valid = normalize64(x, y, z, &L.h);
      } else {
        const bool wide = z > INT32_MAX;
        if (wide) x /= 2, y /= 2;
        L.h_valid = normalize(x, y, static_cast<int32_t>(wide ? z / 2 : z), &L.h);
      }
    } else {
      // The features are recorded in every build; without point_light (spot_light) the light's
      // (cone's) fields are not filled: prepare() refuses the draw naming the feature, and
      // nothing reads them.
      positional = true;
      fx |= feature::kPointLight;
      if constexpr (kHasPositional) {
        L.ambient = ambient;
        L.position = src.position;
        L.kc = u(src.kc), L.kl = u(src.kl), L.kq = u(src.kq);
        L.attenuated = !(L.kc == 65536 && L.kl == 0 && L.kq == 0);
        if (L.attenuated) fx |= feature::kAttenuation;
      } else if (!(src.kc.raw() == 65536 && src.kl.raw() == 0 && src.kq.raw() == 0)) {
        fx |= feature::kAttenuation;
      }
      if (L.type == LightType::kSpot) {
        fx |= feature::kSpotLight;
        if constexpr (kHasSpot) {
          L.spot = true;
          L.spot_dir = src.spot_direction;
          // −l·s ≥ cos_cutoff ⇔ |l + s|²/2 ≤ 1 − cos_cutoff (unit vectors), in Q3.29.
          L.spot_tcut = static_cast<uint32_t>(16384 - src.cos_cutoff.raw()) << 15;
          L.spot_pow = prepared_pow(src.spot_exponent);
        }
      }
    }
    oriented = oriented || lit;
    specular = specular || L.specular;
    if (extra) {
      positional = positional || lit;  // a shadow's visibility depends on the point
      extra_light(st, st.extra_count++) = L;
    } else {
      st.lights[st.count++] = L;
    }
  }
  if (specular) {
    fx |= feature::kSpecular;
    if (!st.blinn) fx |= feature::kPhongSpecular;
    if (st.local_viewer) fx |= feature::kLocalViewer;
  }
  st.needs_normal = oriented;
  st.needs_position = positional || (specular && st.local_viewer);
  st.features = fx;
  st.general = st.local_viewer || st.extra_count != 0;
  // Armv6-M: shade()'s fast form takes Blinn's model alone.
  if (kCompactCode && (kHasArea || kHasShadow) && kHasPhongSpecular && !st.blinn) st.general = true;
  return Status::kOk;
}

FeatureMask lighting_features(const LightingSetup& setup) {
  return setup.features;
}

namespace lighting_detail {

#if FIXSHADE_COMPACT_CODE
// mul_q16_wide's value, (col·k + 2^15) >> 16, in its 64-bit form (k > 2^16 here).
[[gnu::noinline]] void add3_acc_wide(uint64_t acc[3], const uint32_t col[3], uint32_t k) {
  for (int c = 0; c < 3; ++c) acc[c] += (uint64_t{col[c]} * k + 0x8000u) >> 16;
}
#endif

namespace {

using internal::Dir;
using internal::Fl;

// The disc's polygon: kDiscSides vertices at κ·(cos, sin)(2πk/N), Q.30, κ = sqrt(2π/(N·sin(2π/N)))
// so that the polygon's area is the disc's (κ = 1.0233 for N = 12).
struct DiscPolygon {
  int32_t c[kDiscSides], s[kDiscSides];
};
constexpr DiscPolygon make_disc_polygon() {
  DiscPolygon d{};
  constexpr int N = kDiscSides;
  const int64_t sin_step = internal::sincos_binary(static_cast<uint16_t>((65536 + N / 2) / N)).sin_q30;
  const int64_t k2 = (int64_t{2} * internal::kPiQ30 << 30) / (N * sin_step);  // κ² in Q.30
  const int64_t kappa = internal::isqrt64(static_cast<uint64_t>(k2) << 30);   // κ in Q.30
  for (int k = 0; k < N; ++k) {
    const internal::SinCos sc = internal::sincos_binary(static_cast<uint16_t>((65536 * k + N / 2) / N));
    d.c[k] = static_cast<int32_t>(detail::shift_round(kappa * sc.cos_q30, 30));
    d.s[k] = static_cast<int32_t>(detail::shift_round(kappa * sc.sin_q30, 30));
  }
  return d;
}
constexpr DiscPolygon kDiscPolygon = make_disc_polygon();

// The pow table's argument t = |n − h|²/2 (Blinn, h = normalize(l + v)) or |r − v|²/2 (Phong,
// r = 2(n·l)n − l), for n·l > 0 (ndl16 = n·l Q.16); 2^29 (cos = 0) where h is undefined.
// Always inlined into its two callers on every core but Armv6-M (lobe_t_outline): it runs per pixel
// and per area-light sample, where a call costs more than the body.
__attribute__((always_inline)) inline uint32_t lobe_t(const LightingSetup& setup, Vec3u n, Vec3u l, Vec3u v,
                                                      uint32_t ndl16) {
  uint32_t t = 1u << 29;
  if (!kHasPhongSpecular || setup.blinn) {
    // l and v are unit only within ~2^-14; h = normalize(l + v) amplifies that by
    // 1/|l + v|, so both are rescaled to unit length first (first order, in Q.28).
    const Vec3i28 lu = unit_q28(l), vu = unit_q28(v);
    Vec3u h{};
    if (normalize(lu.x + vu.x, lu.y + vu.y, lu.z + vu.z, &h)) t = dist2(n, h);
  } else {
    // ndl16·n_i ≤ (2^16 + 64)(2^15) < 2^31 (ndl16 ≤ 2^16 + 16 for near-unit input; the clamp
    // only keeps garbage input defined).
    const int32_t k = static_cast<int32_t>(min_u32(ndl16, 65600));
    const auto refl = [k](Q2_14 nc, Q2_14 lc) {
      return static_cast<int16_t>(((k * nc.raw() + (1 << 14)) >> 15) - lc.raw());
    };
    t = dist2(raw3u(refl(n.x, l.x), refl(n.y, l.y), refl(n.z, l.z)), v);
  }
  return t;
}

// Armv6-M: lobe_t's one out-of-line copy (the parts with the least flash), for lobe() and shade()'s
// fast form, which computes t itself only for a point light or Phong's model (the benchmark's
// directional Blinn lights read their precomputed h).
[[gnu::noinline, maybe_unused]] uint32_t lobe_t_outline(const LightingSetup& setup, Vec3u n, Vec3u l, Vec3u v,
                                                        uint32_t ndl16) {
  return lobe_t(setup, n, l, v, ndl16);
}

// pow_t's one out-of-line copy on Armv6-M (the parts with the least flash), for the spot factor
// and the general and area forms' specular lobes; shade()'s fast form keeps its specular pow_t
// inline (the benchmark's path), and other cores inline every call.
template <typename P>
[[gnu::noinline]] uint32_t pow_outline(const P& p, uint32_t t) {
  return pow_t(p, t);
}

// (n⊙h)^s (Blinn) or (r⊙v)^s (Phong) in Q.16, for n·l > 0.
FIXSHADE_V6M_OUTLINE uint32_t lobe(const LightingSetup& setup, Vec3u n, Vec3u l, Vec3u v, uint32_t ndl16) {
  if constexpr (kCompactCode) return pow_outline(setup.shiny, lobe_t_outline(setup, n, l, v, ndl16));
  return pow_t(setup.shiny, lobe_t(setup, n, l, v, ndl16));
}

uint32_t q16_of_q28(int32_t c) {
  return c <= 0 ? 0u : min_u32((static_cast<uint32_t>(c) + (1u << 11)) >> 12, 65536);
}

// r·e for a raw vector r and a Q2.14 unit vector e. Every caller's |r_c| is below 2^44 (the point
// to the centre, the reflected ray, offsets on the light's plane), so the sum is exact in int64.
// Armv6-M: one out-of-line copy (the parts with the least flash); it runs a few times per lit
// point, not per sample.
FIXSHADE_V6M_OUTLINE int64_t dot_e(const int64_t r[3], Vec3u e) {
  return r[0] * e.x.raw() + r[1] * e.y.raw() + r[2] * e.z.raw();
}

// out = base + ((cu·u + cw·w) >> frac) per component, u and w the light's half-edges or radius
// vectors (raw int32): a point of the light's plane relative to the shaded point, for coefficients
// cu, cw with frac fraction bits. Every caller's |cu|, |cw| ≤ 2^30.04 (the polygon's Q.30
// vertices; Q.14 samples and clamped offsets ≤ 2^14), so |cu·u_c + cw·w_c| < 2^62.1: exact.
// Armv6-M's one copy for the polygon's vertices and the representative point (the parts with the
// least flash; the samples keep their inline form); other cores inline their forms.
[[gnu::noinline, maybe_unused]] void on_plane(const int64_t base[3], const AreaGeometry& a, int64_t cu, int64_t cw,
                                              int frac, int64_t out[3]) {
  const int32_t u[3] = {a.u.x.raw(), a.u.y.raw(), a.u.z.raw()}, w[3] = {a.w.x.raw(), a.w.y.raw(), a.w.z.raw()};
  for (int c = 0; c < 3; ++c) out[c] = base[c] + internal::asr64(cu * u[c] + cw * w[c], frac);
}

// The representative point's specular factor S in Q.28 (light.hpp, lighting.hpp).
uint32_t representative_specular(const LightingSetup& setup, const AreaGeometry& a, const int64_t rel[3], Vec3u n,
                                 Vec3u v, Vec3u l_centre) {
  // r = 2(n·v)n − v, the reflected view direction (Q2.14), n·v signed in Q.16.
  const int32_t ndv = dot_q28(n, v);
  const int32_t kk = (ndv >= 0 ? (ndv + (1 << 11)) : (ndv - (1 << 11)) + 1) / 4096;
  const auto refl = [kk](Q2_14 nc, Q2_14 vc) { return int64_t{((kk * nc.raw() + (1 << 14)) >> 15) - vc.raw()}; };
  const int64_t rr[3] = {refl(n.x, v.x), refl(n.y, v.y), refl(n.z, v.z)};
  const int64_t re = dot_e(rr, a.e);      // r·e, Q.28
  const int64_t dist = -dot_e(rel, a.e);  // distance to the plane ·2^14 (raw), > 0
  int64_t off[3];                         // the ray's point on the plane − centre (raw)
  if (re < 0) {
    int64_t t = (dist << 14) / -re;  // raw units along r
    if (t > (int64_t{1} << 40)) t = int64_t{1} << 40;
    for (int c = 0; c < 3; ++c) off[c] = ((rr[c] * t) >> 14) - rel[c];
  } else {
    // The ray leaves the light's side: the light's edge in r's direction within the plane.
    for (int c = 0; c < 3; ++c) {
      const int64_t ec = c == 0 ? a.e.x.raw() : c == 1 ? a.e.y.raw() : a.e.z.raw();
      off[c] = (rr[c] * 16384 - ((re >> 14) * ec)) * 64;  // 2^18·(r − (r·e)e) scene units: far outside
    }
  }
  // Clamp to the light (u ⟂ w for a rectangle; the disc to its radius).
  int64_t pt[3];
  if (!a.disc) {
    int64_t su = dot_e(off, a.uhat) / a.ulen;  // Q.14
    int64_t sw = dot_e(off, a.what) / a.wlen;
    // To [−1, 1] in Q.14 (Armv6-M: one copy for both).
    const auto clamp_q14 = [](int64_t c) FIXSHADE_V6M_OUTLINE { return c < -16384 ? -16384 : (c > 16384 ? 16384 : c); };
    su = clamp_q14(su);
    sw = clamp_q14(sw);
    if constexpr (kCompactCode) {
      on_plane(rel, a, su, sw, 14, pt);
    } else {
      pt[0] = rel[0] + ((su * a.u.x.raw() + sw * a.w.x.raw()) >> 14);
      pt[1] = rel[1] + ((su * a.u.y.raw() + sw * a.w.y.raw()) >> 14);
      pt[2] = rel[2] + ((su * a.u.z.raw() + sw * a.w.z.raw()) >> 14);
    }
  } else {
    Vec3u od{};
    VecLength ol{};
    int64_t o[3] = {off[0], off[1], off[2]};
    if (normalize_len64(o[0], o[1], o[2], &od, &ol)) {
      const uint64_t olen = ol.exp >= 0 ? (ol.exp >= 31 ? (uint64_t{1} << 62) : uint64_t{ol.mant} << ol.exp)
                                        : (ol.exp <= -32 ? 0 : uint64_t{ol.mant} >> -ol.exp);
      if (olen > static_cast<uint64_t>(a.ulen)) {
        for (int c = 0; c < 3; ++c) {
          const int64_t dc = c == 0 ? od.x.raw() : c == 1 ? od.y.raw() : od.z.raw();
          o[c] = (dc * a.ulen) >> 14;
        }
      }
    }
    for (int c = 0; c < 3; ++c) pt[c] = rel[c] + o[c];
  }
  Vec3u l{};
  if (!unit64(pt[0], pt[1], pt[2], &l)) return 0;
  const uint32_t ndl16 = q16_of_q28(dot_q28(n, l));
  if (ndl16 == 0) return 0;
  const uint32_t lb = lobe(setup, n, l, v, ndl16);
  if (lb == 0) return 0;
  // Ω_light = A·cosθ_c/(d_c² + A/(2π)), Ω_eff = Ω_light·Ω_lobe/(Ω_light + Ω_lobe).
  const uint32_t cosc = q16_of_q28(-dot_q28(a.e, l_centre));
  if (cosc == 0) return 0;
  const Fl d2 = length_sq(rel[0], rel[1], rel[2]);
  const Fl den = internal::fl_add(d2, a.area_2pi);
  const Fl om = internal::fl_mul(internal::fl_mul(a.area, internal::fl_from_u64(cosc, -16)), internal::fl_recip(den));
  const Fl eff =
      internal::fl_mul(internal::fl_mul(om, setup.lobe), internal::fl_recip(internal::fl_add(om, setup.lobe)));
  const uint64_t sq = internal::fl_fixed(internal::fl_mul(eff, internal::fl_from_u64(lb, -16)), 28);
  const uint64_t cap = uint64_t{internal::kPiQ30} >> 1;  // 2π in Q.28
  return static_cast<uint32_t>(sq > cap ? cap : sq);
}

// area_terms' body (inlined into it: one copy, no second call per point).
[[gnu::always_inline]] inline AreaTerms area_terms_of(const LightingSetup& setup, const AreaGeometry& a, Vec3q p,
                                                      Vec3u n, Vec3u v, bool want_specular) {
  AreaTerms out;
  const int64_t rel[3] = {int64_t{a.centre.x.raw()} - p.x.raw(), int64_t{a.centre.y.raw()} - p.y.raw(),
                          int64_t{a.centre.z.raw()} - p.z.raw()};
  if (dot_e(rel, a.e) >= 0) return out;  // on the light's plane or behind it
  out.front = true;
  unit64(rel[0], rel[1], rel[2], &out.l_centre);
  const int64_t u[3] = {a.u.x.raw(), a.u.y.raw(), a.u.z.raw()}, w[3] = {a.w.x.raw(), a.w.y.raw(), a.w.z.raw()};
  const bool sample_spec = want_specular && a.spec_sampled;
  uint64_t gsum = 0, ssum = 0;  // Q.30
  if (a.exact) {
    Dir d[kDiscSides > 4 ? kDiscSides : 4];
    int m = 0;
    if constexpr (kCompactCode) {
      // One loop for both shapes: the rectangle's ±u ± w as Q.30 coefficients ±2^30, exactly.
      static constexpr int8_t kSu[4] = {1, 1, -1, -1}, kSw[4] = {1, -1, -1, 1};
      m = a.disc ? kDiscSides : 4;
      for (int k = 0; k < m; ++k) {
        const int64_t c = a.disc ? kDiscPolygon.c[kDiscSides - 1 - k] : int64_t{kSu[k]} * (int64_t{1} << 30);
        const int64_t s = a.disc ? kDiscPolygon.s[kDiscSides - 1 - k] : int64_t{kSw[k]} * (int64_t{1} << 30);
        int64_t r[3];
        on_plane(rel, a, c, s, 30, r);
        d[k] = internal::to_dir(r[0], r[1], r[2]);
      }
    } else if (!a.disc) {
      // Clockwise around e (u → −w → …): counter-clockwise seen from the lit side.
      static constexpr int kSu[4] = {1, 1, -1, -1}, kSw[4] = {1, -1, -1, 1};
      for (int k = 0; k < 4; ++k)
        d[m++] = internal::to_dir(rel[0] + kSu[k] * u[0] + kSw[k] * w[0], rel[1] + kSu[k] * u[1] + kSw[k] * w[1],
                                  rel[2] + kSu[k] * u[2] + kSw[k] * w[2]);
    } else {
      for (int k = kDiscSides - 1; k >= 0; --k) {
        const int64_t c = kDiscPolygon.c[k], s = kDiscPolygon.s[k];
        d[m++] = internal::to_dir(rel[0] + ((c * u[0] + s * w[0]) >> 30), rel[1] + ((c * u[1] + s * w[1]) >> 30),
                                  rel[2] + ((c * u[2] + s * w[2]) >> 30));
      }
    }
    gsum = internal::polygon_irradiance(d, m, n);
  }
  if (!a.exact || sample_spec) {
    const int k = a.k;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        int64_t cu, cw;  // Q.14
        if (!a.disc) {
          cu = a.ca[i], cw = a.ca[j];
        } else {
          cu = (int64_t{a.ring[i]} * a.ca[j]) >> 14, cw = (int64_t{a.ring[i]} * a.cb[j]) >> 14;
        }
        int64_t r[3];
        for (int c = 0; c < 3; ++c) r[c] = rel[c] + ((cu * u[c] + cw * w[c]) >> 14);
        Vec3u l{};
        VecLength len{};
        if (!normalize_len64(r[0], r[1], r[2], &l, &len)) continue;
        const uint32_t cl = q16_of_q28(-dot_q28(a.e, l));
        const uint32_t cs = q16_of_q28(dot_q28(n, l));
        if (cl == 0 || cs == 0) continue;
        // The floating forms run per sample: inline on most cores; Armv6-M calls their one copy each
        // (the parts with the least flash, where a sampled area light takes seconds per frame).
        const Fl wgt = internal::fl_mul(a.area_n, internal::fl_recip(internal::fl_from_u64(len.sq, len.sq_exp)));
        uint64_t wq = internal::fl_fixed(wgt, 30);
        if (wq > (uint64_t{1} << 40)) wq = uint64_t{1} << 40;
        const uint64_t wl = (wq * cl) >> 16;
        if (!a.exact) gsum += (wl * cs) >> 16;
        if (sample_spec) ssum += (wl * lobe(setup, n, l, v, cs)) >> 16;
      }
  }
  out.g = static_cast<uint32_t>(gsum > internal::kPiQ30 ? internal::kPiQ30 : gsum);
  if (want_specular) {
    if (sample_spec) {
      const uint64_t sq = ssum >> 2, cap = uint64_t{internal::kPiQ30} >> 1;
      out.s = static_cast<uint32_t>(sq > cap ? cap : sq);
    } else {
      out.s = representative_specular(setup, a, rel, n, v, out.l_centre);
    }
  }
  return out;
}

// (2k+1)² taps of the depth map on a grid of radius R (texels, Q16.16) around (tx, ty) (texels,
// Q16.16): counts the taps whose texel is below thr (a blocker) and stores the sum of their depths
// in *blocked_sum (if not null). Out of line: shadow_visibility_of runs it once or twice.
[[gnu::noinline]] int shadow_taps(const DepthView& depth, int64_t tx, int64_t ty, int k, int64_t radius16, int64_t thr,
                                  int64_t* blocked_sum) {
  const int64_t W = depth.width, H = depth.height;
  const int64_t step = k > 0 ? radius16 / k : 0;
  int blocked = 0;
  int64_t sum = 0;
  for (int j = -k; j <= k; ++j) {
    const int64_t sy = (ty + j * step) >> 16;
    if (sy < 0 || sy >= H) continue;
    const uint16_t* row = depth.row(static_cast<int32_t>(sy));
    for (int i = -k; i <= k; ++i) {
      const int64_t sx = (tx + i * step) >> 16;
      if (sx < 0 || sx >= W) continue;
      const int64_t t16 = int64_t{row[sx]} << 16;
      if (t16 < thr) {
        ++blocked;
        sum += row[sx];
      }
    }
  }
  if (blocked_sum != nullptr) *blocked_sum = sum;
  return blocked;
}

// shadow_visibility's body (inlined into it).
[[gnu::always_inline]] inline uint32_t shadow_visibility_of(const ShadowMap& m, Vec3q p, uint32_t ndl16) {
  const Vec4q q = transform_point(m.eye_to_light, p);
  const int64_t x = q.x.raw(), y = q.y.raw(), w = -int64_t{q.z.raw()};
  const int64_t near = m.near.raw(), fn = int64_t{m.far.raw()} - near;
  if (w < near || w > int64_t{m.far.raw()}) return 65536;  // outside the map's depth range: lit
  const int64_t W = m.depth.width, H = m.depth.height;
  const int64_t p00 = m.projection.m[0][0].raw(), p11 = m.projection.m[1][1].raw();
  int64_t xn, yn;  // NDC, Q16.16
  if (m.perspective) {
    xn = p00 * x / w, yn = p11 * y / w;
  } else {
    xn = ((p00 * x + 32768) >> 16) + m.projection.m[0][3].raw();
    yn = ((p11 * y + 32768) >> 16) + m.projection.m[1][3].raw();
  }
  const int64_t tx = ((xn + 65536) * W) >> 1, ty = ((65536 - yn) * H) >> 1;  // texels, Q16.16
  if (tx < 0 || ty < 0 || tx >= (W << 16) || ty >= (H << 16)) return 65536;  // outside the map: lit
  // Depths in Q.16 of the texels' units: d = 65535·(w − near)/(far − near).
  constexpr uint64_t kScale = uint64_t{65535} * 65536;
  const auto depth16 = [&](int64_t scene_raw) FIXSHADE_V6M_OUTLINE {
    return static_cast<int64_t>((static_cast<uint64_t>(scene_raw) * kScale) / static_cast<uint64_t>(fn));
  };
  // One texel's width (scene raw) at depth w', the larger of x and y.
  const int64_t px = p00 * W, py = p11 * H;  // Q16.16 · texels
  const int64_t pmin = px < py ? px : py;
  const auto texel = [&](int64_t at) FIXSHADE_V6M_OUTLINE {  // raw scene units
    const int64_t num = (m.perspective ? 2 * at : int64_t{2} << 16) << 16;
    return pmin > 0 ? num / pmin : int64_t{1} << 30;
  };
  // tanθ in Q.16, at most 16.
  const uint32_t c = ndl16 == 0 ? 1 : ndl16;
  const uint64_t s2 = (uint64_t{65536} * 65536) - uint64_t{c} * c;
  uint64_t tan16 = (uint64_t{internal::isqrt64(s2)} << 16) / c;
  if (tan16 > (uint64_t{16} << 16)) tan16 = uint64_t{16} << 16;
  const int64_t dr = depth16(w - near);
  const int64_t bias_c = depth16(m.bias_constant.raw());
  const int64_t tw = texel(w);
  const int64_t tau_d = depth16(tw);  // Q.16 depth units per texel
  const auto bias = [&](int64_t radius16) FIXSHADE_V6M_OUTLINE {
    const int64_t slope = (((int64_t{m.bias_slope.raw()} * tau_d) >> 16) * static_cast<int64_t>(tan16)) >> 16;
    return bias_c + ((slope * (65536 + radius16)) >> 16);
  };
  const auto taps = [&](int k, int64_t radius16, int64_t thr, int64_t* blocked_sum) {
    return shadow_taps(m.depth, tx, ty, k, radius16, thr, blocked_sum);
  };
  const int64_t rmax = int64_t{kMaxShadowRadius} << 16;
  // The filter: (2k + 1)² taps over radius16 (texels, Q16.16); PCSS chooses both below.
  int k = m.filter;
  int64_t radius16 = int64_t{k} << 16;
  if (m.light_size.raw() != 0) {
    // PCSS: the blocker search, then the penumbra's filter radius.
    k = k < 1 ? 1 : k;
    const int64_t L = m.light_size.raw();
    const int64_t tau_near = texel(near);
    // Armv6-M: one copy for both radii.
    const auto clampr = [&](int64_t r) FIXSHADE_V6M_OUTLINE {
      return r < (int64_t{k} << 16) ? (int64_t{k} << 16) : (r > rmax ? rmax : r);
    };
    const int64_t rs = clampr(
        static_cast<int64_t>((static_cast<uint64_t>(L) * static_cast<uint64_t>(w - near)) / static_cast<uint64_t>(w)) *
        65536 / (tau_near > 0 ? tau_near : 1));
    // Set by taps(), not zero-initialised here: GCC stores a zeroed int64 local through a VFP
    // register on the M4F, and the library has no floating-point instructions.
    int64_t sum;
    const int nb = taps(k, rs, dr - bias(rs), &sum);
    if (nb == 0) return 65536;
    // Mean blocker depth (texel units) → its distance w_b (raw).
    const int64_t wb = near + static_cast<int64_t>((static_cast<uint64_t>(sum) * static_cast<uint64_t>(fn)) /
                                                   (uint64_t{65535} * static_cast<uint64_t>(nb)));
    if (wb <= 0) return 0;
    const int64_t pen = static_cast<int64_t>((static_cast<uint64_t>(L) * static_cast<uint64_t>(w > wb ? w - wb : 0)) /
                                             static_cast<uint64_t>(wb));  // raw
    radius16 = clampr(pen * 32768 / (tw > 0 ? tw : 1));                   // half the penumbra, texels Q16.16
  }
  const int n = (2 * k + 1) * (2 * k + 1);
  const int blocked = taps(k, radius16, dr - bias(radius16), nullptr);
  return static_cast<uint32_t>((static_cast<uint32_t>(n - blocked) * 65536u + static_cast<uint32_t>(n) / 2) /
                               static_cast<uint32_t>(n));
}

}  // namespace

// Without their features nothing calls these (prepare_lighting keeps no area or shadowed light),
// and their bodies are not compiled: no flash, and no out-of-line copy of the normalisation they
// share with shade().
AreaTerms area_terms(const LightingSetup& setup, const AreaGeometry& a, Vec3q p, Vec3u n, Vec3u v, bool want_specular) {
  if constexpr (kHasArea)
    return area_terms_of(setup, a, p, n, v, want_specular);
  else
    return {};
}

uint32_t shadow_visibility(const ShadowMap& m, Vec3q p, uint32_t ndl16) {
  if constexpr (kHasShadow)
    return shadow_visibility_of(m, p, ndl16);
  else
    return 65536;
}

}  // namespace lighting_detail

namespace {

using lighting_detail::add3_acc;

// add3_acc out of line, for the general form's copy of light_terms and (Armv6-M) a positional light's
// ambient term.
[[gnu::noinline, maybe_unused]] void add3_acc_outline(uint64_t acc[3], const uint32_t col[3], uint32_t k) {
  add3_acc(acc, col, k);
}
template <bool kOutline>
[[gnu::always_inline]] inline void add3(uint64_t acc[3], const uint32_t col[3], uint32_t k) {
  if constexpr (kOutline)
    add3_acc_outline(acc, col, k);
  else
    add3_acc(acc, col, k);
}

// Armv6-M: the start of light_terms for a point or spot light, one copy for shade()'s fast and
// general forms (the parts with the least flash; a directional light, the benchmark's, does not
// call it): its direction *l from p (false if the light is at p), its attenuation times spot factor
// *s (Q16.16; 65536 on entry) and its ambient term added to acc. Other cores inline light_terms'
// own form of the same code.
[[gnu::noinline, maybe_unused]] bool positional_terms_outline(const PreparedLight& L, Vec3q p, Vec3u* l, uint32_t* s,
                                                              uint64_t acc[3]) {
  using namespace lighting_detail;
  const int64_t dx = int64_t{L.position.x.raw()} - p.x.raw();
  const int64_t dy = int64_t{L.position.y.raw()} - p.y.raw();
  const int64_t dz = int64_t{L.position.z.raw()} - p.z.raw();
  const bool need_len = kHasAttenuation && L.attenuated;
  VecLength len{};
  const bool l_valid = normalize_len64(dx, dy, dz, l, need_len ? &len : nullptr);
  if constexpr (kHasAttenuation) {
    if (need_len) *s = attenuation(L, l_valid ? &len : nullptr);
  }
  if constexpr (kHasSpot) {
    if (L.spot) {
      const uint32_t ts = l_valid ? sum2(*l, L.spot_dir) : (1u << 29);  // −l·s = 0 if l = 0
      uint32_t spot = 0;
      if (ts <= L.spot_tcut) spot = pow_outline(L.spot_pow, ts);
      *s = mul_q16_small(*s, spot);
    }
  }
  if (L.ambient) add3_acc_outline(acc, L.amb, *s);
  return l_valid;
}

// The terms of one point, spot or directional light at (p, n) seen from v, added to acc: the body
// of shade()'s loop. kGeneralCopy (the general form's one out-of-line copy): the light's diffuse
// and specular terms are multiplied by its shadow map's visibility (ambient is not) unless map is
// null, and the specular lobe of a point light or a local viewer is lobe()'s out-of-line copy.
// kDirectionalBlinn: the caller has sent every other light elsewhere (a directional light under
// Blinn's model with the infinite viewer only), so the positional and lobe code is left out.
template <bool kGeneralCopy, bool kDirectionalBlinn = false>
[[gnu::always_inline]] inline void light_terms(const LightingSetup& setup, const PreparedLight& L, Vec3q p, Vec3u n,
                                               Vec3u v, uint64_t acc[3], const ShadowMap* map) {
  using namespace lighting_detail;
  Vec3u l = L.l;
  bool l_valid = true;
  bool positional = false;
  uint32_t s = 65536;  // att·spot, Q16.16
  if constexpr (kHasPositional && !kDirectionalBlinn) {
    if (L.type != LightType::kDirectional) {
      positional = true;
      if constexpr (kCompactCode) {
        l_valid = positional_terms_outline(L, p, &l, &s, acc);
      } else {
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
            uint32_t spot = 0;
            if (ts <= L.spot_tcut) spot = pow_t(L.spot_pow, ts);
            s = mul_q16_small(s, spot);
          }
        }
        if (L.ambient) add3<kGeneralCopy>(acc, L.amb, s);
      }
    }
  }
  if (!L.diffuse && !L.specular) return;
  if (!l_valid) return;
  const int32_t ndl = dot_q28(n, l);
  if (ndl <= 0) return;                                                    // f_i = 0: no diffuse, no specular
  const uint32_t ndl16 = (static_cast<uint32_t>(ndl) + (1u << 11)) >> 12;  // Q.16
  if constexpr (kGeneralCopy && kHasShadow) {
    if (map != nullptr) {
      const uint32_t vis = lighting_detail::shadow_visibility(*map, p, min_u32(ndl16, 65536));
      if (vis == 0) return;
      s = mul_q16_small(s, vis);
    }
  }
  // Armv6-M: the directional Blinn light's two products are add3_acc's one out-of-line copy too.
  constexpr bool kOutline = kGeneralCopy || (kCompactCode && kDirectionalBlinn);
  if (L.diffuse) add3<kOutline>(acc, L.dif, mul_q16_small(s, min_u32(ndl16, 65536)));
  if constexpr (kHasSpecular) {
    if (!L.specular) return;
    uint32_t t;
    const bool h_precomputed = kDirectionalBlinn || ((!kHasPhongSpecular || setup.blinn) && !positional &&
                                                     !(kHasLocalViewer && setup.local_viewer));
    if constexpr (kGeneralCopy) {
      if (!h_precomputed) {
        add3<kGeneralCopy>(acc, L.spe, mul_q16_small(s, lobe(setup, n, l, v, ndl16)));
        return;
      }
    }
    if (h_precomputed)
      t = L.h_valid ? dist2(n, L.h) : 1u << 29;  // h precomputed (directional light, infinite viewer)
    else
      t = kCompactCode ? lobe_t_outline(setup, n, l, v, ndl16) : lobe_t(setup, n, l, v, ndl16);
    if constexpr (kCompactCode && kGeneralCopy)
      add3<kGeneralCopy>(acc, L.spe, mul_q16_small(s, pow_outline(setup.shiny, t)));
    else
      add3<kOutline>(acc, L.spe, mul_q16_small(s, pow_t(setup.shiny, t)));
  }
}

// With area lights or shadows compiled in, shade() has a fast form (infinite viewer, first loop
// only, its light_terms inline) and a general one out of line; the general one's lights,
// shadowed or not, all go through this one out-of-line copy of light_terms (map null:
// unshadowed).
constexpr bool kSplitShade = kHasArea || kHasShadow;

[[gnu::noinline, maybe_unused]] void light_terms_general(const LightingSetup& setup, const PreparedLight& L, Vec3q p,
                                                         Vec3u n, Vec3u v, uint64_t acc[3], const ShadowMap* map) {
  light_terms<true>(setup, L, p, n, v, acc, map);
}

// The second loop: area lights and shadowed lights (out of line: a draw without them only pays
// shade()'s test of extra_count).
[[gnu::noinline]] void shade_extra(const LightingSetup& setup, Vec3q p, Vec3u n, Vec3u v, uint64_t acc[3]) {
  for (int i = 0; i < setup.extra_count && i < kExtraSlots; ++i) {
    const ExtraLight& X = setup.extra[i];
    const PreparedLight& L = extra_light(setup, i);
    if (X.area != nullptr) {
      if constexpr (kHasArea) {
        if (!L.diffuse && !L.specular) continue;
        const lighting_detail::AreaTerms at =
            lighting_detail::area_terms(setup, *X.area, p, n, v, kHasSpecular && L.specular);
        if (!at.front || (at.g == 0 && at.s == 0)) continue;
        uint32_t vis = 65536;
        if constexpr (kHasShadow) {
          if (X.shadow != nullptr) {
            const int32_t c = lighting_detail::dot_q28(n, at.l_centre);
            const uint32_t c16 = c <= 0 ? 1u : (static_cast<uint32_t>(c) + (1u << 11)) >> 12;
            vis = lighting_detail::shadow_visibility(*X.shadow, p, min_u32(c16, 65536));
            if (vis == 0) continue;
          }
        }
        const uint64_t g = (uint64_t{at.g} * vis) >> 16;   // Q.30
        const uint64_t sp = (uint64_t{at.s} * vis) >> 16;  // Q.28
        for (int c = 0; c < 3; ++c) {
          if (L.diffuse) acc[c] += (uint64_t{L.dif[c]} * g + (uint64_t{1} << 29)) >> 30;
          if (L.specular) acc[c] += (uint64_t{L.spe[c]} * sp + (uint64_t{1} << 27)) >> 28;
        }
      }
    } else if constexpr (kHasShadow) {
      light_terms_general(setup, L, p, n, v, acc, X.shadow);
    }
  }
}

}  // namespace

namespace {

// shade() itself. kGeneral: with the local viewer's v and the second loop (area and shadowed
// lights); without, the infinite viewer's v = (0, 0, 1) and the first loop alone.
template <bool kGeneral>
[[gnu::always_inline]] inline Rgb shade_impl(const LightingSetup& setup, Vec3q p, Vec3u n) {
  using namespace lighting_detail;
  uint64_t acc[3] = {setup.base[0], setup.base[1], setup.base[2]};  // terms < 2^48 each: no overflow
  Vec3u v = raw3u(0, 0, 16384);
  if constexpr (kGeneral && kHasLocalViewer) {
    if (setup.local_viewer) {
      Vec3u pv{};
      if (normalize(p, &pv)) v = -pv;  // towards the eye; the eye itself keeps (0,0,1)
    }
  }
  const int count = setup.count;
  for (int i = 0; i < count; ++i) {
    const PreparedLight& L = setup.lights[i];
    if constexpr (kGeneral && kSplitShade) {
      light_terms_general(setup, L, p, n, v, acc, nullptr);
    } else if constexpr (kCompactCode && kSplitShade) {
      // Armv6-M (the parts with the least flash): the fast form keeps a directional light (the
      // benchmark's) inline, under Blinn's model (Phong's takes the general form: prepare_lighting
      // sets general), and sends point and spot lights to the general form's one copy, which
      // computes the same terms (no map: unshadowed; v is the infinite viewer's).
      if (!kHasPositional || L.type == LightType::kDirectional)
        light_terms<false, true>(setup, L, p, n, v, acc, nullptr);
      else
        light_terms_general(setup, L, p, n, v, acc, nullptr);
    } else {
      light_terms<false>(setup, L, p, n, v, acc, nullptr);
    }
  }
  if constexpr (kGeneral && (kHasArea || kHasShadow)) {
    if (setup.extra_count != 0) shade_extra(setup, p, n, v, acc);
  }
  const auto out = [](uint64_t a) { return Q16_16::from_raw(static_cast<int32_t>(a > 65536 ? 65536 : a)); };
  return {out(acc[0]), out(acc[1]), out(acc[2])};
}

[[gnu::noinline, maybe_unused]] Rgb shade_general(const LightingSetup& setup, Vec3q p, Vec3u n) {
  return shade_impl<true>(setup, p, n);
}

}  // namespace

// With area lights or shadows compiled in, one test of setup.general (a local viewer or a second
// loop) picks the general form out of line, so a draw without them pays what the library without
// them pays for its local-viewer test; without them compiled in, the general form is inline.
Rgb shade(const LightingSetup& setup, Vec3q p, Vec3u n) {
  if constexpr (kHasArea || kHasShadow) {
    if (setup.general) return shade_general(setup, p, n);
    return shade_impl<false>(setup, p, n);
  } else {
    return shade_impl<true>(setup, p, n);
  }
}

}  // namespace fixshade
