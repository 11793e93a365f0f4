// SPDX-License-Identifier: MIT
// examples/st7789/st7789.hpp — an ST7789 / ILI9341 SPI panel as a fixshade::BandSink: each
// finished band goes out by DMA while the next one is drawn (fixshade/stream.hpp).
//
//   display::SpiPanel panel(board_hal, config);
//   if (panel.init() != fixshade::Status::kOk) ...;
//   fixshade::stream_frame(panel.frame(clear), prepared, count, buffers, panel);  // every frame
//
// Both controllers take the same commands for this (MIPI DCS: CASET, RASET, RAMWR, COLMOD,
// MADCTL) and 16-bit RGB565 pixels high byte first over 8-bit SPI, so frames are streamed
// with PixelOrder::kBigEndian (frame() sets it). Band 0 opens the frame's window (CASET, RASET,
// RAMWR); every band is then one DMA transfer continuing the RAM write, the controller's
// address counter moving on row by row, so a frame costs one window setup and one transfer per
// band. The chip select stays asserted for the frame and is released once the last band's
// transfer has ended.
#pragma once

#include <cstdint>

#include "fixshade/status.hpp"
#include "fixshade/stream.hpp"
#include "spi_hal.hpp"

namespace display {

enum class Controller : uint8_t { kSt7789, kIli9341 };

// MIPI DCS commands both controllers implement (datasheets: ST7789V §9.1, ILI9341 §8.2).
inline constexpr uint8_t kSoftwareReset = 0x01;
inline constexpr uint8_t kSleepOut = 0x11;
inline constexpr uint8_t kNormalMode = 0x13;
inline constexpr uint8_t kInversionOff = 0x20;
inline constexpr uint8_t kInversionOn = 0x21;
inline constexpr uint8_t kDisplayOn = 0x29;
inline constexpr uint8_t kColumnAddress = 0x2A;  // CASET: x start, x end, 16 bits each, big-endian
inline constexpr uint8_t kRowAddress = 0x2B;     // RASET: y start, y end
inline constexpr uint8_t kMemoryWrite = 0x2C;    // RAMWR: pixel data follows
inline constexpr uint8_t kMemoryAccess = 0x36;   // MADCTL: MY MX MV ML BGR MH
inline constexpr uint8_t kPixelFormat = 0x3A;    // COLMOD
inline constexpr uint8_t kRgb565 = 0x55;         // COLMOD value: 16 bits per pixel
// MADCTL bits.
inline constexpr uint8_t kMadctlMy = 0x80, kMadctlMx = 0x40, kMadctlMv = 0x20, kMadctlBgr = 0x08;

struct PanelConfig {
  Controller controller = Controller::kSt7789;
  int32_t width = 240;  // the frame as the panel shows it (after MADCTL's row/column exchange)
  int32_t height = 240;
  // Where the visible area starts in controller RAM (ST7789 is 240×320 inside: a 240×240
  // module rotated by 180° shows rows 80..319; 135×240 modules start at 52, 40).
  int32_t x_offset = 0;
  int32_t y_offset = 0;
  uint8_t madctl = 0;   // rotation and mirroring (MY, MX, MV) and colour order (BGR)
  bool invert = false;  // INVON: most ST7789 IPS modules need it, ILI9341 modules do not
};

class SpiPanel final : public fixshade::BandSink {
 public:
  SpiPanel(const SpiHal& hal, const PanelConfig& config) : hal_(hal), config_(config) {}

  // Hardware reset (if set_reset is wired), software reset, sleep out, RGB565, MADCTL,
  // inversion, normal mode, display on: about 250 ms, mostly the datasheets' waits after
  // reset and sleep out. kSinkFailed when the HAL is incomplete; kBadBuffer when the panel
  // size is outside [1, 320] × [1, 480] or an offset is negative.
  [[nodiscard]] fixshade::Status init();

  // The StreamFrame for this panel: its size, big-endian pixels, the clear colour (RGB565).
  fixshade::StreamFrame frame(uint16_t clear_color = 0) const;

  // BandSink. ship(): kBadBuffer for a band in native order or not as wide as the panel,
  // kBufferMismatch for a band that does not continue the previous one (bands must come top
  // to bottom, band 0 first); kSinkFailed before init(). wait(): kSinkFailed when the DMA
  // transfer failed.
  [[nodiscard]] fixshade::Status ship(const fixshade::Band& band) override;
  [[nodiscard]] fixshade::Status wait() override;

 private:
  void command(uint8_t cmd, const uint8_t* params = nullptr, uint32_t count = 0);
  void window(int32_t x0, int32_t y0, int32_t x1, int32_t y1);

  SpiHal hal_;
  PanelConfig config_;
  bool ready_ = false;
  bool in_flight_ = false;   // a band's DMA transfer not yet waited for
  bool frame_done_ = false;  // the band in flight is the frame's last
  int32_t next_y_ = 0;       // the row the next band must start at
};

}  // namespace display
