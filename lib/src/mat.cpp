// SPDX-License-Identifier: MIT
#include "fixshade/mat.hpp"

#include "fixshade/internal/imath.hpp"

namespace fixshade {
namespace {
// shift_round for any int64: floor(v/2^s + ½) as (v >> s) + bit s−1, so the rounding add
// cannot overflow (a cofactor reaches 2^63 − 2^31). s ≥ 1.
constexpr int64_t shift_round_any(int64_t v, int s) {
  return (v >> s) + ((v >> (s - 1)) & 1);
}
// v·2^-s: rounded half up (shift_round_any) for s > 0, exact for s ≤ 0 (|v|·2^-s < 2^63).
FIXSHADE_V6M_OUTLINE constexpr int64_t scale_pow2(int64_t v, int s) {
  return s > 0 ? shift_round_any(v, s) : v * (int64_t{1} << -s);
}
// Σ_k row[k]·col[k] over four Q16.16 pairs: the exact sum (SumQ16), rounded half up by 2^16
// and saturated to Q16.16. Armv6-M: one out-of-line copy for the matrix product and
// transform_point (the parts with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE Q16_16 dot4(const Q16_16 row[4], const Q16_16 col[4]) {
  detail::SumQ16 s;
  for (int k = 0; k < 4; ++k) s.add(int64_t{row[k].raw()} * col[k].raw());
  return Q16_16::from_raw(Q16_16::clamp_rep(s.rounded()));
}
}  // namespace

void detail::cross_exact(const int32_t a[3], const int32_t b[3], int64_t out[3]) {
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1, k = 3 - i - j;  // (i + 1) mod 3, (i + 2) mod 3
    out[i] = int64_t{a[j]} * b[k] - int64_t{a[k]} * b[j];
  }
}

FIXSHADE_V6M_COLD Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if constexpr (kCompactCode) {
        const Q16_16 col[4] = {b.m[0][j], b.m[1][j], b.m[2][j], b.m[3][j]};
        r.m[i][j] = dot4(a.m[i], col);
        continue;
      }
      detail::SumQ16 s;
      for (int k = 0; k < 4; ++k) s.add(int64_t{a.m[i][k].raw()} * b.m[k][j].raw());
      r.m[i][j] = Q16_16::from_raw(Q16_16::clamp_rep(s.rounded()));
    }
  return r;
}

Vec4q transform_point(const Mat4& a, Vec3q p) {
  Q16_16 out[4];
  if constexpr (kCompactCode) {
    // Armv6-M (the parts with the least flash; transform_point is off the benchmark's path):
    // only the general form below, as dot4 with p extended by w = 1 — the translation's product
    // a[i][3]·2^16 adds exactly a[i][3] to the high part and nothing to the low one.
    const Q16_16 v[4] = {p.x, p.y, p.z, Q16_16::one()};
    for (int i = 0; i < 4; ++i) out[i] = dot4(a.m[i], v);
    return {out[0], out[1], out[2], out[3]};
  }
  for (int i = 0; i < 4; ++i) {
    // Entries below 2^29 in magnitude (|value| < 8192, as in every usual MVP): each product
    // is below 2^60, so the exact sum (< 3·2^60 + 2^47) fits int64 and the same rounding
    // floor((Σ + 2^15)/2^16) needs no SumQ16 split — much cheaper without 64-bit hardware.
    // A build optimised for size (GCC's -Os defines __OPTIMIZE_SIZE__) keeps only the general
    // form, whose result is the same.
    auto small = [](int32_t e) { return static_cast<uint32_t>(e) + (1u << 29) < (1u << 30); };
    if (!kOptimizeSize && small(a.m[i][0].raw()) && small(a.m[i][1].raw()) && small(a.m[i][2].raw())) {
      const int64_t sum = int64_t{a.m[i][0].raw()} * p.x.raw() + int64_t{a.m[i][1].raw()} * p.y.raw() +
                          int64_t{a.m[i][2].raw()} * p.z.raw() + int64_t{a.m[i][3].raw()} * 65536 + 0x8000;
      out[i] = Q16_16::from_raw(Q16_16::clamp_rep(sum >> 16));
      continue;
    }
    detail::SumQ16 s;
    s.add(int64_t{a.m[i][0].raw()} * p.x.raw());
    s.add(int64_t{a.m[i][1].raw()} * p.y.raw());
    s.add(int64_t{a.m[i][2].raw()} * p.z.raw());
    s.hi += a.m[i][3].raw();  // the translation, exactly ·2^16
    out[i] = Q16_16::from_raw(Q16_16::clamp_rep(s.rounded()));
  }
  return {out[0], out[1], out[2], out[3]};
}

FIXSHADE_V6M_COLD NormalMatrix normal_matrix(const Mat4& a) {
  // Cofactors of the 3×3 block, exact in 64 bits (Q32 values).
  int64_t c[3][3];
  auto e = [&](int r, int col) { return int64_t{a.m[r][col].raw()}; };
  static constexpr uint8_t kNext[4] = {1, 2, 0, 1};  // (k + 1) mod 3 for k < 4
  // mags: the or of the magnitudes, which has the highest set bit of the largest.
  uint64_t mags = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = kNext[i], r1 = kNext[i + 1], c0 = kNext[j], c1 = kNext[j + 1];
      c[i][j] = e(r0, c0) * e(r1, c1) - e(r0, c1) * e(r1, c0);
      mags |= static_cast<uint64_t>(internal::abs64(c[i][j]));
    }
  NormalMatrix out{};
  if (mags == 0) return out;
  const int bits = 64 - math_detail::clz64(mags);  // largest magnitude in [2^(bits−1), 2^bits)
  // Bring the cofactors below 2^28 so det = Σ_j a[0][j]·c[0][j] fits in int64 (|a| < 2^31).
  const int s28 = bits > 28 ? bits - 28 : 0;
  int64_t det = 0;
  for (int j = 0; j < 3; ++j) det += e(0, j) * scale_pow2(c[0][j], s28);
  if (det == 0) return out;  // singular (or too close to it to orient normals)
  // Scale so the largest magnitude lands in [2^15, 2^16]: entries in [0.5, 1] as Q16.16.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int64_t v = scale_pow2(c[i][j], bits - 16);
      if (det < 0) v = -v;
      out.m[i][j] = Q16_16::from_raw(static_cast<int32_t>(v));
    }
  return out;
}

}  // namespace fixshade
