// SPDX-License-Identifier: MIT
// internal/imath.hpp: the exact division by reciprocal (umul32x32, make_recip32, udiv_floor,
// RecipDivisor) against plain 64-bit division and div_round, bit for bit; umul32x32_split (the ARMv6-M
// product) against the plain 64-bit product; transform_point's int64 fast path against SumQ16.
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "fixshade/internal/imath.hpp"
#include "fixshade/mat.hpp"

using namespace fixshade::internal;

namespace {

// Divisors: 1..4096, every power of two and its neighbours ±3, the top of the range.
std::vector<uint32_t> edge_divisors() {
  std::vector<uint32_t> v;
  for (uint32_t i = 1; i <= 4096; ++i) v.push_back(i);
  for (int b = 0; b < 32; ++b) {
    for (int64_t k = -3; k <= 3; ++k) {
      const int64_t x = (int64_t{1} << b) + k;
      if (x >= 1 && x <= UINT32_MAX) v.push_back(static_cast<uint32_t>(x));
    }
  }
  for (uint32_t k = 0; k < 8; ++k) v.push_back(UINT32_MAX - k);
  return v;
}

// A random value of a random bit length in [0, bits]: every magnitude equally often.
uint64_t random_bits(std::mt19937_64& rng, int max_bits) {
  const int b = static_cast<int>(rng() % static_cast<uint64_t>(max_bits + 1));
  if (b == 0) return 0;
  const uint64_t v = rng();
  return b == 64 ? v : (v & ((uint64_t{1} << b) - 1)) | (uint64_t{1} << (b - 1));
}

// Numerators around the interesting points of divisor d: multiples, ties (k·d + d/2) and
// their neighbours, the last input of the 32-bit-quotient fast path and the first beyond it.
std::vector<uint64_t> edge_numerators(uint32_t d) {
  std::vector<uint64_t> m = {0, 1, 2, UINT64_MAX, UINT64_MAX - 1, uint64_t{1} << 63, (uint64_t{1} << 63) - 1};
  const uint64_t ks[] = {0,
                         1,
                         2,
                         3,
                         1000,
                         uint64_t{1} << 31,
                         (uint64_t{1} << 32) - 2,
                         (uint64_t{1} << 32) - 1,
                         uint64_t{1} << 32,
                         (uint64_t{1} << 32) + 1};
  for (uint64_t k : ks) {
    if (k > UINT64_MAX / d - 1) continue;
    const uint64_t base = k * d;
    for (uint64_t off : {uint64_t{0}, uint64_t{d / 2}, uint64_t{d - 1u}}) {
      for (int64_t e = -2; e <= 2; ++e) m.push_back(base + off + static_cast<uint64_t>(e));
    }
  }
  return m;
}

bool recip_exact(uint32_t d) {
  const Recip32 r = make_recip32(d);
  if ((r.dn >> 31) != 1 || (uint64_t{r.dn} >> r.s) != d) return false;
  // V = 2^32 + v satisfies V·dn ≤ 2^64 − 1 < (V + 1)·dn.
  __extension__ using u128 = unsigned __int128;
  const u128 big_v = (u128{1} << 32) + r.v;
  const u128 top = (u128{1} << 64) - 1;
  return big_v * r.dn <= top && (big_v + 1) * r.dn > top;
}

}  // namespace

static_assert(umul32x32_split(UINT32_MAX, UINT32_MAX) == uint64_t{UINT32_MAX} * UINT32_MAX);
static_assert(udiv_floor(UINT64_MAX, make_recip32(3)) == UINT64_MAX / 3);
static_assert(make_recip32(1).v == UINT32_MAX && make_recip32(0xFFFFFFFFu).v == 1);
static_assert(RecipDivisor(-7).div_round(-10) == 1 && RecipDivisor(7).div_round(-11) == -2);
static_assert(Divisor(-7).div_round(-10) == 1 && Divisor(7).div_round(-11) == -2);

TEST_CASE("imath: umul32x32_split equals the 64-bit product for edge × edge and 10^7 random pairs") {
  const std::vector<uint32_t> e = edge_divisors();
  std::vector<uint32_t> few;
  for (size_t i = 0; i < e.size(); i += 7) few.push_back(e[i]);
  few.push_back(0);
  uint64_t bad = 0;
  for (uint32_t a : few)
    for (uint32_t b : few) bad += umul32x32_split(a, b) != uint64_t{a} * b;
  std::mt19937_64 rng(1);
  for (int i = 0; i < 10'000'000; ++i) {
    const uint32_t a = static_cast<uint32_t>(random_bits(rng, 32)), b = static_cast<uint32_t>(rng());
    bad += umul32x32_split(a, b) != uint64_t{a} * b;
    bad += umul32x32(a, b) != uint64_t{a} * b;
  }
  CHECK(bad == 0);
}

TEST_CASE("imath: make_recip32 is floor((2^64 − 1)/dn) − 2^32 for every d < 2^21, the edges and 10^6 random d") {
  uint64_t bad = 0;
  for (uint32_t d = 1; d < (1u << 21); ++d) bad += !recip_exact(d);
  for (uint32_t d : edge_divisors()) bad += !recip_exact(d);
  std::mt19937_64 rng(2);
  for (int i = 0; i < 1'000'000; ++i) bad += !recip_exact(static_cast<uint32_t>(random_bits(rng, 32)) | 1u);
  CHECK(bad == 0);
}

TEST_CASE("imath: recip_v is exact for 10^7 random normalised divisors and the ends of the range") {
  uint64_t bad = 0;
  auto check = [&bad](uint32_t dn) {
    const uint32_t ref = static_cast<uint32_t>(((uint64_t{~dn} << 32) | 0xFFFFFFFFu) / dn);
    bad += recip_v(dn) != ref;
  };
  for (uint32_t k = 0; k < 65536; ++k) {
    check(0x80000000u + k);
    check(0xFFFFFFFFu - k);
    check(0xC0000000u + k);
  }
  std::mt19937_64 rng(5);
  for (int i = 0; i < 10'000'000; ++i) check(static_cast<uint32_t>(rng()) | 0x80000000u);
  CHECK(bad == 0);
}

// All 2^31 normalised divisors (about a minute): run with --no-skip.
TEST_CASE("imath: recip_v is exact for every normalised divisor" * doctest::skip()) {
  uint64_t bad = 0;
  for (uint64_t d = uint64_t{1} << 31; d < (uint64_t{1} << 32); ++d) {
    const uint32_t dn = static_cast<uint32_t>(d);
    bad += recip_v(dn) != static_cast<uint32_t>(((uint64_t{~dn} << 32) | 0xFFFFFFFFu) / dn);
  }
  CHECK(bad == 0);
}

TEST_CASE("imath: udiv_floor equals m / d for all m < 2^12 and d ≤ 512, the edges, and 2·10^7 random pairs") {
  uint64_t bad = 0;
  for (uint32_t d = 1; d <= 512; ++d) {
    const Recip32 r = make_recip32(d);
    for (uint64_t m = 0; m < 4096; ++m) bad += udiv_floor(m, r) != m / d;
  }
  for (uint32_t d : edge_divisors()) {
    const Recip32 r = make_recip32(d);
    for (uint64_t m : edge_numerators(d)) bad += udiv_floor(m, r) != m / d;
  }
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20'000'000; ++i) {
    uint32_t d = static_cast<uint32_t>(random_bits(rng, 32));
    if (d == 0) d = 1;
    const uint64_t m = random_bits(rng, 64);
    bad += udiv_floor(m, make_recip32(d)) != m / d;
  }
  CHECK(bad == 0);
}

TEST_CASE(
    "imath: RecipDivisor::div_round equals div_round for |n| ≤ 2048 × 0 < |d| ≤ 300, the edges, ties and 2·10^7 random "
    "pairs") {
  uint64_t bad = 0;
  for (int64_t d = -300; d <= 300; ++d) {
    if (d == 0) continue;
    const RecipDivisor dv(d);
    for (int64_t n = -2048; n <= 2048; ++n) bad += dv.div_round(n) != div_round(n, d);
  }
  // Edge divisors of both signs, and the wide ones (|d| ≥ 2^32, the fallback).
  std::vector<int64_t> ds;
  for (uint32_t d : edge_divisors()) {
    ds.push_back(d);
    ds.push_back(-int64_t{d});
  }
  for (int64_t d :
       {int64_t{1} << 32, (int64_t{1} << 32) + 1, (int64_t{1} << 35) - 1, int64_t{1} << 40, INT64_MAX / 3}) {
    ds.push_back(d);
    ds.push_back(-d);
  }
  for (int64_t d : ds) {
    const RecipDivisor dv(d);
    const uint64_t ad = static_cast<uint64_t>(d < 0 ? -d : d);
    std::vector<int64_t> ns = {0, 1, -1, INT64_MAX, -INT64_MAX, INT64_MAX - 1, -INT64_MAX + 1};
    for (uint64_t k :
         {uint64_t{0}, uint64_t{1}, uint64_t{5}, uint64_t{1} << 31, (uint64_t{1} << 32) - 1, uint64_t{1} << 32}) {
      if (k > (uint64_t{1} << 62) / ad) continue;
      // Ties k·|d| + |d|/2 (exact halves when |d| is even) and their neighbours.
      const uint64_t t = k * ad + ad / 2;
      for (int64_t e = -2; e <= 2; ++e) {
        const int64_t n = static_cast<int64_t>(t) + e;
        ns.push_back(n);
        ns.push_back(-n);
      }
    }
    for (int64_t n : ns) bad += dv.div_round(n) != div_round(n, d);
  }
  std::mt19937_64 rng(4);
  for (int i = 0; i < 20'000'000; ++i) {
    int64_t d = static_cast<int64_t>(random_bits(rng, i % 8 == 0 ? 40 : 32));
    if (d == 0) d = 1;
    if (rng() & 1) d = -d;
    int64_t n = static_cast<int64_t>(random_bits(rng, 63));
    if (rng() & 1) n = -n;
    bad += RecipDivisor(d).div_round(n) != div_round(n, d);
  }
  CHECK(bad == 0);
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
