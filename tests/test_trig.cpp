// SPDX-License-Identifier: MIT
// fixshade/trig.hpp: sin and cos of every one of the 65536 binary angles in Q2.30, Q16.16,
// Q8.24 and Q2.14 against long double, with the bounds, the correctly rounded counts, the exact
// values and the symmetries the header states; and rotate()'s entries equal to them.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "fixshade/mat.hpp"
#include "fixshade/trig.hpp"

using fixshade::Angle;
using fixshade::Q16_16;
using fixshade::Q2_14;
using fixshade::Q2_30;
using fixshade::Q8_24;

static_assert(fixshade::sin(Angle{0}).raw() == 0 && fixshade::cos(Angle{0}).raw() == 65536);
static_assert(fixshade::sin<Q2_14>(Angle{16384}).raw() == 16384 && fixshade::cos<Q2_14>(Angle{16384}).raw() == 0);
static_assert(fixshade::sin<Q2_30>(Angle{49152}).raw() == -(1 << 30));

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

long double exact_sin(uint32_t units) {
  return std::sin(2 * kPi * static_cast<long double>(units) / 65536);
}
long double exact_cos(uint32_t units) {
  return std::cos(2 * kPi * static_cast<long double>(units) / 65536);
}

// Sweeps all 65536 angles in format Q: the largest error in LSBs of Q, and how many of the
// 131072 results are not the correctly rounded value.
template <typename Q>
struct Sweep {
  long double worst_lsb = 0;
  int not_nearest = 0;
  int above_one = 0;
};

template <typename Q>
Sweep<Q> sweep() {
  Sweep<Q> r;
  const long double scale = std::ldexp(1.0L, Q::frac_bits);
  for (uint32_t a = 0; a < 65536; ++a) {
    const fixshade::SinCosOf<Q> sc = fixshade::sincos<Q>(Angle{static_cast<uint16_t>(a)});
    const long double ex[2] = {exact_sin(a), exact_cos(a)};
    const int64_t got[2] = {sc.sin.raw(), sc.cos.raw()};
    for (int k = 0; k < 2; ++k) {
      const long double err = std::fabs(static_cast<long double>(got[k]) - ex[k] * scale);
      if (err > r.worst_lsb) r.worst_lsb = err;
      r.not_nearest += got[k] != static_cast<int64_t>(std::floor(ex[k] * scale + 0.5L));
      r.above_one += got[k] > Q::one_raw || got[k] < -int64_t{Q::one_raw};
    }
  }
  return r;
}

// The stated bound in LSBs of a format with F fraction bits: ½ + 2.04·2^(F−30) (Q2.30: 2.04).
long double bound_lsb(int frac_bits) {
  return (frac_bits == 30 ? 0.0L : 0.5L) + 2.04L * std::ldexp(1.0L, frac_bits - 30);
}

}  // namespace

TEST_CASE("trig: Q2.30 sin and cos of all 65536 angles within 2.04·2^-30") {
  const Sweep<Q2_30> s = sweep<Q2_30>();
  MESSAGE("Q2.30 max error " << static_cast<double>(s.worst_lsb)
                             << " LSB = " << static_cast<double>(std::ldexp(s.worst_lsb, -30)));
  CHECK(s.worst_lsb <= bound_lsb(30));
  CHECK(s.above_one == 0);
}

TEST_CASE("trig: Q16.16 within ½ LSB + 2.04·2^-30, correctly rounded at all but 20 of 131072") {
  const Sweep<Q16_16> s = sweep<Q16_16>();
  MESSAGE("Q16.16 max error " << static_cast<double>(s.worst_lsb) << " LSB, not the nearest value: " << s.not_nearest);
  CHECK(s.worst_lsb <= bound_lsb(16));
  CHECK(s.not_nearest <= 20);
  CHECK(s.above_one == 0);
}

TEST_CASE("trig: Q2.14 within ½ LSB + 2.04·2^-30, correctly rounded at all but 4 of 131072") {
  const Sweep<Q2_14> s = sweep<Q2_14>();
  MESSAGE("Q2.14 max error " << static_cast<double>(s.worst_lsb) << " LSB, not the nearest value: " << s.not_nearest);
  CHECK(s.worst_lsb <= bound_lsb(14));
  CHECK(s.not_nearest <= 4);
  CHECK(s.above_one == 0);
}

TEST_CASE("trig: any other format (Q8.24) within ½ LSB + 2.04·2^-30") {
  const Sweep<Q8_24> s = sweep<Q8_24>();
  MESSAGE("Q8.24 max error " << static_cast<double>(s.worst_lsb) << " LSB, not the nearest value: " << s.not_nearest);
  CHECK(s.worst_lsb <= bound_lsb(24));
  CHECK(s.above_one == 0);
}

TEST_CASE("trig: exact at multiples of 90°, and the symmetries the header states, for every angle") {
  for (uint32_t q = 0; q < 4; ++q) {
    const Angle a{static_cast<uint16_t>(q * 16384)};
    const int32_t s = q == 1 ? 1 : q == 3 ? -1 : 0, c = q == 0 ? 1 : q == 2 ? -1 : 0;
    CHECK(fixshade::sin<Q2_30>(a).raw() == s * (1 << 30));
    CHECK(fixshade::cos<Q2_30>(a).raw() == c * (1 << 30));
    CHECK(fixshade::sin<Q16_16>(a).raw() == s * 65536);
    CHECK(fixshade::cos<Q16_16>(a).raw() == c * 65536);
    CHECK(fixshade::sin<Q2_14>(a).raw() == s * 16384);
    CHECK(fixshade::cos<Q2_14>(a).raw() == c * 16384);
  }
  int bad = 0;
  for (uint32_t u = 0; u < 65536; ++u) {
    const Angle a{static_cast<uint16_t>(u)}, quarter{static_cast<uint16_t>((u + 16384) & 0xFFFF)},
        neg{static_cast<uint16_t>((65536 - u) & 0xFFFF)};
    // Every format: sin(a + 90°) = cos(a), cos(−a) = cos(a).
    bad += fixshade::sin<Q16_16>(quarter) != fixshade::cos<Q16_16>(a);
    bad += fixshade::sin<Q2_14>(quarter) != fixshade::cos<Q2_14>(a);
    bad += fixshade::cos<Q16_16>(neg) != fixshade::cos<Q16_16>(a);
    bad += fixshade::cos<Q2_14>(neg) != fixshade::cos<Q2_14>(a);
    // Q2.30: also cos(a + 90°) = −sin(a) and sin(−a) = −sin(a).
    bad += fixshade::cos<Q2_30>(quarter).raw() != -fixshade::sin<Q2_30>(a).raw();
    bad += fixshade::sin<Q2_30>(neg).raw() != -fixshade::sin<Q2_30>(a).raw();
    bad += fixshade::sin<Q2_30>(quarter) != fixshade::cos<Q2_30>(a);
  }
  CHECK(bad == 0);
}

TEST_CASE("trig: rotate()'s entries are sin<Q16_16> and cos<Q16_16> of its angle") {
  int bad = 0;
  for (uint32_t u = 0; u < 65536; u += 7) {
    const Angle a{static_cast<uint16_t>(u)};
    const fixshade::Mat4 m = fixshade::rotate(fixshade::Axis::kZ, a);
    bad += m.m[0][0] != fixshade::cos(a) || m.m[1][0] != fixshade::sin(a) || m.m[0][1] != -fixshade::sin(a);
  }
  CHECK(bad == 0);
}
