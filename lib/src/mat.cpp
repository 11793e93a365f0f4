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
}  // namespace

NormalMatrix normal_matrix(const Mat4& a) {
  // Cofactors of the 3×3 block, exact in 64 bits (Q32 values).
  int64_t c[3][3];
  auto e = [&](int r, int col) { return int64_t{a.m[r][col].raw()}; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
      c[i][j] = e(r0, c0) * e(r1, c1) - e(r0, c1) * e(r1, c0);
    }
  int64_t mx = 0;
  for (auto& row : c)
    for (int64_t v : row) mx = internal::abs64(v) > mx ? internal::abs64(v) : mx;
  NormalMatrix out{};
  if (mx == 0) return out;
  // Bring the cofactors below 2^28 so det = Σ_j a[0][j]·c[0][j] fits in int64 (|a| < 2^31).
  int s28 = 0;
  while ((mx >> s28) >= (int64_t{1} << 28)) ++s28;
  int64_t det = 0;
  for (int j = 0; j < 3; ++j) det += e(0, j) * (s28 > 0 ? shift_round_any(c[0][j], s28) : c[0][j]);
  if (det == 0) return out;  // singular (or too close to it to orient normals)
  // Scale so the largest magnitude lands in [2^15, 2^16]: entries in [0.5, 1] as Q16.16.
  int shift = 0;
  while ((mx >> shift) >= (int64_t{1} << 16)) ++shift;
  int left = 0;
  while ((mx << left) < (int64_t{1} << 15)) ++left;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int64_t v = shift > 0 ? shift_round_any(c[i][j], shift) : c[i][j] * (int64_t{1} << left);
      if (det < 0) v = -v;
      out.m[i][j] = Q16_16::from_raw(static_cast<int32_t>(v));
    }
  return out;
}

}  // namespace fixshade
