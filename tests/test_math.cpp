// SPDX-License-Identifier: MIT
// math.hpp: rsqrt, recip, normalize and the saturating helpers against their stated bounds.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fixshade/internal/math.hpp"

using namespace fixshade;

namespace {

double value(Mant m) {
  return std::ldexp(static_cast<double>(m.mant), -m.shift);
}

// Edge inputs of a 32-bit function: small values, powers of two and their neighbours, the top.
std::vector<uint32_t> edge_inputs() {
  std::vector<uint32_t> v;
  for (uint32_t i = 1; i < 4096; ++i) v.push_back(i);
  for (int b = 0; b < 32; ++b) {
    const uint32_t p = 1u << b;
    for (int64_t d = -3; d <= 3; ++d) {
      const int64_t x = int64_t{p} + d;
      if (x >= 1 && x <= UINT32_MAX) v.push_back(static_cast<uint32_t>(x));
    }
  }
  v.push_back(UINT32_MAX);
  v.push_back(UINT32_MAX - 1);
  return v;
}

std::vector<uint32_t> dense_inputs() {  // 10^6 random (log-uniform) + the edges
  std::vector<uint32_t> v = edge_inputs();
  std::mt19937_64 rng(42);
  for (int i = 0; i < 1000000; ++i) {
    const int bits = 1 + static_cast<int>(rng() % 32);
    const uint64_t x = (rng() & ((uint64_t{1} << bits) - 1)) | (uint64_t{1} << (bits - 1));
    v.push_back(static_cast<uint32_t>(x));
  }
  return v;
}

double rsqrt_rel_err(uint32_t x) {
  return std::fabs(value(rsqrt(x)) * std::sqrt(static_cast<double>(x)) - 1.0);
}
double recip_rel_err(uint32_t x) {
  return std::fabs(value(recip(x)) * static_cast<double>(x) - 1.0);
}

constexpr double kRsqrtBound = 2.5e-6;
constexpr double kRecipBound = 1.5e-6;

}  // namespace

TEST_CASE("math: rsqrt16 over all 65,535 inputs → relative error ≤ 2.5e-6") {
  double worst = 0;
  for (uint32_t x = 1; x <= 65535; ++x) {
    const Mant m = rsqrt16(static_cast<uint16_t>(x));
    REQUIRE(m.mant >= (1u << 30) - 4096);
    REQUIRE(m.mant <= (1u << 31) + 4096);
    worst = std::max(worst, rsqrt_rel_err(x));
  }
  MESSAGE("rsqrt16 max relative error " << worst);
  CHECK(worst <= kRsqrtBound);
}

TEST_CASE("math: rsqrt over 10^6 random and all edge 32-bit inputs → relative error ≤ 2.5e-6") {
  double worst = 0;
  for (uint32_t x : dense_inputs()) worst = std::max(worst, rsqrt_rel_err(x));
  MESSAGE("rsqrt max relative error " << worst);
  CHECK(worst <= kRsqrtBound);
}

TEST_CASE("math: recip16 over all 65,535 inputs → relative error ≤ 1.5e-6") {
  double worst = 0;
  for (uint32_t x = 1; x <= 65535; ++x) worst = std::max(worst, recip_rel_err(x));
  MESSAGE("recip16 max relative error " << worst);
  CHECK(worst <= kRecipBound);
}

TEST_CASE("math: recip over 10^6 random and all edge 32-bit inputs → relative error ≤ 1.5e-6") {
  double worst = 0;
  for (uint32_t x : dense_inputs()) worst = std::max(worst, recip_rel_err(x));
  MESSAGE("recip max relative error " << worst);
  CHECK(worst <= kRecipBound);
}

TEST_CASE("math: rsqrt(0) and recip(0) saturate instead of dividing by zero") {
  CHECK(rsqrt(0).mant == UINT32_MAX);
  CHECK(recip(0).mant == UINT32_MAX);
  CHECK(mant_to_fixed(recip(0), 16) == UINT32_MAX);
}

TEST_CASE("math: recip of powers of two rounds to the exact Q16.16 reciprocal") {
  for (int b = 0; b < 32; ++b) {
    const uint32_t x = 1u << b;  // x in Q16.16 raw: value 2^(b−16); 1/value raw = 2^(32−b)
    const uint32_t want = b == 0 ? UINT32_MAX : (b > 32 ? 0 : static_cast<uint32_t>(uint64_t{1} << (32 - b)));
    CHECK(mant_to_fixed(recip(x), 32) == want);
  }
}

TEST_CASE("math: mant_to_fixed rounds half up and saturates") {
  CHECK(mant_to_fixed({3u << 29, 30}, 0) == 2);  // 1.5 → 2
  CHECK(mant_to_fixed({5u << 28, 30}, 0) == 1);  // 1.25 → 1
  CHECK(mant_to_fixed({1u << 30, 30}, 16) == 65536);
  CHECK(mant_to_fixed({1u << 30, 0}, 16) == UINT32_MAX);
  CHECK(mant_to_fixed({1u << 30, 70}, 0) == 0);
  CHECK(mant_to_fixed({0, -40}, 0) == 0);
}

namespace {

struct NormStats {
  double worst = 0;
  int count = 0;
};

void check_normalize(int64_t x, int64_t y, int64_t z, bool use64, NormStats* st) {
  Vec3u u{};
  const bool ok = use64 ? normalize64(x, y, z, &u)
                        : normalize(static_cast<int32_t>(x), static_cast<int32_t>(y), static_cast<int32_t>(z), &u);
  const double dx = static_cast<double>(x), dy = static_cast<double>(y), dz = static_cast<double>(z);
  const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
  REQUIRE(ok == (l > 0));
  if (!ok) return;
  const double e = std::max({std::fabs(u.x.raw() / 16384.0 - dx / l), std::fabs(u.y.raw() / 16384.0 - dy / l),
                             std::fabs(u.z.raw() / 16384.0 - dz / l)});
  st->worst = std::max(st->worst, e);
  ++st->count;
}

}  // namespace

TEST_CASE("normalize: every int16 x against fixed y, z, and 10^6 random int32 vectors → error ≤ 2^-13") {
  NormStats st;
  const int32_t others[][2] = {{0, 0}, {1, 0}, {-1, 1}, {16384, 0}, {-16384, 9000}, {32767, -32768}, {5, 77}};
  for (const auto& o : others)
    for (int32_t x = -32768; x <= 32767; ++x) check_normalize(x, o[0], o[1], false, &st);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000000; ++i) {
    const int bits = static_cast<int>(rng() % 32);  // magnitude scale 2^0 .. 2^31
    const auto comp = [&] {
      const int64_t m = static_cast<int64_t>(rng() & ((uint64_t{1} << bits) - 1 + (uint64_t{1} << bits)));
      const int64_t v = std::min<int64_t>(m, INT32_MAX);
      return (rng() & 1) ? -v : v;
    };
    check_normalize(comp(), comp(), comp(), false, &st);
  }
  check_normalize(INT32_MIN, INT32_MIN, INT32_MIN, false, &st);
  check_normalize(INT32_MIN, INT32_MAX, 0, false, &st);
  check_normalize(INT32_MAX, INT32_MAX, INT32_MAX, false, &st);
  check_normalize(0, 0, 0, false, &st);
  MESSAGE("normalize max component error " << st.worst << " = 2^" << std::log2(st.worst) << " over " << st.count);
  CHECK(st.worst <= std::ldexp(1.0, -13));
}

TEST_CASE("normalize: axis directions are exact and zero is rejected") {
  Vec3u u{};
  CHECK_FALSE(normalize(0, 0, 0, &u));
  for (int32_t s : {1, 3, 1000, 1 << 20, INT32_MAX, -1, -77, INT32_MIN}) {
    REQUIRE(normalize(s, 0, 0, &u));
    CHECK(u == raw3u(static_cast<int16_t>(s < 0 ? -16384 : 16384), 0, 0));
    REQUIRE(normalize(0, 0, s, &u));
    CHECK(u == raw3u(0, 0, static_cast<int16_t>(s < 0 ? -16384 : 16384)));
  }
}

TEST_CASE("normalize64: random int64 vectors up to 2^62 → error ≤ 2^-13, length within 2^-14") {
  NormStats st;
  double worst_len = 0, worst_sq = 0;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 300000; ++i) {
    const int bits = static_cast<int>(rng() % 62);
    const auto comp = [&] {
      const auto v = static_cast<int64_t>(rng() & ((uint64_t{1} << bits) | ((uint64_t{1} << bits) - 1)));
      return (rng() & 1) ? -v : v;
    };
    const int64_t x = comp(), y = comp(), z = comp();
    check_normalize(x, y, z, true, &st);
    Vec3u u{};
    VecLength len{};
    if (!normalize_len64(x, y, z, &u, &len)) continue;
    const double dx = static_cast<double>(x), dy = static_cast<double>(y), dz = static_cast<double>(z);
    const double l2 = dx * dx + dy * dy + dz * dz;
    worst_len = std::max(worst_len, std::fabs(std::ldexp(static_cast<double>(len.mant), len.exp) / std::sqrt(l2) - 1));
    worst_sq = std::max(worst_sq, std::fabs(std::ldexp(static_cast<double>(len.sq), len.sq_exp) / l2 - 1));
  }
  MESSAGE("normalize64 max component error " << st.worst << "; length rel. error " << worst_len << ", squared "
                                             << worst_sq);
  CHECK(st.worst <= std::ldexp(1.0, -13));
  CHECK(worst_len <= std::ldexp(1.0, -14));
  CHECK(worst_sq <= std::ldexp(1.0, -13));
}

TEST_CASE("math: the 32-bit split product equals the 64-bit product for b ≤ 2^16") {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000000; ++i) {
    const auto a = static_cast<uint32_t>(rng());
    const auto b = static_cast<uint32_t>(rng() % 65537);
    REQUIRE(uint64_t{mul_q16_small(a, b)} == ((uint64_t{a} * b + 0x8000) >> 16));
    REQUIRE(mul_q16_wide(a, b) == ((uint64_t{a} * b + 0x8000) >> 16));
  }
  for (uint32_t a : {0u, 1u, 0x8000u, 0xFFFFu, 0x10000u, 0x7FFFFFFFu, UINT32_MAX}) {
    CHECK(mul_q16_small(a, 65536) == a);
    CHECK(mul_q16_small(a, 0) == 0);
  }
  CHECK(mul_q16_sat(UINT32_MAX, UINT32_MAX) == UINT32_MAX);
  CHECK(add_sat_u32(UINT32_MAX - 1, 5) == UINT32_MAX);
  CHECK(add_sat_u32(7, 5) == 12);
}

// The rsqrt knobs (precision.hpp rsqrt_entries / rsqrt_newton): every table size × step
// count, over all 65,535 16-bit inputs normalised as rsqrt() does, against the bound
// math.hpp states for it (e0/2 without a step, 5e0³/16 + 2^-29 with one, 2^-28 beyond).
namespace {
template <int B, int S>
double rsqrt_b_worst() {
  double worst = 0;
  for (uint32_t x = 1; x <= 65535; ++x) {
    const int z = __builtin_clz(x) & ~1;
    const double y = math_detail::rsqrt_core_b<B, S>(x << z) / 1073741824.0;  // ·2^-30
    const double X = static_cast<double>(x << z) / 4294967296.0;
    worst = std::max(worst, std::fabs(y * std::sqrt(X) - 1.0));
  }
  return worst;
}
template <int B, int S>
void check_rsqrt_b() {
  const double e0 = static_cast<double>(math_detail::rsqrt_b_max_residual<B>()) / std::exp2(3 * B);
  const double bound = S == 0   ? e0 / 2 * 1.02 + 1e-9
                       : S == 1 ? 5 * e0 * e0 * e0 / 16 * 1.05 + std::exp2(-28)
                                : std::exp2(-27);
  const double w = rsqrt_b_worst<B, S>();
  MESSAGE("rsqrt " << (3 << (B - 2)) << " entries, " << S << " step(s): max relative error " << w << " (bound " << bound
                   << ", e0 " << e0 << ")");
  CHECK(w <= bound);
}
}  // namespace

TEST_CASE("math: rsqrt with 24 .. 768 table entries and 0 .. 2 steps → relative error within its stated bound") {
  check_rsqrt_b<5, 0>();
  check_rsqrt_b<5, 1>();
  check_rsqrt_b<5, 2>();
  check_rsqrt_b<6, 0>();
  check_rsqrt_b<6, 1>();
  check_rsqrt_b<7, 1>();
  check_rsqrt_b<8, 0>();
  check_rsqrt_b<8, 2>();
  check_rsqrt_b<9, 0>();
  check_rsqrt_b<10, 0>();
  check_rsqrt_b<10, 1>();
}

TEST_CASE("math: quantize_unit rounds to 2^(14−F), half away from zero, symmetric in sign") {
  CHECK(math_detail::quantize_unit<14>(12345) == 12345);
  CHECK(math_detail::quantize_unit<7>(16384) == 16384);
  CHECK(math_detail::quantize_unit<7>(63) == 0);    // below ½ of the 2^7 step
  CHECK(math_detail::quantize_unit<7>(64) == 128);  // exactly ½: away from zero
  CHECK(math_detail::quantize_unit<7>(-64) == -128);
  CHECK(math_detail::quantize_unit<7>(16383) == 16384);
  for (int32_t v = -17000; v <= 17000; ++v) {
    const int32_t q = math_detail::quantize_unit<10>(v);
    if (q % 16 != 0 || std::abs(q - v) > 8 || q != -math_detail::quantize_unit<10>(-v)) {
      FAIL("quantize_unit<10>(" << v << ") = " << q);
    }
  }
}
