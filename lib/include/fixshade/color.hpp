// SPDX-License-Identifier: MIT
// fixshade/color.hpp — packing a colour to RGB565 (bits 15..11 red, 10..5 green, 4..0 blue, the
// framebuffer's format; buffer.hpp), for clear colours, backgrounds and texels.
//
// Every function is constexpr and exact: no table, no division at run time for the Rgb form.
// For SPI panels that take the high byte first, stream.hpp puts the pixels in that order
// (PixelOrder::kBigEndian for a streamed frame, store_big_endian for any array of pixels).
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/light.hpp"

namespace fixshade {

namespace detail {
// round(k·c) for c in Q16.16 clamped to [0, 1] and k = 31 or 63: floor(k·c + ½), exact (ties,
// at k·c = n + ½, round up). The same rounding as the renderer's undithered pixels.
constexpr uint32_t channel565(Q16_16 c, uint32_t k) {
  const int32_t raw = c.raw();
  const uint32_t clamped = raw < 0 ? 0u : raw > 65536 ? 65536u : static_cast<uint32_t>(raw);
  return (clamped * k + 32768u) >> 16;
}
}  // namespace detail

// RGB565 of a linear colour with channels in Q16.16, 1.0 = full intensity: each channel is
// clamped to [0, 1] (saturating: negative values give 0, values above 1 give the maximum) and
// rounded to nearest, ties up: (round(31·r), round(63·g), round(31·b)). Error ≤ ½ LSB per
// channel for channels in [0, 1]. A pixel the renderer writes for colour c (no dither) is
// rgb565(c).
constexpr uint16_t rgb565(Rgb c) {
  return static_cast<uint16_t>((detail::channel565(c.r, 31) << 11) | (detail::channel565(c.g, 63) << 5) |
                               detail::channel565(c.b, 31));
}

// RGB565 of 8-bit channels (0..255 = [0, 1]): (round(31·r/255), round(63·g/255), round(31·b/255)),
// the nearest RGB565 level to each channel (no value of r, g or b falls on a tie). Error ≤ ½ LSB
// per channel, for all 2^24 inputs.
constexpr uint16_t rgb565_from_rgb8(uint8_t r, uint8_t g, uint8_t b) {
  // round(k·v/255) = floor((2k·v + 255) / 510) (2k·v is even and 255·(2n + 1) odd: never a tie),
  // which equals these multiply-and-shift forms for every v in 0..255 (no division, which
  // ARMv6-M would call a library routine for): k = 31: (249·v + 1014) >> 11, k = 63:
  // (253·v + 505) >> 10.
  const uint32_t r5 = (249u * r + 1014u) >> 11, g6 = (253u * g + 505u) >> 10, b5 = (249u * b + 1014u) >> 11;
  return static_cast<uint16_t>((r5 << 11) | (g6 << 5) | b5);
}

}  // namespace fixshade
