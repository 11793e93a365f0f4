// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "fixshade/internal/raster.hpp"
#include "fixshade/internal/scanline.hpp"
#include "raster_reference.hpp"

using fixshade::scanline::for_each_span;
using fixshade::testing::covers;

namespace {

// The tests below place vertices in sixteenths of a pixel; sub() converts them to the build's
// subpixels (exact for subpixel_bits ≥ 4).
constexpr int32_t sub(int32_t sixteenths) {
  return static_cast<int32_t>(int64_t{sixteenths} * fixshade::scanline::kSubpixel / 16);
}

struct Grid {
  int32_t w, h;
  std::vector<int> hits;
  Grid(int32_t w_, int32_t h_) : w(w_), h(h_), hits(static_cast<size_t>(w_ * h_), 0) {}
  void draw(const int32_t x[3], const int32_t y[3]) {
    for_each_span(x, y, w, 0, h, [&](int32_t py, int32_t x0, int32_t x1) {
      REQUIRE(py >= 0);
      REQUIRE(py < h);
      REQUIRE(x0 >= 0);
      REQUIRE(x1 <= w);
      REQUIRE(x0 < x1);
      for (int32_t px = x0; px < x1; ++px) ++hits[static_cast<size_t>(py * w + px)];
    });
  }
  int at(int32_t px, int32_t py) const { return hits[static_cast<size_t>(py * w + px)]; }
};

// Every pixel of the grid matches the exact edge-function rule for one triangle.
void check_against_reference(const int32_t x[3], const int32_t y[3], int32_t w, int32_t h) {
  Grid g(w, h);
  g.draw(x, y);
  for (int32_t py = 0; py < h; ++py)
    for (int32_t px = 0; px < w; ++px) {
      const int expect = covers(x, y, px, py) ? 1 : 0;
      if (g.at(px, py) != expect) {
        INFO("triangle (" << x[0] << "," << y[0] << ") (" << x[1] << "," << y[1] << ") (" << x[2] << "," << y[2]
                          << ") pixel " << px << "," << py);
        CHECK(g.at(px, py) == expect);
        return;
      }
    }
}

}  // namespace

TEST_CASE("raster: a pixel centre on a shared edge is drawn by exactly one of the two triangles") {
  // A square split along its diagonal, with the diagonal passing exactly through pixel centres.
  const int32_t ax[3] = {sub(8), sub(168), sub(8)}, ay[3] = {sub(8), sub(168), sub(168)};
  const int32_t bx[3] = {sub(8), sub(168), sub(168)}, by[3] = {sub(8), sub(8), sub(168)};
  Grid g(12, 12);
  g.draw(ax, ay);
  g.draw(bx, by);
  for (int py = 0; py < 12; ++py)
    for (int px = 0; px < 12; ++px) {
      const bool inside = px < 10 && py < 10;  // centres in [8, 168) on both axes
      CHECK(g.at(px, py) == (inside ? 1 : 0));
    }
}

TEST_CASE("raster: a centre exactly on a left or top edge is drawn, on a right or bottom edge it is not") {
  // Axis-aligned right triangle whose edges lie on pixel centres x = 24 and y = 24.
  const int32_t x[3] = {sub(24), sub(88), sub(24)}, y[3] = {sub(24), sub(24), sub(88)};
  Grid g(8, 8);
  g.draw(x, y);
  CHECK(g.at(1, 1) == 1);  // centre (24,24): on the top edge and the left edge
  CHECK(g.at(1, 4) == 1);  // centre (24, 72): on the left edge, inside the hypotenuse
  check_against_reference(x, y, 8, 8);
  // Mirror it so the vertical edge is a right edge: its centres are excluded.
  const int32_t mx[3] = {sub(88), sub(88), sub(24)}, my[3] = {sub(24), sub(88), sub(24)};
  Grid m(8, 8);
  m.draw(mx, my);
  for (int py = 0; py < 8; ++py) CHECK(m.at(5, py) == 0);  // centre x = 88 lies on the right edge
  check_against_reference(mx, my, 8, 8);
}

TEST_CASE("raster: zero-area and collinear triangles cover nothing") {
  const int32_t x[3] = {0, sub(50), sub(100)}, y[3] = {0, sub(50), sub(100)};
  Grid g(10, 10);
  g.draw(x, y);
  const int32_t px[3] = {sub(40), sub(40), sub(40)}, py[3] = {sub(40), sub(40), sub(40)};
  g.draw(px, py);
  for (int v : g.hits) CHECK(v == 0);
}

TEST_CASE("raster: random triangles match the exact 64-bit edge-function rule pixel for pixel") {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int32_t> coord(-200, 64 * 16 + 200);
  std::uniform_int_distribution<int32_t> small(0, 40);
  for (int n = 0; n < 2000; ++n) {
    int32_t x[3], y[3];
    if (n % 4 == 0) {  // small triangles near pixel centres, where ties happen
      const int32_t bx = coord(rng) / 16 * 16 + 8, by = coord(rng) / 16 * 16 + 8;
      for (int k = 0; k < 3; ++k) {
        x[k] = sub(bx + small(rng) / 8 * 8 - 16);
        y[k] = sub(by + small(rng) / 8 * 8 - 16);
      }
    } else {
      for (int k = 0; k < 3; ++k) {
        x[k] = sub(coord(rng));
        y[k] = sub(coord(rng));
      }
    }
    check_against_reference(x, y, 64, 64);
  }
}

TEST_CASE("raster: a jittered grid mesh is watertight — every covered pixel drawn exactly once") {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int32_t> jit(-7, 7);
  const int N = 9;  // (N+1)² vertices over a 96×96 area, extending past the frame edges
  int32_t vx[N + 1][N + 1], vy[N + 1][N + 1];
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j) {
      vx[i][j] = sub(-64 + j * 208 + ((j > 0 && j < N) ? jit(rng) * 8 : 0));
      vy[i][j] = sub(-64 + i * 208 + ((i > 0 && i < N) ? jit(rng) * 8 : 0));
    }
  Grid g(96, 96);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const int32_t ax[3] = {vx[i][j], vx[i][j + 1], vx[i + 1][j]}, ay[3] = {vy[i][j], vy[i][j + 1], vy[i + 1][j]};
      const int32_t bx[3] = {vx[i][j + 1], vx[i + 1][j + 1], vx[i + 1][j]},
                    by[3] = {vy[i][j + 1], vy[i + 1][j + 1], vy[i + 1][j]};
      g.draw(ax, ay);
      g.draw(bx, by);
    }
  for (int v : g.hits) CHECK(v == 1);
}

TEST_CASE("raster: a fan of 64 slivers around a shared vertex covers every pixel once") {
  Grid g(64, 64);
  const int32_t cx = sub(32 * 16 + 3), cy = sub(32 * 16 + 5);  // centre off the pixel grid
  // Fan vertices on the border of a square larger than the frame (so the union covers it).
  std::vector<std::pair<int32_t, int32_t>> ring;
  const int32_t lo = sub(-100), hi = sub(64 * 16 + 100);
  for (int k = 0; k < 16; ++k) ring.push_back({lo + (hi - lo) * k / 16, lo});
  for (int k = 0; k < 16; ++k) ring.push_back({hi, lo + (hi - lo) * k / 16});
  for (int k = 0; k < 16; ++k) ring.push_back({hi - (hi - lo) * k / 16, hi});
  for (int k = 0; k < 16; ++k) ring.push_back({lo, hi - (hi - lo) * k / 16});
  for (size_t k = 0; k < ring.size(); ++k) {
    const auto a = ring[k], b = ring[(k + 1) % ring.size()];
    const int32_t x[3] = {cx, a.first, b.first}, y[3] = {cy, a.second, b.second};
    g.draw(x, y);
  }
  for (int v : g.hits) CHECK(v == 1);
}

TEST_CASE("raster: spans are clipped to the width and the row range, never outside") {
  const int32_t x[3] = {-fixshade::scanline::kMaxCoord, fixshade::scanline::kMaxCoord, 0};
  const int32_t y[3] = {-fixshade::scanline::kMaxCoord, -fixshade::scanline::kMaxCoord, fixshade::scanline::kMaxCoord};
  int rows = 0;
  for_each_span(x, y, 40, 10, 20, [&](int32_t py, int32_t x0, int32_t x1) {
    CHECK(py >= 10);
    CHECK(py < 20);
    CHECK(x0 >= 0);
    CHECK(x1 <= 40);
    ++rows;
  });
  CHECK(rows == 10);
}

TEST_CASE("raster: a 1-pixel-wide, 300-pixel-tall sliver covers one pixel per row") {
  const int32_t x[3] = {sub(100 * 16), sub(101 * 16), sub(100 * 16)}, y[3] = {0, 0, sub(300 * 16)};
  Grid g(200, 300);
  g.draw(x, y);
  int total = 0;
  for (int v : g.hits) total += v;
  check_against_reference(x, y, 200, 300);
  CHECK(total > 0);
  CHECK(total <= 300);
}

TEST_CASE("raster: the pipeline's batched row walk covers exactly what for_each_span covers, across batch ends") {
  // RowWalker (internal/raster.hpp) walks the edges in batches of kRowBatch rows and switches to
  // the short edge v1→v2 at the middle vertex's row, wherever that falls in a batch (also exactly
  // at a batch's first row). Tall triangles with every middle row, and random ones.
  using fixshade::internal::kRowBatch;
  using fixshade::internal::RowBatch;
  using fixshade::internal::RowWalker;
  std::mt19937 rng(77);
  std::uniform_int_distribution<int32_t> col(-20, 120);
  int bad = 0, walked = 0;
  for (int n = 0; n < 4000; ++n) {
    int32_t x[3], y[3];
    const int32_t top = static_cast<int32_t>(rng() % 8),
                  mid_row = top + 1 + static_cast<int32_t>(rng() % (3 * kRowBatch));
    const int32_t bottom = mid_row + 1 + static_cast<int32_t>(rng() % (2 * kRowBatch));
    const int32_t rows[3] = {top, mid_row, bottom};
    for (int k = 0; k < 3; ++k) {
      x[k] = sub(col(rng) * 16 + static_cast<int32_t>(rng() % 16));
      y[k] = sub(rows[k] * 16 + static_cast<int32_t>(rng() % 16));
    }
    if (n % 3 == 1) std::swap(x[0], x[2]), std::swap(y[0], y[2]);  // any vertex order
    const int32_t w = 100, band_top = n % 5 == 0 ? static_cast<int32_t>(rng() % 40) : 0, band_bottom = 200;
    std::vector<int> want(static_cast<size_t>(w * 200), 0), got(want.size(), 0);
    for_each_span(x, y, w, band_top, band_bottom, [&](int32_t py, int32_t x0, int32_t x1) {
      for (int32_t px = x0; px < x1; ++px) ++want[static_cast<size_t>(py * w + px)];
    });
    const int64_t area2 = fixshade::scanline::area2_of(x, y);
    if (area2 == 0) continue;
    fixshade::scanline::Triangle t;
    fixshade::scanline::sort_triangle(x, y, area2, &t);
    RowWalker walker;
    uint32_t covered = 0;
    if (walker.start(t, band_top, band_bottom, w)) {
      RowBatch b;
      while (walker.next(&b, &covered))
        for (int i = 0; i < b.n; ++i)
          for (int32_t px = b.x0[i]; px < b.x1[i]; ++px) ++got[static_cast<size_t>((b.row0 + i) * w + px)];
    }
    uint32_t total = 0;
    for (int v : got) total += static_cast<uint32_t>(v);
    bad += got != want || total != covered;
    ++walked;
  }
  CHECK(walked > 3000);
  CHECK(bad == 0);
}

TEST_CASE("raster: a packed Gouraud span draws its definition pixel for pixel, at every length and row end") {
  // packed_span's definition (internal/raster.hpp): pixel i of the span has depth z + i·dz and
  // the packed word pack(c + ⌊i/kChunk⌋·c_chunk) + (i mod kChunk)·dw for each channel c, and
  // passes GL_LESS against the buffer's depth. Whatever loop the build compiles (C, the Arm
  // chunks, x86's blocks of 8 with a masked last block), the pixels of the span must be exactly
  // these, and no pixel outside it may change, also where the row has room past the span and
  // where it ends with the span. Colour words take any 32-bit value (the pixel is a function of
  // the word); depth stays below 2^(16+kDepthFrac), as the rasterizer keeps it.
  using fixshade::internal::kChunk;
  using fixshade::internal::kDepthFrac;
  using fixshade::internal::PackedColor;
  using fixshade::internal::PackedSteps;
  std::mt19937 rng(4242);
  const auto u32 = [&rng] { return static_cast<uint32_t>(rng()); };
  constexpr int32_t kRow = 72;
  int bad = 0, spans = 0, drawn = 0, kept = 0;
  int32_t bad_n = 0, bad_x0 = 0, bad_room = 0;  // the first bad span
  for (int it = 0; it < 6000; ++it) {
    const int32_t n = 1 + it % 64;
    const int32_t x0 = it % 3 == 0 ? kRow - n : static_cast<int32_t>(u32() % static_cast<uint32_t>(kRow - n + 1));
    const int32_t room = it % 5 == 0 ? n : kRow - x0;  // the row's end right after the span, or the row's
    const uint32_t zmax = (1u << (16 + kDepthFrac)) - 1;
    const uint32_t za = u32() % zmax, zb = u32() % zmax;  // depth from za at the first pixel to zb at the last
    const int32_t dz = n > 1 ? static_cast<int32_t>((int64_t{zb} - int64_t{za}) / (n - 1)) : 0;
    PackedSteps s;
    s.dz = static_cast<uint32_t>(dz);
    s.dw = u32(), s.r_chunk = u32(), s.g_chunk = u32(), s.b_chunk = u32();
    const uint32_t r = u32(), g = u32(), b = u32();
    std::vector<uint16_t> color(kRow), depth(kRow);
    for (int32_t i = 0; i < kRow; ++i) {
      color[static_cast<size_t>(i)] = static_cast<uint16_t>(u32());
      // around the span's depths, so that about half its pixels pass
      depth[static_cast<size_t>(i)] =
          static_cast<uint16_t>(((za >> kDepthFrac) + (zb >> kDepthFrac)) / 2 + (u32() % 4096) - 2048);
    }
    std::vector<uint16_t> want_color = color, want_depth = depth;
    for (int32_t i = 0; i < n; ++i) {
      const uint32_t k = static_cast<uint32_t>(i / kChunk), j = static_cast<uint32_t>(i % kChunk);
      const uint32_t zi = za + static_cast<uint32_t>(i) * s.dz;
      const uint32_t w = PackedColor::pack(r + k * s.r_chunk, g + k * s.g_chunk, b + k * s.b_chunk) + j * s.dw;
      const size_t px = static_cast<size_t>(x0 + i);
      if ((zi >> kDepthFrac) < want_depth[px]) {
        want_depth[px] = static_cast<uint16_t>(zi >> kDepthFrac);
        want_color[px] = PackedColor::pixel(w);
        ++drawn;
      } else {
        ++kept;
      }
    }
    fixshade::internal::packed_span(color.data() + x0, depth.data() + x0, n, room, za, r, g, b, s);
    if (color != want_color || depth != want_depth) {
      if (bad++ == 0) bad_n = n, bad_x0 = x0, bad_room = room;
    }
    ++spans;
  }
  CHECK(spans == 6000);
  CHECK(drawn > 50000);  // both outcomes of the depth test are exercised
  CHECK(kept > 50000);
  INFO("first bad span: n " << bad_n << " x0 " << bad_x0 << " room " << bad_room);
  CHECK(bad == 0);
}
