// SPDX-License-Identifier: MIT
// pow.hpp: (1 − t)ⁿ by table lookup against exact pow, and the GL-conformance-style ramp.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "fixshade/config.hpp"
#include "fixshade/internal/pow.hpp"

using namespace fixshade;

namespace {
constexpr double kT = 536870912.0;  // 2^29: t raw units
double exact(uint32_t t, int n) {
  return n == 0 ? 1.0 : std::pow(std::max(0.0, 1.0 - t / kT), n);
}
double got(PowN p, uint32_t t) {
  return pow_t(p, t) / 65536.0;
}
constexpr double kStatedBound = 2e-4;  // pow.hpp; the requirement is 1/512
}  // namespace

TEST_CASE("pow: every n_shiny 1..2048 → error ≤ 1/512 (stated 2e-4) over a dense sweep of t") {
  double worst = 0;
  int worst_n = 0;
  uint32_t worst_t = 0;
  std::mt19937 rng(5);
  for (int n = 1; n <= 2048; ++n) {
    const PowN p = make_pow(static_cast<uint32_t>(n));
    // Where the value is above 2^-16: t up to 1 − 2^(−16/n); sample it densely, and [0, 1]
    // coarsely, plus random points.
    const double t_hi = std::min(1.0, 1.0 - std::exp2(-17.0 / n));
    const auto probe = [&](uint32_t t) {
      const double e = std::fabs(got(p, t) - exact(t, n));
      if (e > worst) worst = e, worst_n = n, worst_t = t;
    };
    for (int i = 0; i <= 1500; ++i) probe(static_cast<uint32_t>(t_hi * kT * i / 1500.0));
    for (int i = 0; i <= 200; ++i) probe(static_cast<uint32_t>(kT * i / 200.0));
    for (int i = 0; i < 300; ++i) probe(static_cast<uint32_t>(rng() % static_cast<uint32_t>(t_hi * kT + 1)));
  }
  MESSAGE("pow max |error| " << worst << " (n = " << worst_n << ", t = " << worst_t / kT << ")");
  CHECK(worst <= 1.0 / 512);
  CHECK(worst <= kStatedBound);
}

TEST_CASE("pow: t = 0 gives exactly full intensity, t ≥ 1 gives 0, n = 0 gives 1 everywhere") {
  for (uint32_t n = 0; n <= 2048; ++n) {
    const PowN p = make_pow(n);
    REQUIRE(pow_t(p, 0) == 65536u);
    if (n > 0) {
      REQUIRE(pow_t(p, 1u << 29) == 0u);
      REQUIRE(pow_t(p, UINT32_MAX) == 0u);
    }
  }
  const PowN p0 = make_pow(0);
  for (uint32_t t : {0u, 1u, 1u << 20, (1u << 29) - 1, 1u << 29, 1u << 30, UINT32_MAX}) CHECK(pow_t(p0, t) == 65536u);
  CHECK(make_pow(5000).n == 2048);  // clamped
}

TEST_CASE("pow: monotonically non-increasing in t for every n, across table bins") {
  for (uint32_t n = 1; n <= 2048; n += (n < 40 ? 1 : 37)) {
    const PowN p = make_pow(n);
    const double t_hi = std::min(1.0, 1.0 - std::exp2(-17.0 / n));
    const auto span = static_cast<uint32_t>(t_hi * kT);
    const uint32_t step = std::max<uint32_t>(1, span / 40000);
    uint32_t prev = pow_t(p, 0);
    for (uint32_t t = step; t <= span + 64 * step; t += step) {
      const uint32_t v = pow_t(p, t);
      REQUIRE(v <= prev);
      prev = v;
    }
  }
  // Every raw t around the g-table bin edges (t = k·2^22) for a high exponent.
  const PowN p = make_pow(40);
  for (uint32_t k = 1; k < 64; ++k) {
    uint32_t prev = pow_t(p, k * (1u << 22) - 300);
    for (uint32_t t = k * (1u << 22) - 299; t < k * (1u << 22) + 300; ++t) {
      const uint32_t v = pow_t(p, t);
      REQUIRE(v <= prev);
      prev = v;
    }
  }
}

namespace {
// The conformance-style ramp: expected value stepped down from 1 in quarter-LSB steps of a
// `bits`-bit output; t = 1 − y^(1/n) rounded to Q3.29. Returns the largest step in LSBs.
double ramp(uint32_t n, int bits, bool* monotonic) {
  const PowN p = make_pow(n);
  const double lsb = 1.0 / ((1 << bits) - 1);
  const int steps = 4 * ((1 << bits) - 1);
  double worst = 0;
  uint32_t prev = pow_t(p, 0);
  *monotonic = prev == 65536u;
  for (int k = 1; k <= steps; ++k) {
    const double y = 1.0 - k * lsb / 4;
    const double t = y <= 0 ? 1.0 : -std::expm1(std::log(y) / n);
    const uint32_t v = pow_t(p, static_cast<uint32_t>(std::lround(t * kT)));
    if (v > prev) *monotonic = false;
    worst = std::max(worst, (static_cast<double>(prev) - v) / 65536.0 / lsb);
    prev = v;
  }
  return worst;
}
}  // namespace

TEST_CASE("pow: specular ramp for n 1..2048 is monotonic, steps ≤ 1 LSB of 8 bits, full at the peak") {
  double worst = 0;
  for (uint32_t n = 1; n <= 2048; ++n) {
    bool mono = false;
    const double w = ramp(n, 8, &mono);
    REQUIRE(mono);
    worst = std::max(worst, w);
  }
  MESSAGE("largest ramp step " << worst << " LSB (8-bit)");
  CHECK(worst <= 1.0);
}

TEST_CASE("pow: the same ramp holds at 10-bit output resolution") {
  double worst = 0;
  for (uint32_t n = 1; n <= 2048; n += (n < 64 ? 1 : 13)) {
    bool mono = false;
    const double w = ramp(n, 10, &mono);
    REQUIRE(mono);
    worst = std::max(worst, w);
  }
  MESSAGE("largest ramp step " << worst << " LSB (10-bit)");
  CHECK(worst <= 1.0);
}

TEST_CASE("pow: spot exponents 0..128 share the machinery and the bound") {
  double worst = 0;
  for (int n = 0; n <= kMaxSpotExponent; ++n) {
    const PowN p = make_pow(static_cast<uint32_t>(n));
    for (uint32_t i = 0; i <= 4000; ++i) {
      const auto t = static_cast<uint32_t>(kT * i / 4000.0);
      worst = std::max(worst, std::fabs(got(p, t) - exact(t, n)));
    }
  }
  CHECK(worst <= kStatedBound);
}

// The uniform method (precision knob pow_method = kUniform): per-exponent tables of xⁿ.
namespace {
template <int N, bool Lerp>
double uniform_worst(int n, uint32_t* worst_t) {
  static UniformPow<N, Lerp> p;  // 2 KiB at N = 1024: not on the test's stack
  make_uniform_pow(static_cast<uint32_t>(n), &p);
  double worst = 0;
  const auto probe = [&](uint32_t t) {
    const double e = std::fabs(pow_t(p, t) / 65536.0 - exact(t, n));
    if (e > worst) worst = e, *worst_t = t;
  };
  const double t_hi = std::min(1.0, 1.0 - std::exp2(-17.0 / n));
  for (int i = 0; i <= 4000; ++i) probe(static_cast<uint32_t>(t_hi * kT * i / 4000.0));
  for (int i = 0; i <= 400; ++i) probe(static_cast<uint32_t>(kT * i / 400.0));
  return worst;
}
// numerics.md §2: interpolated n(n−1)/(8N²), nearest n/(2N); plus entry and output rounding.
double uniform_bound(int n, int N, bool lerp) {
  const double b = lerp ? n * (n - 1.0) / (8.0 * N * N) : n / (2.0 * N);
  return std::min(1.0, b + 1.0 / 65536);
}
template <int N, bool Lerp>
void check_uniform() {
  double worst_ratio = 0;
  for (int n : {1, 2, 3, 5, 8, 16, 32, 64, 128, 200, 512, 1000, 2048}) {
    uint32_t t = 0;
    const double w = uniform_worst<N, Lerp>(n, &t);
    CAPTURE(n);
    CAPTURE(t);
    CHECK(w <= uniform_bound(n, N, Lerp));
    worst_ratio = std::max(worst_ratio, w / uniform_bound(n, N, Lerp));
    if (n == 32 || n == 128 || n == 1000)
      MESSAGE("uniform N=" << N << std::string(Lerp ? " lerp" : " nearest") << " n=" << n << " max |error| " << w);
  }
  MESSAGE("uniform N=" << N << " worst error / bound " << worst_ratio);
}
}  // namespace

TEST_CASE("pow, uniform table: 16 .. 1024 entries, interpolated or nearest → error within n(n−1)/(8N²) resp. n/(2N)") {
  check_uniform<16, true>();
  check_uniform<64, true>();
  check_uniform<256, true>();
  check_uniform<1024, true>();
  check_uniform<64, false>();
  check_uniform<1024, false>();
}

TEST_CASE("pow, uniform table: numerics.md §2's figures — 256 entries lerp ≈ .0245 at n = 128, 1024 entries .0018") {
  uint32_t t = 0;
  const double e256 = uniform_worst<256, true>(128, &t), e1024 = uniform_worst<1024, true>(128, &t);
  MESSAGE("n = 128: 256 entries " << e256 << ", 1024 entries " << e1024);
  CHECK(e256 == doctest::Approx(0.0245).epsilon(0.15));
  CHECK(e1024 == doctest::Approx(0.0018).epsilon(0.25));
}

TEST_CASE("pow, uniform table: t = 0 → 65536, t ≥ 1 → 0, n = 0 → 1, non-increasing in t") {
  static UniformPow<256, true> p;
  static UniformPow<256, false> q;
  for (uint32_t n : {0u, 1u, 7u, 40u, 900u, 2048u, 5000u}) {
    make_uniform_pow(n, &p);
    make_uniform_pow(n, &q);
    CAPTURE(n);
    CHECK(pow_t(p, 0) == 65536u);
    CHECK(pow_t(q, 0) == 65536u);
    CHECK(pow_t(p, 1u << 29) == (n == 0 ? 65536u : 0u));
    CHECK(pow_t(q, UINT32_MAX) == (n == 0 ? 65536u : 0u));
    uint32_t prev_p = 65536, prev_q = 65536;
    bool mono = true;
    for (uint32_t t = 0; t < (1u << 29); t += 4099) {
      const uint32_t a = pow_t(p, t), b = pow_t(q, t);
      mono = mono && a <= prev_p && b <= prev_q;
      prev_p = a, prev_q = b;
    }
    CHECK(mono);
  }
  make_uniform_pow(5000, &p);
  CHECK(p.n == 2048);
}
