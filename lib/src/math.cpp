// SPDX-License-Identifier: MIT
// The first-guess tables of rsqrt and recip (internal/math.hpp), defined once for the whole
// library; they are computed at compile time. On Armv6-M, also the one out-of-line copy of each
// normalisation that header routes its run-time calls to.
#include "fixshade/internal/math.hpp"

namespace fixshade::math_detail {

constexpr RsqrtTableB<8> kRsqrt = make_rsqrt_table_b<8>();
constexpr RecipTable kRecip = make_recip_table();

#if FIXSHADE_COMPACT_CODE
// Flattened: unit_from_mags inlined here, as in every per-pixel copy of normalize; normalize_len64
// shares its out-of-line copy.
[[gnu::flatten]] bool normalize_outline(int32_t x, int32_t y, int32_t z, Vec3u* out) {
  return normalize_of(x, y, z, out);
}
bool normalize_len64_outline(int64_t x, int64_t y, int64_t z, Vec3u* out, VecLength* len) {
  return normalize_len64_of(x, y, z, out, len);
}
#endif

}  // namespace fixshade::math_detail
