// SPDX-License-Identifier: MIT
// internal/imath.hpp: the 64-bit products without a 64-bit multiplier (umul32x32_split,
// mul64_split: the ARMv6-M forms) against the plain 64-bit products; dot3_q16_wrap (both forms)
// against the exact 128-bit sum; recip62 against its stated bound; cross2_small; and
// transform_point's int64 fast path against SumQ16.
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "fixshade/internal/imath.hpp"
#include "fixshade/mat.hpp"

using namespace fixshade::internal;

namespace {

// A random value of a random bit length in [0, bits]: every magnitude equally often.
uint64_t random_bits(std::mt19937_64& rng, int max_bits) {
  const int b = static_cast<int>(rng() % static_cast<uint64_t>(max_bits + 1));
  if (b == 0) return 0;
  const uint64_t v = rng();
  return b == 64 ? v : (v & ((uint64_t{1} << b) - 1)) | (uint64_t{1} << (b - 1));
}

// Values around every power of two and the ends of the range, both signs.
std::vector<int32_t> edge_values() {
  std::vector<int32_t> v = {0, INT32_MIN, INT32_MIN + 1, INT32_MAX, INT32_MAX - 1};
  for (int b = 0; b < 31; ++b)
    for (int64_t k = -2; k <= 2; ++k) {
      const int64_t x = (int64_t{1} << b) + k;
      if (x >= INT32_MIN && x <= INT32_MAX) v.push_back(static_cast<int32_t>(x)), v.push_back(static_cast<int32_t>(-x));
    }
  return v;
}

int32_t random_signed(std::mt19937_64& rng) {
  const int32_t v = static_cast<int32_t>(random_bits(rng, 31));
  return (rng() & 1) ? -v : v;
}

}  // namespace

static_assert(umul32x32_split(UINT32_MAX, UINT32_MAX) == uint64_t{UINT32_MAX} * UINT32_MAX);
static_assert(mul64_split(INT32_MIN, INT32_MIN) == int64_t{INT32_MIN} * INT32_MIN);
static_assert(mul64_split(INT32_MIN, INT32_MAX) == int64_t{INT32_MIN} * INT32_MAX);

TEST_CASE("imath: umul32x32_split and mul64_split equal the 64-bit products for edge × edge and 10^7 random pairs") {
  const std::vector<int32_t> e = edge_values();
  uint64_t bad = 0;
  for (int32_t a : e)
    for (int32_t b : e) {
      bad += mul64_split(a, b) != int64_t{a} * b;
      const uint32_t ua = static_cast<uint32_t>(a), ub = static_cast<uint32_t>(b);
      bad += umul32x32_split(ua, ub) != uint64_t{ua} * ub;
    }
  std::mt19937_64 rng(1);
  for (int i = 0; i < 10'000'000; ++i) {
    const int32_t a = random_signed(rng), b = static_cast<int32_t>(rng());
    bad += mul64_split(a, b) != int64_t{a} * b;
    bad += mul64(a, b) != int64_t{a} * b;
    const uint32_t ua = static_cast<uint32_t>(random_bits(rng, 32)), ub = static_cast<uint32_t>(rng());
    bad += umul32x32_split(ua, ub) != uint64_t{ua} * ub;
    bad += umul32x32(ua, ub) != uint64_t{ua} * ub;
  }
  CHECK(bad == 0);
}

TEST_CASE(
    "imath: dot3_q16_wrap (native and split) is round(Σ m·p / 2^16) + t modulo 2^32 for 10^6 random and edge rows") {
  __extension__ using i128 = __int128;
  std::mt19937_64 rng(2);
  const std::vector<int32_t> e = edge_values();
  auto pick = [&](int mode) {
    return mode == 0 ? e[rng() % e.size()] : mode == 1 ? static_cast<int32_t>(rng()) : random_signed(rng);
  };
  uint64_t bad = 0;
  for (int n = 0; n < 1'000'000; ++n) {
    const int mode = n % 3;
    const int32_t m[3] = {pick(mode), pick(mode), pick(mode)};
    const int32_t x = pick(mode), y = pick(mode), z = pick(mode), t = pick(mode);
    const i128 s = i128{m[0]} * x + i128{m[1]} * y + i128{m[2]} * z + 0x8000;
    const uint32_t want = static_cast<uint32_t>(static_cast<uint64_t>(s >> 16)) + static_cast<uint32_t>(t);
    bad += static_cast<uint32_t>(dot3_q16_wrap(m, x, y, z, t)) != want;
    bad += static_cast<uint32_t>(dot3_q16_wrap_split(m, x, y, z, t)) != want;
  }
  CHECK(bad == 0);
}

TEST_CASE("imath: recip62 is within 2 units of 2^62/u and below 2^31 for every 2^12-th u and 10^7 random u") {
  std::mt19937_64 rng(3);
  int64_t worst = 0;
  auto check = [&](uint32_t u) {
    const uint32_t y = recip62(u);
    REQUIRE(y <= 0x7FFFFFFFu);
    const int64_t exact = static_cast<int64_t>((uint64_t{1} << 62) / u);  // floor; the error bound is against it ± 1
    const int64_t err = static_cast<int64_t>(y) - exact;
    worst = std::max(worst, err < 0 ? -err : err);
  };
  for (uint64_t u = uint64_t{1} << 31; u < (uint64_t{1} << 32); u += 4096) check(static_cast<uint32_t>(u));
  check(0xFFFFFFFFu);
  for (int i = 0; i < 10'000'000; ++i) check(static_cast<uint32_t>(rng()) | 0x80000000u);
  MESSAGE("recip62 worst error: " << worst << " units");
  CHECK(worst <= 2);
}

TEST_CASE("mat: transform_point equals the SumQ16 sums for 10^6 random and extreme matrices and points") {
  std::mt19937_64 rng(6);
  const int32_t extremes[] = {INT32_MIN, INT32_MIN + 1, -(1 << 29) - 1, -(1 << 29), -(1 << 29) + 1, -65536,   -1, 0, 1,
                              0xFFFF,    0x8000,        (1 << 29) - 1,  1 << 29,    INT32_MAX - 1,  INT32_MAX};
  auto pick = [&](int mode) -> int32_t {
    if (mode == 0) return extremes[rng() % 15];
    if (mode == 1) return static_cast<int32_t>(rng());
    const int32_t v = static_cast<int32_t>(random_bits(rng, 30));  // across the 2^29 limit
    return (rng() & 1) ? -v : v;
  };
  uint64_t bad = 0;
  for (int n = 0; n < 1'000'000; ++n) {
    const int mode = n % 3;
    fixshade::Mat4 m{};
    for (auto& row : m.m)
      for (auto& e : row) e = fixshade::Q16_16::from_raw(pick(mode));
    const int32_t pv[3] = {pick(mode), pick(mode), pick(mode)};
    const fixshade::Vec3q p{fixshade::Q16_16::from_raw(pv[0]), fixshade::Q16_16::from_raw(pv[1]),
                            fixshade::Q16_16::from_raw(pv[2])};
    const fixshade::Vec4q got = fixshade::transform_point(m, p);
    const int32_t g[4] = {got.x.raw(), got.y.raw(), got.z.raw(), got.w.raw()};
    for (int i = 0; i < 4; ++i) {
      fixshade::detail::SumQ16 s;
      for (int k = 0; k < 3; ++k) s.add(int64_t{m.m[i][k].raw()} * pv[k]);
      s.hi += m.m[i][3].raw();
      bad += g[i] != fixshade::Q16_16::clamp_rep(s.rounded());
    }
  }
  CHECK(bad == 0);
}

TEST_CASE("imath: cross2_small equals a·b − c·d in int64 for 10^7 random and edge quadruples around ±2^15") {
  std::mt19937_64 rng(7);
  const int32_t edges[] = {INT32_MIN, -(1 << 17), -(1 << 15) - 1, -(1 << 15), -(1 << 15) + 1, -1,
                           0,         1,          (1 << 15) - 1,  1 << 15,    (1 << 17),      INT32_MAX};
  auto pick = [&]() -> int32_t {
    switch (rng() % 3) {
      case 0:
        return edges[rng() % 12];
      case 1:
        return static_cast<int32_t>(rng());
      default: {
        const int32_t v = static_cast<int32_t>(random_bits(rng, 17));
        return (rng() & 1) ? -v : v;
      }
    }
  };
  uint64_t bad = 0;
  for (int i = 0; i < 10'000'000; ++i) {
    const int32_t a = pick(), b = pick(), c = pick(), d = pick();
    bad += cross2_small(a, b, c, d) != int64_t{a} * b - int64_t{c} * d;
    bad += cross2(a, b, c, d) != int64_t{a} * b - int64_t{c} * d;
  }
  for (int32_t a : edges)
    for (int32_t b : edges)
      for (int32_t c : edges)
        for (int32_t d : edges) bad += cross2_small(a, b, c, d) != int64_t{a} * b - int64_t{c} * d;
  CHECK(bad == 0);
}
