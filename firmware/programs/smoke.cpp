// SPDX-License-Identifier: MIT
// Smoke test: the library's fixed-point, vector, matrix and camera code gives the same bits on
// the target as on the host. Writes every result as little-endian int32 to smoke.bin, which
// ctest compares with the host build's file; also prints instruction counts of a few calls.
#include <cstdint>

#include "fixshade/camera.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/vec.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

// Results go to smoke.bin in chunks of a 1 KiB buffer (static, so the stack stays small and the
// program fits a 16 KiB part); little-endian on both sides.
constexpr uint32_t kChunkWords = 256;
int32_t g_words[kChunkWords];
uint32_t g_count = 0;  // words in the buffer
uint32_t g_total = 0;  // words written so far
fw::File g_file;
bool g_ok = true;  // every write succeeded

void flush() {
  g_ok = fw::write(g_file, g_words, g_count * 4) && g_ok;
  g_total += g_count;
  g_count = 0;
}
void put(int32_t v) {
  g_words[g_count++] = v;
  if (g_count == kChunkWords) flush();
}
void put(const fs::Mat4& m) {
  for (const auto& row : m.m)
    for (const fs::Q16_16 e : row) put(e.raw());
}

// xorshift32: the same sequence on every target.
uint32_t g_rng = 0x12345678u;
uint32_t next() {
  g_rng ^= g_rng << 13;
  g_rng ^= g_rng >> 17;
  g_rng ^= g_rng << 5;
  return g_rng;
}
int32_t next_i32() {
  return static_cast<int32_t>(next());
}

fs::Q16_16 q(int32_t raw) {
  return fs::Q16_16::from_raw(raw);
}

// Random Q16.16 vector with components shifted right by s. The draws are sequenced here:
// the order of evaluation of function arguments differs between compilers and targets.
fs::Vec3q random3(int s) {
  const int32_t x = next_i32() >> s;
  const int32_t y = next_i32() >> s;
  const int32_t z = next_i32() >> s;
  return fs::raw3(x, y, z);
}

}  // namespace

int fw_main() {
  g_file = fw::open_write("smoke.bin");
  if (!g_file.ok()) {
    fw::print("smoke: cannot open smoke.bin\n");
    return 1;
  }
  // Fixed-point arithmetic over random operands: the full range, so saturation is exercised.
  for (int i = 0; i < 512; ++i) {
    const fs::Q16_16 a = q(next_i32()), b = q(next_i32() >> (i & 15));
    put(fs::mul<fs::Q16_16>(a, b).raw());
    put(fs::mul<fs::Q8_24>(a, b).raw());
    put(add_sat(a, b).raw());  // hidden friends: found by ADL
    put(sub_sat(a, b).raw());
    put((a + b).raw());
    put(fs::saturate<fs::Q2_14>(a).raw());
    put(fs::wrap<fs::Q2_14>(b).raw());
    put(fs::convert<fs::Q16_16>(fs::Q2_14::from_raw(static_cast<int16_t>(next()))).raw());
    const int32_t num = next_i32() >> 8;
    const int32_t den = (next_i32() >> 12) | 1;
    put(fs::Q16_16::from_ratio(num, den).raw());
  }

  // sin/cos of binary angles, every 16th angle.
  for (uint32_t a = 0; a < 65536; a += 16) {
    const auto sc = fs::internal::sincos_binary(static_cast<uint16_t>(a));
    put(sc.sin_q30);
    put(sc.cos_q30);
  }

  // Matrices: compositions of rotations, scales and translations, applied to points.
  for (int i = 0; i < 32; ++i) {
    const fs::Mat4 t = fs::translate(random3(10));
    const fs::Mat4 ry = fs::rotate(fs::Axis::kY, fs::Angle{static_cast<uint16_t>(next())});
    const fs::Mat4 rx = fs::rotate(fs::Axis::kX, fs::Angle{static_cast<uint16_t>(next())});
    const fs::Vec3q sc = random3(13);
    const fs::Mat4 m = t * ry * rx * fs::scale(sc.x, sc.y, sc.z);
    put(m);
    for (int k = 0; k < 8; ++k) {
      const fs::Vec4q p = fs::transform_point(m, random3(8));
      put(p.x.raw());
      put(p.y.raw());
      put(p.z.raw());
      put(p.w.raw());
      const fs::Vec3q d = fs::transform_dir(m, random3(8));
      put(d.x.raw());
      put(d.y.raw());
      put(d.z.raw());
    }
    const fs::NormalMatrix nm = fs::normal_matrix(m);
    for (const auto& row : nm.m)
      for (const fs::Q16_16 e : row) put(e.raw());
  }

  // Camera: look_at and perspective for random eyes, and the benchmark camera.
  for (int i = 0; i < 64; ++i) {
    fs::Mat4 view = fs::Mat4::identity();
    const fs::Vec3q eye = random3(9);
    const fs::Vec3q target = random3(12);
    const fs::Status s = fs::look_at(eye, target, fs::raw3(0, 65536, 0), &view);
    put(static_cast<int32_t>(s));
    put(view);
    fs::Mat4 proj = fs::Mat4::identity();
    const fs::Angle fov{static_cast<uint16_t>(next() & 0x7FFF)};
    const int32_t w = static_cast<int32_t>(next() % 640) + 1;
    const int32_t h = static_cast<int32_t>(next() % 480) + 1;
    const fs::Q16_16 near = q(static_cast<int32_t>(next() % 65536) + 1);
    const fs::Q16_16 far = q(static_cast<int32_t>(next() % (100 << 16)) + 65536);
    const fs::Status p = fs::perspective(fov, w, h, near, far, &proj);
    put(static_cast<int32_t>(p));
    put(proj);
  }

  // Instruction counts of single calls (not part of the compared file).
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t t1 = fw_icount();
  FW_PIN(t1);
  const uint32_t overhead = t1 - t0;
  fs::Mat4 view = fs::Mat4::identity();
  fs::Vec3q eye = fs::raw3(0, 0, 2 << 16), target = fs::raw3(0, 0, 0), up = fs::raw3(0, 65536, 0);
  FW_PIN(eye.z);
  t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::look_at(eye, target, up, &view);
  FW_PIN(s);
  t1 = fw_icount();
  fw::print_value("icount look_at", t1 - t0 - overhead);
  put(view);

  fs::Mat4 proj = fs::Mat4::identity();
  int32_t width = 320;
  FW_PIN(width);
  t0 = fw_icount();
  FW_PIN(t0);
  s = fs::perspective(fs::Angle::degrees(90), width, 240, fs::Q16_16::from_ratio(1, 10), q(10 << 16), &proj);
  FW_PIN(s);
  t1 = fw_icount();
  fw::print_value("icount perspective", t1 - t0 - overhead);
  put(proj);

  const fs::Mat4 mvp = proj * view;
  fs::Vec3q p = fs::raw3(12345, -23456, 34567);
  FW_PIN(p.x);
  t0 = fw_icount();
  FW_PIN(t0);
  fs::Vec4q r = fs::transform_point(mvp, p);
  FW_PIN(r.x);
  FW_PIN(r.w);
  t1 = fw_icount();
  fw::print_value("icount transform_point", t1 - t0 - overhead);
  put(r.x.raw());
  put(r.w.raw());

  flush();
  fw::close(g_file);
  if (!g_ok) {
    fw::print("smoke: cannot write smoke.bin\n");
    return 1;
  }
  fw::print_value("smoke words", g_total);
  fw::print_value("stack used", fw::stack_used());
  return 0;
}
