// fixshade/internal/imath.hpp — integer helpers for setup code (not for per-pixel use).
#pragma once

#include <cstdint>

namespace fixshade::internal {

// floor(sqrt(v)) for v < 2^64, exact. Bit-by-bit, 32 iterations: setup only.
constexpr uint32_t isqrt64(uint64_t v) {
  uint64_t res = 0;
  uint64_t bit = uint64_t{1} << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= res + bit) {
      v -= res + bit;
      res = (res >> 1) + bit;
    } else {
      res >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint32_t>(res);
}

// round(sqrt(v)): isqrt64 then one correction (v < 2^62).
constexpr uint32_t isqrt64_round(uint64_t v) {
  const uint32_t r = isqrt64(v);
  // r+½ squared = r² + r + ¼: round up when v > r² + r.
  return (v > uint64_t{r} * r + r) ? r + 1 : r;
}

// Division rounding to nearest, ties away from zero; d != 0.
constexpr int64_t div_round(int64_t n, int64_t d) {
  const bool neg = (n < 0) != (d < 0);
  const uint64_t an = static_cast<uint64_t>(n < 0 ? -n : n);
  const uint64_t ad = static_cast<uint64_t>(d < 0 ? -d : d);
  const uint64_t q = (an + ad / 2) / ad;
  return neg ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
}

// Floor division (rounds towards −∞); d > 0.
constexpr int64_t div_floor(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (q * d > n) ? q - 1 : q;
}

constexpr int64_t abs64(int64_t v) { return v < 0 ? -v : v; }

// sin and cos of a binary angle (65536 = one turn) in Q2.30, error ≤ 4e-9 plus rounding.
// Reduced to the first octant-pair quadrant, then Taylor series to x^11 in Q2.30 (the
// truncation error at π/2 is (π/2)^13/13! < 6e-8; measured max |err| over all 65536
// inputs is below 1.2e-7 — see tests/test_mat.cpp).
struct SinCos {
  int32_t sin_q30;
  int32_t cos_q30;
};
namespace detail_sincos {
// sin(x) for x = k·(π/2)/16384, k in [0, 16384], Q2.30.
constexpr int64_t sin_quadrant(int64_t k) {
  // x in Q2.60? keep Q30: x = k·π/32768 ; π in Q30 = 3373259426.
  const int64_t pi_q30 = 3373259426;  // round(π·2^30)
  const int64_t x = (k * pi_q30) >> 15;          // Q30, ≤ π/2·2^30 < 2^31
  const int64_t x2 = (x * x) >> 30;              // Q30
  // Horner: x(1 − x²/6(1 − x²/20(1 − x²/42(1 − x²/72(1 − x²/110(1 − x²/156))))))
  int64_t t = (int64_t{1} << 30);
  const int64_t den[6] = {156, 110, 72, 42, 20, 6};
  for (int i = 0; i < 6; ++i) t = (int64_t{1} << 30) - ((x2 * t) >> 30) / den[i];
  return (x * t) >> 30;
}
}  // namespace detail_sincos

constexpr SinCos sincos_binary(uint16_t angle) {
  const int32_t quadrant = angle >> 14;
  const int64_t k = angle & 0x3FFF;  // [0, 16384)
  const int64_t s = detail_sincos::sin_quadrant(k);
  const int64_t c = detail_sincos::sin_quadrant(16384 - k);
  switch (quadrant) {
    case 0: return {static_cast<int32_t>(s), static_cast<int32_t>(c)};
    case 1: return {static_cast<int32_t>(c), static_cast<int32_t>(-s)};
    case 2: return {static_cast<int32_t>(-s), static_cast<int32_t>(-c)};
    default: return {static_cast<int32_t>(-c), static_cast<int32_t>(s)};
  }
}

}  // namespace fixshade::internal
