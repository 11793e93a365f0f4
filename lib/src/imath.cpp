// SPDX-License-Identifier: MIT
// On Armv6-M, the one out-of-line copy of each internal/imath.hpp helper that header routes its
// run-time calls to (elsewhere they are inlined and this file is empty).
#include "fixshade/internal/imath.hpp"

namespace fixshade::internal {

#if FIXSHADE_COMPACT_CODE
uint32_t isqrt64_outline(uint64_t v) {
  return isqrt64_of(v);
}
int64_t div_round_outline(int64_t n, int64_t d) {
  return div_round_of(n, d);
}
FIXSHADE_V6M_COLD SinCos sincos_binary_outline(uint16_t angle) {
  return sincos_binary_of(angle);
}
int64_t mul64_setup_outline(int32_t a, int32_t b) {
  return mul64(a, b);
}
uint32_t recip62_outline(uint32_t u) {
  return recip62_of(u);
}
#endif

}  // namespace fixshade::internal
