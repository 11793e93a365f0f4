// SPDX-License-Identifier: MIT
// The first-guess tables of rsqrt and recip (internal/math.hpp), defined once for the whole
// library; they are computed at compile time.
#include "fixshade/internal/math.hpp"

namespace fixshade::math_detail {

constexpr RsqrtTableB<8> kRsqrt = make_rsqrt_table_b<8>();
constexpr RecipTable kRecip = make_recip_table();

}  // namespace fixshade::math_detail
