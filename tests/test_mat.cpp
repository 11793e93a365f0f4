// SPDX-License-Identifier: MIT
// fixshade/mat.hpp: binary angles from degrees (Angle::degrees) over the whole int64 range.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <random>

#include "fixshade/mat.hpp"

using fixshade::Angle;

namespace {

// round(num·65536 / (den·360)) mod 65536, ties away from zero, exact in 128 bits.
uint16_t reference_units(int64_t num, int64_t den) {
  const __int128 n = static_cast<__int128>(num) * 65536, d = static_cast<__int128>(den) * 360;
  const bool neg = (n < 0) != (d < 0);
  const unsigned __int128 an = static_cast<unsigned __int128>(n < 0 ? -n : n);
  const unsigned __int128 ad = static_cast<unsigned __int128>(d < 0 ? -d : d);
  const unsigned __int128 q = (an + ad / 2) / ad;
  const uint64_t low = static_cast<uint64_t>(q & 0xFFFF);
  return static_cast<uint16_t>(neg ? (0x10000 - low) & 0xFFFF : low);
}

}  // namespace

static_assert(Angle::degrees(90).units == 16384);
static_assert(Angle::degrees(-90).units == 49152);
static_assert(Angle::degrees(360 * 1000003 + 45).units == 8192);
static_assert(Angle::degrees(INT64_MAX).units == Angle::degrees(INT64_MAX % 360).units);

TEST_CASE("Angle::degrees: exact nearest binary angle for every int64 numerator and denominator") {
  std::mt19937_64 rng(20240613);
  const int64_t edges[] = {0,
                           1,
                           -1,
                           359,
                           360,
                           361,
                           INT64_MAX,
                           INT64_MIN,
                           INT64_MAX - 1,
                           INT64_MIN + 1,
                           (int64_t{1} << 47) - 1,
                           int64_t{1} << 47,
                           -(int64_t{1} << 47),
                           (int64_t{1} << 54) - 1,
                           int64_t{1} << 54,
                           45,
                           4000000000000000000};
  int64_t checked = 0;
  for (int64_t num : edges)
    for (int64_t den : edges) {
      if (den == 0) continue;
      CAPTURE(num);
      CAPTURE(den);
      CHECK(Angle::degrees(num, den).units == reference_units(num, den));
      ++checked;
    }
  for (int i = 0; i < 1000000; ++i) {
    // Numerators and denominators of every magnitude: a random value shifted right by 0..63.
    const int64_t num = static_cast<int64_t>(rng()) >> (rng() % 64);
    int64_t den = static_cast<int64_t>(rng()) >> (rng() % 64);
    if (den == 0) den = 1;
    if (Angle::degrees(num, den).units != reference_units(num, den)) {
      CAPTURE(num);
      CAPTURE(den);
      FAIL("Angle::degrees differs from the exact rounding");
    }
    ++checked;
  }
  CHECK(checked > 1000000);
}

TEST_CASE("Angle::degrees: whole turns added to the numerator do not change the angle") {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const int64_t d = static_cast<int64_t>(rng() % 720) - 360;
    const int64_t turns = static_cast<int64_t>(rng() >> 12) - (int64_t{1} << 51);  // |360·turns| < 2^61
    REQUIRE(Angle::degrees(d + 360 * turns).units == Angle::degrees(d).units);
  }
}

TEST_CASE("Angle::degrees: a zero denominator reaches the assert hook (or gives angle 0 without asserts)") {
  volatile int64_t zero = 0;
#if FIXSHADE_ENABLE_ASSERTS
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    (void)Angle::degrees(90, zero);
    _exit(0);  // the hook did not stop the program
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));  // the default hook traps
#else
  CHECK(Angle::degrees(90, zero).units == 0);
#endif
}
