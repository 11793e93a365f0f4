// SPDX-License-Identifier: MIT
// fuzz/fuzz_raster.cpp — arbitrary triangle bytes through the rasteriser and a full draw.
//
// Part 1: three vertices anywhere in the documented range (|x|, |y| ≤ kMaxCoord) through
// scanline::for_each_span into a window of up to 64×64 pixels: every span inside the window,
// no pixel reported twice, and coverage equal to the exact 64-bit edge-function reference
// (tests/raster_reference.hpp) pixel for pixel.
// Part 2: a small mesh with arbitrary positions, normals, indices, material, lights, model
// matrix and camera (look-at/perspective/orthographic or raw matrices) drawn into a frame
// with guard words around both buffers and the coverage counters: whatever status comes
// back, nothing outside the target is written; an accepted draw rendered in bands is
// bit-identical to the full-frame render.
#include <cstdint>
#include <vector>

#include "fixshade/camera.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/render.hpp"
#include "fuzz_input.hpp"
#include "raster_reference.hpp"

using namespace fixshade;
using fixshade::fuzz::fail;
using fixshade::fuzz::Input;

namespace {

constexpr int32_t kMax = scanline::kMaxCoord;

// A coordinate in [−kMax, kMax], at one of several scales, so that ties with pixel centres
// and edges, tiny triangles and huge ones all occur.
int32_t coord(Input& in, int32_t centre) {
  const uint8_t mode = in.byte() % 6;
  int64_t v = 0;
  switch (mode) {
    case 0:
      v = in.range(-kMax, kMax);
      break;  // anywhere
    case 1:
      v = centre + in.range(-2048, 2048);
      break;  // near the window
    case 2:
      v = centre + in.range(-64, 64) * 16 + (in.flag() ? 8 : 0);  // centre or edge
    case 3:
      v = centre + in.range(-40, 40);
      break;  // sub-pixel
    case 4:
      v = in.flag() ? kMax : -kMax;
      break;  // the limits
    default:
      v = centre + in.range(-20000, 20000);
      break;
  }
  return static_cast<int32_t>(v < -kMax ? -kMax : (v > kMax ? kMax : v));
}

void fuzz_scanline(Input& in) {
  const int32_t w = static_cast<int32_t>(in.range(1, 64));
  const int32_t rb = static_cast<int32_t>(in.range(-16, 64));
  const int32_t rh = static_cast<int32_t>(in.range(1, 64));
  const int32_t cx = static_cast<int32_t>(in.range(-kMax, kMax)) / 4 + w * 8;
  const int32_t cy = static_cast<int32_t>(in.range(-kMax, kMax)) / 4 + (rb + rh / 2) * 16;
  int32_t x[3], y[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = coord(in, cx);
    y[k] = coord(in, cy);
  }
  std::vector<uint8_t> hit(static_cast<size_t>(w * rh), 0);
  int32_t last_row = INT32_MIN;
  scanline::for_each_span(x, y, w, rb, rb + rh, [&](int32_t py, int32_t x0, int32_t x1) {
    if (py < rb || py >= rb + rh) fail("span row outside [row_begin, row_end)", py, rb);
    if (x0 < 0 || x1 > w || x0 >= x1) fail("span columns outside [0, width) or empty", x0, x1);
    if (py <= last_row) fail("rows not reported top to bottom once each", py, last_row);
    last_row = py;
    for (int32_t px = x0; px < x1; ++px) hit[static_cast<size_t>((py - rb) * w + px)] = 1;
  });
  for (int32_t py = rb; py < rb + rh; ++py)
    for (int32_t px = 0; px < w; ++px)
      if ((hit[static_cast<size_t>((py - rb) * w + px)] != 0) != testing::covers(x, y, px, py))
        fail("coverage differs from the exact reference at pixel", px, py);
}

Q16_16 q(Input& in, int scale_mode) {
  switch (scale_mode % 4) {
    case 0:
      return Q16_16::from_raw(in.get<int32_t>());  // any value
    case 1:
      return Q16_16::from_raw(static_cast<int32_t>(in.range(-(4 << 16), 4 << 16)));  // ±4
    case 2:
      return Q16_16::from_raw(static_cast<int32_t>(in.range(-(1 << 16), 1 << 16)));  // ±1
    default:
      return Q16_16::from_raw(static_cast<int32_t>(in.range(-(64 << 16), 64 << 16)));
  }
}
Vec3q vq(Input& in, int m) {
  const Q16_16 a = q(in, m), b = q(in, m), c = q(in, m);
  return {a, b, c};
}
Vec3u vu(Input& in) {
  const int16_t a = in.get<int16_t>(), b = in.get<int16_t>(), c = in.get<int16_t>();
  return raw3u(a, b, c);
}
Rgb colour(Input& in) {
  // Mostly in [0, 2], sometimes any raw value (negative ones must be rejected).
  if (in.byte() % 8 == 0) {
    const int32_t r = in.get<int32_t>(), g = in.get<int32_t>(), b = in.get<int32_t>();
    return {Q16_16::from_raw(r), Q16_16::from_raw(g), Q16_16::from_raw(b)};
  }
  const auto c = [&] { return Q16_16::from_raw(static_cast<int32_t>(in.range(0, 2 << 16))); };
  const Q16_16 r = c(), g = c(), b = c();
  return {r, g, b};
}

struct Sink final : TriangleSink {
  void triangle(const TracedTriangle& t) override {
    for (int k = 0; k < 3; ++k)
      if (t.x[k] < -kMax || t.x[k] > kMax || t.y[k] < -kMax || t.y[k] > kMax)
        fail("traced vertex outside the rasteriser's range", t.x[k], t.y[k]);
  }
};

// A frame with guard words before, after and between rows (stride > width).
struct GuardedFrame {
  static constexpr uint16_t kGuard = 0xA5C3;
  static constexpr int32_t kPad = 16;
  int32_t w, h, stride;
  std::vector<uint16_t> color, depth;
  GuardedFrame(int32_t w_, int32_t h_)
      : w(w_),
        h(h_),
        stride(w_ + 3),
        color(static_cast<size_t>(stride * h + 2 * kPad), kGuard),
        depth(color.size(), kGuard) {
    view_d().fill(kDepthClear);
    view_c().fill(0);
  }
  ColorView view_c() { return {color.data() + kPad, w, h, stride}; }
  DepthView view_d() { return {depth.data() + kPad, w, h, stride}; }
  void check() const {
    for (size_t i = 0; i < color.size(); ++i) {
      const bool inside = i >= static_cast<size_t>(kPad) && i < static_cast<size_t>(kPad + stride * h) &&
                          static_cast<int32_t>(i - kPad) % stride < w;
      if (!inside && (color[i] != kGuard || depth[i] != kGuard))
        fail("write outside the target at word", static_cast<long>(i), 0);
    }
  }
};

void fuzz_draw(Input& in) {
  const int32_t fw = static_cast<int32_t>(in.range(1, 40)), fh = static_cast<int32_t>(in.range(1, 40));
  const int n = static_cast<int>(in.range(1, 12));
  const int pos_scale = in.byte();
  std::vector<Vec3q> pos(static_cast<size_t>(n));
  std::vector<Vec3u> nor(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) pos[static_cast<size_t>(i)] = vq(in, pos_scale + (in.byte() % 8 == 0 ? 1 : 0));
  for (int i = 0; i < n; ++i) nor[static_cast<size_t>(i)] = vu(in);
  const int tris = static_cast<int>(in.range(1, 16));
  const bool raw_indices = in.byte() % 16 == 0;
  std::vector<uint16_t> idx(static_cast<size_t>(3 * tris));
  for (auto& i : idx) i = raw_indices ? in.get<uint16_t>() : static_cast<uint16_t>(in.byte() % n);

  Mesh mesh;
  mesh.positions = pos.data();
  mesh.normals = in.flag() ? nor.data() : nullptr;
  mesh.indices = idx.data();
  mesh.vertex_count = static_cast<uint16_t>(n);
  mesh.triangle_count = static_cast<uint16_t>(tris);
  mesh.material.emission = colour(in);
  mesh.material.ambient = colour(in);
  mesh.material.diffuse = colour(in);
  mesh.material.specular = colour(in);
  mesh.material.shininess = in.byte() % 4 == 0 ? in.get<uint16_t>() : static_cast<uint16_t>(in.range(0, 2048));

  Camera cam;
  const uint8_t cam_mode = in.byte() % 4;
  bool cam_ok = true;
  if (cam_mode == 3) {  // raw matrices: anything the types can hold
    for (auto& row : cam.view.m)
      for (auto& e : row) e = q(in, 0);
    for (auto& row : cam.projection.m)
      for (auto& e : row) e = q(in, in.byte());
  } else {
    const Vec3q eye = vq(in, 1 + (cam_mode == 2 ? 2 : 0)), target = vq(in, 1), up = vq(in, 2);
    cam_ok = look_at(eye, target, up, &cam.view) == Status::kOk;
    const Q16_16 near = q(in, 2), far = q(in, 3);
    if (cam_mode == 1) {
      cam.orthographic = true;
      cam_ok = cam_ok && orthographic(q(in, 1), q(in, 1), near, far, &cam.projection) == Status::kOk;
    } else {
      cam_ok = cam_ok && perspective(Angle{in.get<uint16_t>()}, fw, fh, near, far, &cam.projection) == Status::kOk;
    }
  }
  if (!cam_ok) {  // rejected cameras were tested by their status; draw with a sane one
    cam = Camera{};
    if (look_at(raw3(0, 0, 3 << 16), {}, raw3(0, 1 << 16, 0), &cam.view) != Status::kOk ||
        perspective(Angle::degrees(60), fw, fh, Q16_16::from_ratio(1, 10), Q16_16::from_int(100), &cam.projection) !=
            Status::kOk)
      fail("the default camera was rejected");
  }

  Mat4 model = Mat4::identity();
  switch (in.byte() % 4) {
    case 0:
      break;
    case 1:
      model = translate(vq(in, 1)) * rotate(static_cast<Axis>(in.byte() % 3), Angle{in.get<uint16_t>()}) *
              fixshade::scale(q(in, 2), q(in, 2), q(in, 2));
      break;
    case 2:
      for (auto& row : model.m)
        for (auto& e : row) e = q(in, 0);
      break;
    default:
      model = rotate(static_cast<Axis>(in.byte() % 3), Angle{in.get<uint16_t>()});
      break;
  }

  Light lights[kMaxLights + 1];
  const int nl = static_cast<int>(in.range(0, kMaxLights + 1));
  for (int i = 0; i < nl; ++i) {
    Light& l = lights[i];
    l.type = static_cast<LightType>(in.byte() % 3);
    l.position = vq(in, in.byte());
    l.direction = vu(in);
    l.spot_direction = vu(in);
    if (in.flag()) {  // make the directions unit so that most lights are accepted
      Vec3u u;
      if (normalize(l.direction.x.raw(), l.direction.y.raw(), l.direction.z.raw(), &u)) l.direction = u;
      if (normalize(l.spot_direction.x.raw(), l.spot_direction.y.raw(), l.spot_direction.z.raw(), &u))
        l.spot_direction = u;
    }
    l.ambient = colour(in);
    l.diffuse = colour(in);
    l.specular = colour(in);
    l.kc = q(in, 2);
    l.kl = q(in, 2);
    l.kq = q(in, 2);
    l.cos_cutoff = Q2_14::from_raw(in.get<int16_t>());
    l.spot_exponent = in.byte();
  }

  DrawCall call;
  call.mesh = &mesh;
  call.model = model;
  call.camera = &cam;
  call.lighting.global_ambient = colour(in);
  call.lighting.lights = lights;
  call.lighting.light_count = static_cast<uint8_t>(nl);
  call.lighting.specular = in.flag() ? SpecularModel::kPhong : SpecularModel::kBlinnPhong;
  call.lighting.viewer = in.flag() ? Viewer::kLocal : Viewer::kInfinite;
  const uint8_t opt = in.byte();
  call.options.shading = static_cast<ShadingMode>(opt % 3);
  call.options.cull_back = (opt & 4) != 0;
  call.options.depth_test = (opt & 8) == 0;
  call.options.dither = (opt & 16) != 0;
  Sink sink;
  call.options.trace = &sink;
  const size_t cells = static_cast<size_t>(fw * fh);
  std::vector<uint8_t> counts(cells + 64, 0x5A);
  call.options.coverage_counts = counts.data() + 32;
  for (size_t i = 0; i < cells; ++i) counts[32 + i] = 0;

  GuardedFrame full(fw, fh);
  Target t{full.view_c(), full.view_d(), fw, fh, 0};
  std::vector<PreparedVertex> scratch(static_cast<size_t>(n));
  DrawStats st;
  const Status s = draw(call, t, scratch.data(), static_cast<uint32_t>(n), &st);
  full.check();
  for (size_t i = 0; i < 32; ++i)
    if (counts[i] != 0x5A || counts[cells + 32 + i] != 0x5A) fail("coverage counter written outside the frame");
  if (s != Status::kOk) return;

  // Banded: the same prepared draw, band by band, must give the same pixels.
  const int32_t band_h = static_cast<int32_t>(in.range(1, fh));
  Prepared p;
  call.options.coverage_counts = nullptr;
  call.options.trace = nullptr;
  if (prepare(call, fw, fh, scratch.data(), static_cast<uint32_t>(n), &p) != Status::kOk)
    fail("prepare rejected what draw accepted");
  for (int32_t y0 = 0; y0 < fh; y0 += band_h) {
    const int32_t hh = y0 + band_h <= fh ? band_h : fh - y0;
    GuardedFrame band(fw, hh);
    Target bt{band.view_c(), band.view_d(), fw, fh, y0};
    if (raster(p, bt) != Status::kOk) fail("raster rejected a valid band", y0, hh);
    band.check();
    for (int32_t y = 0; y < hh; ++y)
      for (int32_t x = 0; x < fw; ++x) {
        if (band.view_c().row(y)[x] != full.view_c().row(y0 + y)[x]) fail("banded colour differs at", x, y0 + y);
        if (band.view_d().row(y)[x] != full.view_d().row(y0 + y)[x]) fail("banded depth differs at", x, y0 + y);
      }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in(data, size);
  const uint8_t what = in.byte();
  if ((what & 1) == 0)
    fuzz_scanline(in);
  else
    fuzz_draw(in);
  return 0;
}
