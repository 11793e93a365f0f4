// SPDX-License-Identifier: MIT
// host_sim/image.hpp — 8-bit RGB images, RGB565 expansion and PNG output (stb_image_write).
//
// RGB565 → 8 bits per channel is by bit replication: r8 = r5·8 + r5/4, g8 = g6·4 + g6/16,
// b8 likewise with 5 bits. It maps 0 → 0 and full scale → 255 exactly and equals
// round(v·255/31) (resp. /63) to within one 8-bit step; the report names it "bit replication".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fixshade::host {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
};

constexpr uint8_t expand5(unsigned v) {
  return static_cast<uint8_t>(((v & 31u) << 3) | ((v & 31u) >> 2));
}
constexpr uint8_t expand6(unsigned v) {
  return static_cast<uint8_t>(((v & 63u) << 2) | ((v & 63u) >> 4));
}
constexpr unsigned r5_of(uint16_t c) {
  return (c >> 11) & 31u;
}
constexpr unsigned g6_of(uint16_t c) {
  return (c >> 5) & 63u;
}
constexpr unsigned b5_of(uint16_t c) {
  return c & 31u;
}
constexpr uint16_t pack565(unsigned r5, unsigned g6, unsigned b5) {
  return static_cast<uint16_t>(((r5 & 31u) << 11) | ((g6 & 63u) << 5) | (b5 & 31u));
}
constexpr Rgb8 rgb565_to_rgb8(uint16_t c) {
  return {expand5(r5_of(c)), expand6(g6_of(c)), expand5(b5_of(c))};
}

// Row-major, 3 bytes per pixel, no padding.
struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;

  Image8() = default;
  Image8(int w, int h, Rgb8 fill = {});
  Rgb8 get(int x, int y) const;
  void set(int x, int y, Rgb8 c);  // ignored outside the image
  void fill_rect(int x, int y, int w, int h, Rgb8 c);
};

// The image of w × h RGB565 pixels (row-major, stride w), expanded by bit replication.
Image8 image_from_rgb565(const uint16_t* pixels, int w, int h);
inline Image8 image_from_rgb565(const std::vector<uint16_t>& p, int w, int h) {
  return image_from_rgb565(p.data(), w, h);
}

// Copy src into dst with its top-left corner at (x, y), each source pixel as a
// scale × scale block; parts outside dst are dropped.
void blit(Image8& dst, const Image8& src, int x, int y, int scale = 1);

// Text with the stb_easy_font glyphs (about 6 px per character at scale 1, 7 px high plus
// descenders), top-left corner at (x, y). Returns the width drawn, in pixels.
int draw_text(Image8& dst, int x, int y, const std::string& text, Rgb8 colour, int scale = 1);

// Writes a PNG. On failure returns false and sets *error (naming the path).
bool write_png(const std::string& path, const Image8& img, std::string* error);

}  // namespace fixshade::host
