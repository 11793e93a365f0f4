// SPDX-License-Identifier: MIT
// fixshade/pow.hpp — cosⁿ by table lookup for the specular and spot exponents.
//
// Input: t = 1 − cos, as an unsigned Q3.29 (t = raw / 2^29, range [0, 8)). Callers compute
// it as |n − h|²/2 (Blinn), |r − v|²/2 (Phong) or |l + s|²/2 (spot): for Q2.14 unit vectors
// that is simply the sum of the three squared integer differences, exact in uint32, and it
// keeps the *relative* error of t small where the highlight is narrow (numerics.md §2).
// Output: (max(1 − t, 0))ⁿ in Q16.16, 0 .. 65536; exactly 65536 at t = 0; n = 0 gives
// 65536 for every t (0^0 = 1). Monotonically non-increasing in t for every n.
//
// Method, by exponent:
//   n < 16  square-and-multiply on x = 1 − t rounded to UQ0.16 (≤ 4 squarings, ≤ 3 products,
//           each rounded half up; monotonic because every step is).
//   n ≥ 16  xⁿ = 2^(−w), w = n·G(t), G(t) = −log2(1 − t) = t·g(t). g is smooth on [0, ½)
//           (1/ln2 … 2): 33-entry table (pow_entries + 1, precision.hpp), linear
//           interpolation (or the nearest entry: pow_lerp). 2^(−w) = 2^(−⌊w⌋)·2^(−frac):
//           33-entry table of 2^(−j/32), linear interpolation, then a rounded shift.
//           Beyond w ≥ 16 (t ≥ 16·ln2/n at the latest) the result is below 2^-16 and 0 is
//           returned. Because n·t is formed exactly, the error does not grow with n.
// Error against the exact (1 − t)ⁿ for the exact input t: ≤ 1/512 required for every
// n in 1..2048; stated bound 4e-4 for the default 32-bin interpolated table, measured max in
// tests/test_pow.cpp (see docs/numerics.md); other pow_entries/pow_lerp: docs/accuracy.md.
// Tables: 33 + 33 uint16 = 132 bytes by default, generated here by integer constexpr code.
// Cost (n ≥ 16): two table lerps, three 32-bit multiplies, ~25 x86 instructions.
//
// The other method (precision knob pow_method = kUniform, for comparison in the accuracy
// sweep): UniformPow, a table of xⁿ per exponent indexed uniformly by x = cos, built when a
// draw's lighting is prepared. See UniformPow below.
#pragma once

#include <cstdint>
#include <type_traits>

#include "fixshade/precision.hpp"

namespace fixshade {

namespace pow_detail {

// ln 2 in Q.56 from ln 2 = Σ_{k≥1} 1/(k·2^k); truncation error < 2^-50.
constexpr int64_t ln2_q56() {
  int64_t s = 0;
  for (int k = 1; k < 56; ++k) s += (int64_t{1} << (56 - k)) / k;
  return s;
}
inline constexpr int64_t kLn2Q56 = ln2_q56();
static_assert(kLn2Q56 > (int64_t{49946518145322873} - 64) && kLn2Q56 < (int64_t{49946518145322873} + 64),
              "ln2 series");  // round(ln 2 · 2^56) = 49946518145322873

// The g table's size is the precision knob pow_entries (precision.hpp): N = 2^kGBits bins
// over t in [0, ½), N + 1 entries; 32 by default. pow_lerp chooses linear interpolation
// (default) or the nearest entry.
constexpr int log2_exact(int n) {
  int b = 0;
  while ((1 << b) < n) ++b;
  return (1 << b) == n ? b : -1;
}
inline constexpr int kGEntries = BuildPrecision::pow_entries;
inline constexpr int kGBits = log2_exact(kGEntries);
static_assert(kGBits >= 4 && kGBits <= 10, "pow_entries must be a power of two in [16, 1024]");
inline constexpr bool kGLerp = BuildPrecision::pow_lerp;
inline constexpr int kGShift = 28 - kGBits;  // t (< 2^28 where the table is read) >> kGShift = bin

struct GTable {
  uint16_t g[kGEntries + 1];  // g(j/(2N)) = −log2(1 − t)/t in Q2.14, j = 0..N (t = 0 … ½)
};
constexpr GTable make_g_table() {
  GTable tab{};
  // The series runs in Q.Q with tk·j < 2^63: Q = 56 up to N = 64, 62 − log2 N above.
  constexpr int q = kGBits <= 6 ? 56 : 62 - kGBits;
  const int64_t ln2_36 = kLn2Q56 >> 20;
  tab.g[0] = static_cast<uint16_t>(((int64_t{1} << 51) / ln2_36 + 1) / 2);  // 1/ln 2
  for (int64_t j = 1; j <= kGEntries; ++j) {
    // −ln(1 − t) = Σ t^k/k with t = j/(2N) ≤ ½, in Q.q.
    int64_t tk = int64_t{1} << q, s = 0;
    for (int k = 1; k < 64 && tk != 0; ++k) {
      tk = (tk * j) >> (kGBits + 1);
      s += tk / k;
    }
    // g = s / (t·ln 2) = s·2N / (j·ln 2), in Q2.14, rounded.
    const int64_t num = (s >> (q - 36)) << (kGBits + 16);  // s in Q.36, ·2N·2^14·2 (rounding below)
    const int64_t den = j * ln2_36;
    tab.g[j] = static_cast<uint16_t>((num / den + 1) / 2);
  }
  return tab;
}
inline constexpr GTable kG = make_g_table();

struct ETable {
  uint16_t e[33];  // 2^(−j/32) in Q0.16 minus 32768: 0 .. 32768, j = 0..32
};
constexpr ETable make_e_table() {
  ETable tab{};
  const int64_t ln2_40 = kLn2Q56 >> 16;
  for (int64_t j = 0; j <= 32; ++j) {
    const int64_t a = (j * ln2_40) >> 15;  // j·ln2/32 in Q.30, ≤ 0.694
    int64_t term = int64_t{1} << 30, sum = term;
    for (int k = 1; k < 30; ++k) {
      term = -(term * a) / (int64_t{k} << 30);  // (−a)^k / k!, |term·a| < 2^61
      sum += term;
    }
    tab.e[j] = static_cast<uint16_t>(((sum + (1 << 13)) >> 14) - 32768);
  }
  return tab;
}
inline constexpr ETable kE = make_e_table();

constexpr bool tables_ok() {
  if (kG.g[0] != 23637 || kG.g[kGEntries] != 32768) return false;  // 1/ln2·2^14, and g(½) = 2
  for (int j = 0; j < kGEntries; ++j)
    if (kG.g[j + 1] <= kG.g[j]) return false;           // g strictly increasing
  if (kE.e[0] != 32768 || kE.e[32] != 0) return false;  // 2^0 = 1, 2^-1 = ½ exactly
  for (int j = 0; j < 32; ++j)
    if (kE.e[j + 1] >= kE.e[j]) return false;  // strictly decreasing
  return kE.e[16] == 46341 - 32768;            // round(2^16/√2)
}
static_assert(tables_ok(), "pow tables");

// floor(16·ln2·2^28): for n·t above this (t in Q3.29, n·t formed in Q4.28),
// w = n·G(t) ≥ n·t/ln2 ≥ 16, so the result is below 2^-16 and rounds to 0.
inline constexpr uint32_t kTLimitNum = static_cast<uint32_t>((kLn2Q56 * 16) >> 28);
static_assert(kTLimitNum == 2977044471u, "16·ln2·2^28");
// The square-and-multiply method is used below this exponent.
inline constexpr uint32_t kMinTableN = 16;

constexpr uint32_t mul_uq16(uint32_t a, uint32_t b) {
  return (a * b + 0x8000u) >> 16;
}  // a, b < 2^16

}  // namespace pow_detail

// A prepared exponent (setup: make_pow uses one 32-bit division).
struct PowN {
  uint16_t n = 0;      // exponent, 0 .. 2048
  uint32_t t_lim = 0;  // n ≥ 16: t > t_lim gives 0
};

// n above 2048 is clamped to 2048.
constexpr PowN make_pow(uint32_t n) {
  PowN p{};
  p.n = static_cast<uint16_t>(n > 2048 ? 2048 : n);
  // t ≥ ½ is outside the g table; there w ≥ n ≥ 16 anyway, so the result rounds to 0.
  // t ≤ 2·⌊K/n⌋ + 1 ⇔ n·⌊t/2⌋ ≤ K (no overflow); above it n·t > 2K, so w ≥ 16.
  const uint32_t lim = 2 * (pow_detail::kTLimitNum / (p.n == 0 ? 1u : p.n)) + 1;
  p.t_lim = p.n >= pow_detail::kMinTableN ? (lim < (1u << 28) ? lim : (1u << 28) - 1) : 0;
  return p;
}

// (1 − t)ⁿ for t in Q3.29 (see the top of this file), result Q16.16 in [0, 65536].
constexpr uint32_t pow_t(PowN p, uint32_t t) {
  using namespace pow_detail;
  if (p.n == 0) return 65536u;
  if (t >= (1u << 29)) return 0;  // cos ≤ 0
  if (p.n < kMinTableN) {
    const uint32_t tr = (t + (1u << 12)) >> 13;  // t in UQ0.16, ≤ 65536
    if (tr == 0) return 65536u;
    uint32_t base = 65536u - tr;  // x ≤ 65535
    uint32_t acc = 0;
    bool have = false;
    for (uint32_t n = p.n;;) {
      if (n & 1u) acc = have ? mul_uq16(acc, base) : base, have = true;
      n >>= 1;
      if (n == 0) break;
      base = mul_uq16(base, base);
    }
    return acc;
  }
  if (t > p.t_lim) return 0;
  uint32_t g = 0;  // G(t)/t in Q2.14, ≤ 32768
  if constexpr (kGLerp) {
    const uint32_t j = t >> kGShift;  // g bin, t < 2^28
    const uint32_t f = (t >> (kGShift - 16)) & 0xFFFFu;
    const uint32_t g0 = kG.g[j];
    g = g0 + (((kG.g[j + 1] - g0) * f) >> 16);
  } else {
    g = kG.g[(t + (1u << (kGShift - 1))) >> kGShift];  // nearest entry, index ≤ N
  }
  const uint32_t nt = p.n * (t >> 1);                // n·t in Q4.28, ≤ kTLimitNum
  const uint32_t w = ((nt + (1u << 14)) >> 15) * g;  // n·G(t) in Q5.27, < 2^31.5
  const uint32_t wi = w >> 27;
  if (wi >= 16) return 0;
  const uint32_t jj = (w >> 22) & 31u;
  const uint32_t fr = (w >> 6) & 0xFFFFu;
  const uint32_t e0 = kE.e[jj] + 32768u;
  const uint32_t de = kE.e[jj] - kE.e[jj + 1];
  const uint32_t v = e0 - ((de * fr + 0x8000u) >> 16);  // 2^(−frac) in Q0.16
  return (v + ((1u << wi) >> 1)) >> wi;
}

// The uniform method (pow_method = kUniform). A table of xⁿ for one exponent n, sampled uniformly in x = cos = 1 − t:
// entry j holds round((j/N)ⁿ · 2^16) for j = 0 .. N − 1 (x = 1 gives 65536 and is not stored), read by linear
// interpolation (Lerp) or as the nearest entry. This is the classic fixed-function table (numerics.md §2): error ≤
// n(n−1)/(8N²) + 2^-17 with interpolation, ≤ n/(2N) + 2^-17 without, so it is good while the highlight spans several
// bins (n ≪ N) and poor beyond; tests/test_pow.cpp sweeps it against those bounds. It is built by prepare
// (make_uniform_pow: for each entry from the top down, square-and-multiply in UQ1.31 with
// 64-bit products, stopping once entries round to 0), so a draw pays for it once:
// at most N·2·⌈log2 n⌉ 64-bit multiplies, about min(N, 12·N/n) entries computed.
// Memory: N·2 bytes inside the LightingSetup (the caller's stack).
template <int N, bool Lerp>
struct UniformPow {
  static_assert(N >= 16 && N <= 1024 && (N & (N - 1)) == 0, "uniform pow entries: a power of two in [16, 1024]");
  static constexpr int kBits = pow_detail::log2_exact(N);
  uint16_t n = 0;
  uint16_t x[N] = {};  // (j/N)ⁿ in Q0.16, j = 0 .. N − 1; non-decreasing in j
};

namespace pow_detail {
// (x/2^31)ⁿ · 2^31 for x ≤ 2^31, n ≥ 1: each product rounded half up (relative error of
// the result ≤ 2·⌈log2 n⌉·2^-31 + what the input carries).
constexpr uint64_t pow_q31(uint64_t x, uint32_t n) {
  uint64_t acc = uint64_t{1} << 31;
  for (;;) {
    if (n & 1u) acc = (acc * x + (uint64_t{1} << 30)) >> 31;
    n >>= 1;
    if (n == 0) return acc;
    x = (x * x + (uint64_t{1} << 30)) >> 31;
  }
}
}  // namespace pow_detail

// n above 2048 is clamped to 2048, as make_pow.
template <int N, bool Lerp>
constexpr void make_uniform_pow(uint32_t n, UniformPow<N, Lerp>* out) {
  out->n = static_cast<uint16_t>(n > 2048 ? 2048 : n);
  int j = N - 1;
  if (out->n != 0) {
    for (; j >= 0; --j) {
      const uint64_t v = pow_detail::pow_q31(uint64_t(j) << (31 - UniformPow<N, Lerp>::kBits), out->n);
      const uint64_t q16 = (v + (uint64_t{1} << 14)) >> 15;  // ≤ 65535 for j < N, n ≥ 1
      out->x[j] = static_cast<uint16_t>(q16);
      if (q16 == 0) break;  // monotonic: every lower entry is 0 too
    }
  }
  for (; j >= 0; --j) out->x[j] = 0;  // (n = 0 never reads the table)
}

// (1 − t)ⁿ for t in Q3.29 as pow_t above, from the uniform table: Q16.16 in [0, 65536],
// exactly 65536 at t = 0, 0 for t ≥ 1; non-increasing in t.
template <int N, bool Lerp>
constexpr uint32_t pow_t(const UniformPow<N, Lerp>& p, uint32_t t) {
  constexpr int kB = UniformPow<N, Lerp>::kBits;
  if (p.n == 0) return 65536u;
  if (t >= (1u << 29)) return 0;
  const uint32_t c = (1u << 29) - t;  // cos in Q.29, (0, 2^29]
  if constexpr (Lerp) {
    const uint32_t j = c >> (29 - kB);
    if (j >= static_cast<uint32_t>(N)) return 65536u;  // c = 1
    const uint32_t f = (c >> (13 - kB)) & 0xFFFFu;     // position inside bin j, UQ0.16
    const uint32_t lo = p.x[j];
    const uint32_t hi = j + 1 < static_cast<uint32_t>(N) ? p.x[j + 1] : 65536u;
    return lo + (((hi - lo) * f + 0x8000u) >> 16);  // (hi − lo)·f < 2^32
  } else {
    const uint32_t j = (c + (1u << (28 - kB))) >> (29 - kB);  // nearest entry
    return j >= static_cast<uint32_t>(N) ? 65536u : p.x[j];
  }
}

// The specular exponent's prepared form in this build: the t-indexed PowN by default, the
// uniform table when precision::pow_method is kUniform (spot exponents always use PowN;
// a uniform table per spot light would cost N·2 bytes of stack per light).
using SpecularPow = std::conditional_t<BuildPrecision::pow_method == precision::PowMethod::kUniform,
                                       UniformPow<BuildPrecision::pow_entries, BuildPrecision::pow_lerp>, PowN>;

constexpr void make_specular_pow(uint32_t n, PowN* out) {
  *out = make_pow(n);
}
template <int N, bool Lerp>
constexpr void make_specular_pow(uint32_t n, UniformPow<N, Lerp>* out) {
  make_uniform_pow(n, out);
}

}  // namespace fixshade
