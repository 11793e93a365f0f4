// SPDX-License-Identifier: MIT
// fixshade/fixed.hpp — fixed-point value types that carry their format.
//
// Fixed<I, F, Rep> stores a real number v as the integer raw = v·2^F in Rep.
// I counts the integer bits *including the sign bit* for signed Rep, so
// I + F == bits(Rep) and the range is [-2^(I-1), 2^(I-1) − 2^-F] (signed) or
// [0, 2^I − 2^-F] (unsigned). Examples used throughout the library:
//   Q16_16 = Fixed<16,16,int32_t>  positions, matrices      range ±32768, step 1.5e-5
//   Q2_14  = Fixed<2,14,int16_t>   unit-vector components   range [-2,2), 1.0 exact
//
// Rules (the format lives in the type):
// - Construction from raw bits is explicit: Fixed::from_raw(r). From an integer:
//   Fixed::from_int(n) (wraps modulo 2^bits, like the integer shift, if n is out of
//   range: use from_ratio(n, 1) for a saturating conversion).
// - + and − take operands of one format and wrap modulo 2^bits (computed in unsigned,
//   so never undefined behaviour). add_sat/sub_sat saturate instead.
// - Changing format is always named:
//     convert<To>(x)  — only when every value of x is representable in To
//                       (static_assert); fraction bits dropped round half up.
//     saturate<To>(x) — any format; rounds half up, clamps to To's range.
//     wrap<To>(x)     — any format; rounds half up, keeps the low bits.
// - mul<Out>(a, b) multiplies exactly in 64 bits (32 when both fit in 16), rounds
//   half up to Out's fraction and saturates to Out's range. Error ≤ ½ LSB of Out.
// - There is no conversion to or from float or double in this header: the library
//   is float-free. Compile-time constants come from ratios: from_ratio(p, q) rounds
//   p/q to nearest (ties away from zero) and is constexpr.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>
#include <limits>
#include <type_traits>

#include "fixshade/config.hpp"

namespace fixshade {

namespace detail {
template <typename Rep>
using wide_t = std::conditional_t<(sizeof(Rep) < 4), std::conditional_t<std::is_signed_v<Rep>, int32_t, uint32_t>,
                                  std::conditional_t<std::is_signed_v<Rep>, int64_t, uint64_t>>;

// Arithmetic shift right with round-half-up: floor(v / 2^s + 1/2). s may be ≤ 0
// (then it is a left shift). v is int64, so callers keep |v| < 2^62.
constexpr int64_t shift_round(int64_t v, int s) {
  if (s <= 0) return static_cast<int64_t>(static_cast<uint64_t>(v) << (-s));
  return (v + (int64_t{1} << (s - 1))) >> s;  // >> of a negative int64 is arithmetic (C++20
                                              // defines it; every supported compiler does so)
}
}  // namespace detail

template <int IntBits, int FracBits, typename Rep>
class Fixed {
  static_assert(std::is_integral_v<Rep>, "Rep must be an integer type");
  static_assert(IntBits + FracBits == int{sizeof(Rep) * 8},
                "IntBits + FracBits must equal the width of Rep (sign bit counts as integer)");
  static_assert(FracBits >= 0 && FracBits < 63, "fraction bits out of range");

 public:
  using rep = Rep;
  static constexpr int int_bits = IntBits;
  static constexpr int frac_bits = FracBits;
  // 1.0 is exact when 2^F fits below the sign bit; otherwise one() is the largest value.
  static constexpr bool one_exact = FracBits < IntBits + FracBits - (std::is_signed_v<Rep> ? 1 : 0);
  static constexpr Rep one_raw =
      one_exact ? static_cast<Rep>(uint64_t{1} << FracBits) : std::numeric_limits<Rep>::max();

  constexpr Fixed() = default;

  static constexpr Fixed from_raw(Rep r) {
    Fixed f;
    f.raw_ = r;
    return f;
  }
  static constexpr Fixed from_int(int64_t n) {
    return from_raw(static_cast<Rep>(static_cast<uint64_t>(n) << FracBits));
  }
  // Nearest representable value to p/q (ties away from zero), saturated. q != 0.
  static constexpr Fixed from_ratio(int64_t p, int64_t q) {
    const bool neg = (p < 0) != (q < 0);
    const uint64_t ap = static_cast<uint64_t>(p < 0 ? -p : p);
    const uint64_t aq = static_cast<uint64_t>(q < 0 ? -q : q);
    const uint64_t num = ap << FracBits;  // callers keep |p| < 2^(63-F)
    const uint64_t mag = (num + aq / 2) / aq;
    const int64_t v = neg ? -static_cast<int64_t>(mag) : static_cast<int64_t>(mag);
    return from_raw(clamp_rep(v));
  }
  static constexpr Fixed max() { return from_raw(std::numeric_limits<Rep>::max()); }
  static constexpr Fixed min() { return from_raw(std::numeric_limits<Rep>::min()); }
  static constexpr Fixed one() { return from_raw(one_raw); }
  static constexpr Fixed zero() { return from_raw(0); }

  constexpr Rep raw() const { return raw_; }
  // Integer part, rounded towards −∞.
  constexpr int64_t floor_int() const { return static_cast<int64_t>(raw_) >> FracBits; }

  static constexpr Rep clamp_rep(int64_t v) {
    if (v > static_cast<int64_t>(std::numeric_limits<Rep>::max())) return std::numeric_limits<Rep>::max();
    if (v < static_cast<int64_t>(std::numeric_limits<Rep>::min())) return std::numeric_limits<Rep>::min();
    return static_cast<Rep>(v);
  }

  friend constexpr Fixed operator+(Fixed a, Fixed b) {
    using U = std::make_unsigned_t<detail::wide_t<Rep>>;
    return from_raw(static_cast<Rep>(static_cast<U>(a.raw_) + static_cast<U>(b.raw_)));
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) {
    using U = std::make_unsigned_t<detail::wide_t<Rep>>;
    return from_raw(static_cast<Rep>(static_cast<U>(a.raw_) - static_cast<U>(b.raw_)));
  }
  friend constexpr Fixed operator-(Fixed a) { return Fixed{} - a; }
  constexpr Fixed& operator+=(Fixed b) { return *this = *this + b; }
  constexpr Fixed& operator-=(Fixed b) { return *this = *this - b; }
  friend constexpr Fixed add_sat(Fixed a, Fixed b) { return from_raw(clamp_rep(int64_t{a.raw_} + int64_t{b.raw_})); }
  friend constexpr Fixed sub_sat(Fixed a, Fixed b) { return from_raw(clamp_rep(int64_t{a.raw_} - int64_t{b.raw_})); }
  // Multiply by an integer; wraps like +.
  friend constexpr Fixed scale_wrap(Fixed a, int32_t k) {
    using U = std::make_unsigned_t<detail::wide_t<Rep>>;
    return from_raw(static_cast<Rep>(static_cast<U>(a.raw_) * static_cast<U>(static_cast<detail::wide_t<Rep>>(k))));
  }

  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw_ >= b.raw_; }

 private:
  Rep raw_ = 0;
};

using Q16_16 = Fixed<16, 16, int32_t>;  // positions, matrix entries
using Q8_24 = Fixed<8, 24, int32_t>;    // precise values in ±128 (projection terms)
using Q2_14 = Fixed<2, 14, int16_t>;    // unit-vector components, 1.0 exact
using Q2_30 = Fixed<2, 30, int32_t>;    // products of two Q2_14 values
using UQ0_16 = Fixed<0, 16, uint16_t>;  // [0,1) fractions (depth)

template <typename T>
struct is_fixed : std::false_type {};
template <int I, int F, typename R>
struct is_fixed<Fixed<I, F, R>> : std::true_type {};

namespace detail {
template <typename To, typename From>
constexpr int64_t rescale(From x) {
  return shift_round(static_cast<int64_t>(x.raw()), From::frac_bits - To::frac_bits);
}
template <typename To, typename From>
constexpr bool lossless_range() {
  // Every value of From fits in To's range (fraction may be rounded).
  constexpr bool from_signed = std::is_signed_v<typename From::rep>;
  constexpr bool to_signed = std::is_signed_v<typename To::rep>;
  if (from_signed && !to_signed) return false;
  constexpr int from_mag = From::int_bits - (from_signed ? 1 : 0);
  constexpr int to_mag = To::int_bits - (to_signed ? 1 : 0);
  return from_mag <= to_mag;
}
}  // namespace detail

// Convert when the range of From fits in To; drops fraction bits by rounding half up.
// The rounding can carry to the top of To's range only when From has more fraction
// bits and the value is within ½ LSB of To's maximum; that case saturates.
template <typename To, typename From>
constexpr To convert(From x) {
  static_assert(is_fixed<To>::value && is_fixed<From>::value, "convert takes Fixed types");
  static_assert(detail::lossless_range<To, From>(),
                "convert<To>: the range of the source does not fit; use saturate<To> or wrap<To>");
  return To::from_raw(To::clamp_rep(detail::rescale<To>(x)));
}

// Round half up to To's fraction, then clamp to To's range.
template <typename To, typename From>
constexpr To saturate(From x) {
  return To::from_raw(To::clamp_rep(detail::rescale<To>(x)));
}

// Round half up to To's fraction, then keep the low bits (two's complement wrap).
template <typename To, typename From>
constexpr To wrap(From x) {
  return To::from_raw(static_cast<typename To::rep>(static_cast<uint64_t>(detail::rescale<To>(x))));
}

// Exact product rounded half up to Out's fraction, saturated to Out's range.
template <typename Out, typename A, typename B>
constexpr Out mul(A a, B b) {
  const int64_t p = static_cast<int64_t>(a.raw()) * static_cast<int64_t>(b.raw());
  return Out::from_raw(Out::clamp_rep(detail::shift_round(p, A::frac_bits + B::frac_bits - Out::frac_bits)));
}

}  // namespace fixshade
