// SPDX-License-Identifier: MIT
// examples/st7789/st7789.cpp — ST7789 / ILI9341 over SPI with DMA (st7789.hpp).
#include "st7789.hpp"

namespace display {

namespace fs = fixshade;

void SpiPanel::command(uint8_t cmd, const uint8_t* params, uint32_t count) {
  hal_.set_dc(hal_.context, false);
  hal_.write(hal_.context, &cmd, 1);
  if (count == 0) return;
  hal_.set_dc(hal_.context, true);
  hal_.write(hal_.context, params, count);
}

void SpiPanel::window(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  auto be16 = [](int32_t v, uint8_t* out) {
    out[0] = static_cast<uint8_t>(v >> 8);
    out[1] = static_cast<uint8_t>(v & 0xFF);
  };
  uint8_t columns[4], rows[4];
  be16(x0 + config_.x_offset, columns);
  be16(x1 + config_.x_offset, columns + 2);
  be16(y0 + config_.y_offset, rows);
  be16(y1 + config_.y_offset, rows + 2);
  command(kColumnAddress, columns, 4);
  command(kRowAddress, rows, 4);
}

fs::Status SpiPanel::init() {
  ready_ = false;
  if (!hal_.complete()) return fs::Status::kSinkFailed;
  if (config_.width < 1 || config_.width > 320 || config_.height < 1 || config_.height > 480 || config_.x_offset < 0 ||
      config_.y_offset < 0)
    return fs::Status::kBadBuffer;
  hal_.set_cs(hal_.context, false);
  if (hal_.set_reset != nullptr) {  // RESX low ≥ 10 µs, then 120 ms before commands
    hal_.set_reset(hal_.context, true);
    hal_.delay_ms(hal_.context, 1);
    hal_.set_reset(hal_.context, false);
    hal_.delay_ms(hal_.context, 120);
  }
  hal_.set_cs(hal_.context, true);
  command(kSoftwareReset);
  hal_.delay_ms(hal_.context, 120);  // both datasheets: 120 ms after a reset before sleep out
  command(kSleepOut);
  hal_.delay_ms(hal_.context, 120);  // booster and regulators settle
  const uint8_t format = kRgb565;
  command(kPixelFormat, &format, 1);
  command(kMemoryAccess, &config_.madctl, 1);
  command(config_.invert ? kInversionOn : kInversionOff);
  command(kNormalMode);
  command(kDisplayOn);
  hal_.set_cs(hal_.context, false);
  ready_ = true;
  in_flight_ = false;
  next_y_ = 0;
  return fs::Status::kOk;
}

fs::StreamFrame SpiPanel::frame(uint16_t clear_color) const {
  fs::StreamFrame f;
  f.width = config_.width;
  f.height = config_.height;
  f.clear_color = clear_color;
  f.order = fs::PixelOrder::kBigEndian;
  return f;
}

fs::Status SpiPanel::ship(const fs::Band& band) {
  if (!ready_) return fs::Status::kSinkFailed;
  if (band.order != fs::PixelOrder::kBigEndian || band.width != config_.width) return fs::Status::kBadBuffer;
  if (band.y != (band.index == 0 ? 0 : next_y_) || band.rows < 1 || band.y + band.rows > config_.height)
    return fs::Status::kBufferMismatch;
  if (in_flight_ && wait() != fs::Status::kOk) return fs::Status::kSinkFailed;
  if (band.index == 0) {  // a new frame: the whole panel as the window, then the RAM write
    hal_.set_cs(hal_.context, true);
    window(0, 0, config_.width - 1, config_.height - 1);
    command(kMemoryWrite);
    hal_.set_dc(hal_.context, true);
  }
  hal_.dma_start(hal_.context, band.bytes(), band.size_bytes());
  in_flight_ = true;
  frame_done_ = band.last(config_.height);
  next_y_ = band.y + band.rows;
  return fs::Status::kOk;
}

fs::Status SpiPanel::wait() {
  if (!in_flight_) return fs::Status::kOk;
  in_flight_ = false;
  const bool ok = hal_.dma_wait(hal_.context);
  if (frame_done_ || !ok) {
    hal_.set_cs(hal_.context, false);
    next_y_ = 0;
  }
  return ok ? fs::Status::kOk : fs::Status::kSinkFailed;
}

}  // namespace display
