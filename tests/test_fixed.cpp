// SPDX-License-Identifier: MIT
// fixed.hpp: conversions, saturation, wrapping and multiplication rounding.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "fixshade/fixed.hpp"
#include "fixshade/vec.hpp"

using namespace fixshade;

namespace {
// floor(v / 2^s + ½) in exact integer arithmetic (the rounding fixed.hpp promises).
int64_t round_half_up(int64_t v, int s) {
  const int64_t d = int64_t{1} << s;
  int64_t q = v / d, r = v % d;
  if (r < 0) r += d, q -= 1;  // floor division
  return 2 * r >= d ? q + 1 : q;
}
}  // namespace

TEST_CASE("fixed: convert Q2.14 → Q16.16 is exact for every one of the 65,536 values") {
  for (int32_t r = -32768; r <= 32767; ++r) {
    const Q2_14 a = Q2_14::from_raw(static_cast<int16_t>(r));
    REQUIRE(convert<Q16_16>(a).raw() == r * 4);
  }
}

TEST_CASE("fixed: saturate Q16.16 → Q2.14 rounds half up and clamps, swept over 2^20 inputs") {
  for (int64_t r = -(int64_t{1} << 19); r < (int64_t{1} << 19); ++r) {
    const auto v = static_cast<int32_t>(r * 131 + 7);  // spans about ±2^26 (±1024.0)
    const int64_t want = std::clamp<int64_t>(round_half_up(v, 2), -32768, 32767);
    REQUIRE(saturate<Q2_14>(Q16_16::from_raw(v)).raw() == want);
  }
}

TEST_CASE("fixed: wrap keeps the low bits after rounding half up") {
  for (int32_t r = -200000; r <= 200000; r += 7) {
    const int64_t rounded = round_half_up(r, 2);
    const auto want = static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint64_t>(rounded) & 0xFFFF));
    REQUIRE(wrap<Q2_14>(Q16_16::from_raw(r)).raw() == want);
  }
}

TEST_CASE("fixed: mul of every Q2.14 value by fixed factors rounds half up to ½ LSB") {
  const int16_t factors[] = {-32768, -16384, -12345, -1, 0, 1, 3, 8191, 16384, 32767};
  for (int16_t f : factors)
    for (int32_t r = -32768; r <= 32767; ++r) {
      const int64_t p = int64_t{r} * f;  // Q4.28
      const int64_t want = std::clamp<int64_t>(round_half_up(p, 14), -32768, 32767);
      REQUIRE(mul<Q2_14>(Q2_14::from_raw(static_cast<int16_t>(r)), Q2_14::from_raw(f)).raw() == want);
    }
}

TEST_CASE("fixed: mul into Q16.16 saturates instead of wrapping") {
  const Q16_16 big = Q16_16::from_int(30000);
  CHECK(mul<Q16_16>(big, big) == Q16_16::max());
  CHECK(mul<Q16_16>(big, -big) == Q16_16::min());
  CHECK(mul<Q16_16>(Q16_16::from_ratio(3, 2), Q16_16::from_ratio(-1, 4)) == Q16_16::from_ratio(-3, 8));
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200000; ++i) {
    const auto a = static_cast<int32_t>(rng()), b = static_cast<int32_t>(rng() >> 40);  // b: 24 bits
    const int64_t want = std::clamp<int64_t>(round_half_up(int64_t{a} * b, 16), INT32_MIN, INT32_MAX);
    REQUIRE(mul<Q16_16>(Q16_16::from_raw(a), Q16_16::from_raw(b)).raw() == want);
  }
}

TEST_CASE("fixed: + and − wrap, add_sat and sub_sat clamp") {
  CHECK((Q16_16::max() + Q16_16::from_raw(1)) == Q16_16::min());
  CHECK((Q16_16::min() - Q16_16::from_raw(1)) == Q16_16::max());
  CHECK(add_sat(Q16_16::max(), Q16_16::from_raw(1)) == Q16_16::max());
  CHECK(sub_sat(Q16_16::min(), Q16_16::from_raw(1)) == Q16_16::min());
  CHECK((Q2_14::from_raw(32767) + Q2_14::from_raw(1)).raw() == -32768);
  CHECK(add_sat(Q2_14::from_raw(32000), Q2_14::from_raw(1000)).raw() == 32767);
  CHECK(-Q2_14::from_raw(-32768) == Q2_14::from_raw(-32768));  // the one value without a negation
}

TEST_CASE("fixed: from_ratio rounds to nearest with ties away from zero, and 1.0 is exact") {
  CHECK(Q16_16::from_ratio(1, 3).raw() == 21845);
  CHECK(Q16_16::from_ratio(2, 3).raw() == 43691);
  CHECK(Q16_16::from_ratio(-1, 3).raw() == -21845);
  CHECK(Q16_16::from_ratio(1, 131072).raw() == 1);  // ½ LSB → away from zero
  CHECK(Q16_16::from_ratio(-1, 131072).raw() == -1);
  CHECK(Q16_16::from_ratio(1, 1) == Q16_16::one());
  CHECK(Q2_14::one().raw() == 16384);
  CHECK(Q2_14::from_ratio(3, 1) == Q2_14::max());  // saturated
  CHECK(UQ0_16::one().raw() == 65535);             // 1.0 not representable: the largest value
  CHECK_FALSE(UQ0_16::one_exact);
}

TEST_CASE("fixed: convert Q8.24 → Q16.16 rounds half up, also at the top of the range") {
  static_assert(!detail::lossless_range<Q8_24, Q16_16>(), "range check");
  static_assert(detail::lossless_range<Q16_16, Q2_14>(), "range check");
  CHECK(convert<Q16_16>(Q8_24::from_raw(INT32_MAX)).raw() == 8388608);  // 127.99999994 → 128.0
  CHECK(convert<Q16_16>(Q8_24::from_raw(128)).raw() == 1);              // ½ LSB rounds up
  CHECK(convert<Q16_16>(Q8_24::from_raw(-128)).raw() == 0);             // −½ LSB rounds up to 0
  CHECK(convert<Q16_16>(Q8_24::from_raw(-129)).raw() == -1);
}

TEST_CASE("vec: dot and cross are exact in 64 bits, then rounded once") {
  const Vec3u a = raw3u(16384, -8192, 4096), b = raw3u(-3, 16384, 7);
  const int64_t d = int64_t{16384} * -3 + int64_t{-8192} * 16384 + int64_t{4096} * 7;
  CHECK(dot<Q16_16>(a, b).raw() == round_half_up(d, 12));
  const Vec3<Q16_16> c = cross<Q16_16>(a, b);
  CHECK(c.x.raw() == round_half_up(int64_t{-8192} * 7 - int64_t{4096} * 16384, 12));
  CHECK(c.y.raw() == round_half_up(int64_t{4096} * -3 - int64_t{16384} * 7, 12));
  CHECK(c.z.raw() == round_half_up(int64_t{16384} * 16384 - int64_t{-8192} * -3, 12));
}
