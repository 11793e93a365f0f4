// SPDX-License-Identifier: MIT
// The SSD0323 OLED controller's pixel format (a 128×64 panel, 4-bit grey, two pixels per byte,
// the left pixel in the high nibble) and the conversion of fixshade's RGB565 to it, shared by
// the firmware program that drives the panel (oled.cpp) and its host build, which writes the
// image QEMU's screendump of the panel must equal.
#pragma once

#include <cstdint>

namespace ssd0323 {

inline constexpr int32_t kWidth = 128;
inline constexpr int32_t kHeight = 64;
inline constexpr int32_t kBytesPerRow = kWidth / 2;
// QEMU's screendump of the panel: every pixel magnified 4×, grey level g shown as 17·g in each
// of R, G and B (hw/display/ssd0323.c for a 24/32-bit console).
inline constexpr int32_t kMagnify = 4;
inline constexpr int32_t kScreenWidth = kWidth * kMagnify;
inline constexpr int32_t kScreenHeight = kHeight * kMagnify;
inline constexpr uint8_t screen_level(uint8_t grey4) {
  return static_cast<uint8_t>(grey4 * 17);
}

// Commands (SSD0323 datasheet; each with its argument bytes, sent with D/C low).
inline constexpr uint8_t kSetColumn = 0x15;  // start, end: column pairs 0..63
inline constexpr uint8_t kSetRow = 0x75;     // start, end: rows 0..79
inline constexpr uint8_t kContrast = 0x81;
inline constexpr uint8_t kHalfCurrent = 0x85;
inline constexpr uint8_t kRemap = 0xA0;  // bit 2: vertical address increment (not used: horizontal)
inline constexpr uint8_t kStartLine = 0xA1;
inline constexpr uint8_t kOffset = 0xA2;
inline constexpr uint8_t kNormalDisplay = 0xA4;
inline constexpr uint8_t kMultiplex = 0xA8;
inline constexpr uint8_t kPhaseLength = 0xB1;
inline constexpr uint8_t kRowPeriod = 0xB2;
inline constexpr uint8_t kClock = 0xB3;
inline constexpr uint8_t kGreyTable = 0xB8;  // 8 bytes
inline constexpr uint8_t kPrecharge = 0xBC;
inline constexpr uint8_t kVcomh = 0xBE;
inline constexpr uint8_t kVsl = 0xBF;
inline constexpr uint8_t kDisplayOff = 0xAE;
inline constexpr uint8_t kDisplayOn = 0xAF;

// RGB565 to the panel's 4-bit grey: each channel expanded to 8 bits with rounding
// (round(c·255/31), round(c·255/63)), luma Y = round((77·R + 150·G + 29·B) / 256) (BT.601
// weights in 1/256, summing to 256, so Y ∈ [0, 255]), then round(Y·15/255) ∈ [0, 15]. Exact
// integer arithmetic: the same on every target.
constexpr uint8_t grey4(uint16_t rgb565) {
  const uint32_t r5 = rgb565 >> 11, g6 = (rgb565 >> 5) & 63u, b5 = rgb565 & 31u;
  const uint32_t r = (r5 * 255 + 15) / 31, g = (g6 * 255 + 31) / 63, b = (b5 * 255 + 15) / 31;
  const uint32_t y = (77 * r + 150 * g + 29 * b + 128) >> 8;
  return static_cast<uint8_t>((y * 15 + 127) / 255);
}
static_assert(grey4(0x0000) == 0 && grey4(0xFFFF) == 15);
static_assert(grey4(0xF800) == 5 && grey4(0x07E0) == 9 && grey4(0x001F) == 2);  // 77, 150, 29 of 255

// Packs a row of kWidth RGB565 pixels into kBytesPerRow bytes of panel RAM.
inline void pack_row(const uint16_t* rgb565, uint8_t* out) {
  for (int32_t x = 0; x < kBytesPerRow; ++x)
    out[x] = static_cast<uint8_t>((grey4(rgb565[2 * x]) << 4) | grey4(rgb565[2 * x + 1]));
}

}  // namespace ssd0323
