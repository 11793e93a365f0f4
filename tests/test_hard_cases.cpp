// Numerically hard cases (issue 3 §1, §3): each TEST_CASE holds one promise listed in
// docs/hard-cases.md. Host-side test code: double is allowed here, never in lib/.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "fixshade/mat.hpp"

using namespace fixshade;

TEST_CASE("mat: products at the Q16.16 limits saturate, they never wrap (no int64 overflow)") {
  // Σ of three products of two int32 reaches 3·2^62: past int64 unless split.
  Mat4 m{};
  for (auto& row : m.m)
    for (auto& e : row) e = Q16_16::max();
  const Vec3q p{Q16_16::max(), Q16_16::max(), Q16_16::max()};
  const Vec4q r = transform_point(m, p);
  CHECK(r.x == Q16_16::max());
  CHECK(r.w == Q16_16::max());
  const Vec3q d = transform_dir(m, p);
  CHECK(d.x == Q16_16::max());
  const Vec3q n{Q16_16::min(), Q16_16::min(), Q16_16::min()};
  CHECK(transform_point(m, n).y == Q16_16::min());
  CHECK(transform_dir(m, n).z == Q16_16::min());
  Mat4 mn{};
  for (auto& row : mn.m)
    for (auto& e : row) e = Q16_16::min();
  CHECK(transform_point(mn, n).x == Q16_16::max());  // 3·2^62 − 2^47: positive, saturated
  const Mat4 sq = mn * mn;                           // four products of 2^62: 2^64
  CHECK(sq.m[0][0] == Q16_16::max());
  CHECK((m * mn).m[3][3] == Q16_16::min());
  // A negative translation is added exactly (no shift of a negative value).
  const Mat4 t = translate({Q16_16::from_int(-3), Q16_16::from_int(-32768), Q16_16::from_raw(-1)});
  const Vec4q o = transform_point(t, {Q16_16::from_int(1), Q16_16::from_int(0), Q16_16::from_raw(0)});
  CHECK(o.x == Q16_16::from_int(-2));
  CHECK(o.y == Q16_16::min());
  CHECK(o.z.raw() == -1);
}
