// SPDX-License-Identifier: MIT
// The ST7789 / ILI9341 driver against a model of the panel: the driver's SPI traffic, recorded
// by SpiCapture (a DMA transfer read only when it is waited for), is decoded the way the
// controller executes it — commands on D/C low, their parameters on D/C high, CASET/RASET set
// the window, RAMWR writes big-endian RGB565 pixels row by row through it, nothing counts while
// the chip is deselected — and the panel's RAM must equal a full-frame render of the scene.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "demo_scene.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "spi_capture.hpp"
#include "st7789.hpp"

namespace fs = fixshade;

namespace {

void append(void* record, const uint8_t* bytes, uint32_t size) {
  auto* v = static_cast<std::vector<uint8_t>*>(record);
  v->insert(v->end(), bytes, bytes + size);
}

// The controller as far as the driver uses it: 320 × 480 pixels of RAM (either chip's largest).
struct PanelModel {
  static constexpr int kRamWidth = 320, kRamHeight = 480;
  std::vector<uint16_t> ram = std::vector<uint16_t>(kRamWidth * kRamHeight, 0);
  std::vector<uint8_t> commands;  // every command byte, in order
  std::vector<uint8_t> params;    // parameters of the last command
  uint8_t madctl = 0, colmod = 0;
  int xs = 0, xe = kRamWidth - 1, ys = 0, ye = kRamHeight - 1, x = 0, y = 0;
  int selects = 0, delays_ms = 0;
  bool selected = false, writing = false, odd = false;
  uint8_t high = 0;
  uint32_t pixels_written = 0, bytes_deselected = 0;

  void command(uint8_t c) {
    commands.push_back(c);
    params.clear();
    writing = c == display::kMemoryWrite;
    odd = false;
    if (writing) {
      x = xs;
      y = ys;
    }
  }
  void data(uint8_t b) {
    if (writing) {
      if (!odd) {
        high = b;
        odd = true;
        return;
      }
      odd = false;
      if (x < kRamWidth && y < kRamHeight)
        ram[static_cast<size_t>(y * kRamWidth + x)] = static_cast<uint16_t>(high << 8 | b);
      ++pixels_written;
      if (++x > xe) {
        x = xs;
        if (++y > ye) y = ys;
      }
      return;
    }
    params.push_back(b);
    const uint8_t c = commands.empty() ? 0 : commands.back();
    if (c == display::kColumnAddress && params.size() == 4) {
      xs = params[0] << 8 | params[1];
      xe = params[2] << 8 | params[3];
    } else if (c == display::kRowAddress && params.size() == 4) {
      ys = params[0] << 8 | params[1];
      ye = params[2] << 8 | params[3];
    } else if (c == display::kMemoryAccess && params.size() == 1) {
      madctl = b;
    } else if (c == display::kPixelFormat && params.size() == 1) {
      colmod = b;
    }
  }
  void decode(const std::vector<uint8_t>& rec) {
    size_t i = 0;
    auto u32 = [&] {
      REQUIRE(i + 4 <= rec.size());
      const uint32_t v = rec[i] | rec[i + 1] << 8 | rec[i + 2] << 16 | static_cast<uint32_t>(rec[i + 3]) << 24;
      i += 4;
      return v;
    };
    while (i < rec.size()) {
      const char tag = static_cast<char>(rec[i++]);
      if (tag == 'S') {
        selected = true;
        ++selects;
      } else if (tag == 's') {
        selected = false;
      } else if (tag == 'W') {
        delays_ms += static_cast<int>(u32());
      } else if (tag == 'c' || tag == 'd') {
        const uint32_t n = u32();
        REQUIRE(i + n <= rec.size());
        for (uint32_t k = 0; k < n; ++k, ++i) {
          if (!selected) {
            ++bytes_deselected;
            continue;
          }
          if (tag == 'c')
            command(rec[i]);
          else
            data(rec[i]);
        }
      } else {
        REQUIRE((tag == 'R' || tag == 'r'));
      }
    }
  }
  // The visible w × h area at (ox, oy) of RAM.
  std::vector<uint16_t> visible(int w, int h, int ox, int oy) const {
    std::vector<uint16_t> v;
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) v.push_back(ram[static_cast<size_t>((oy + r) * kRamWidth + ox + c)]);
    return v;
  }
};

std::vector<uint16_t> full_frame(int32_t w, int32_t h, uint32_t frame) {
  std::vector<uint16_t> color(static_cast<size_t>(w * h), demo::kBackground),
      depth(static_cast<size_t>(w * h), fs::kDepthClear);
  fs::Target t;
  t.color = {color.data(), w, h, w};
  t.depth = {depth.data(), w, h, w};
  t.frame_width = w;
  t.frame_height = h;
  fs::Camera cam;
  fs::DrawCall call;
  REQUIRE(demo::make_call(w, h, frame, &cam, &call) == fs::Status::kOk);
  std::vector<fs::PreparedVertex> scratch(demo::kVertices);
  REQUIRE(fs::draw(call, t, scratch.data(), demo::kVertices, nullptr) == fs::Status::kOk);
  return color;
}

// Streams frame `frame` of the demo to the panel in bands of `rows`.
fs::Status stream(display::SpiPanel& panel, const display::PanelConfig& cfg, int32_t rows, uint32_t frame,
                  fs::PixelOrder order = fs::PixelOrder::kBigEndian) {
  std::vector<uint16_t> c0(static_cast<size_t>(cfg.width * rows)), c1(c0.size()), d(c0.size());
  fs::StreamBuffers b;
  b.color[0] = c0.data();
  b.color[1] = c1.data();
  b.depth = d.data();
  b.band_rows = rows;
  fs::Camera cam;
  fs::DrawCall call;
  REQUIRE(demo::make_call(cfg.width, cfg.height, frame, &cam, &call) == fs::Status::kOk);
  std::vector<fs::PreparedVertex> scratch(demo::kVertices);
  fs::Prepared p;
  REQUIRE(fs::prepare(call, cfg.width, cfg.height, scratch.data(), demo::kVertices, &p) == fs::Status::kOk);
  fs::StreamFrame f = panel.frame(demo::kBackground);
  f.order = order;
  return fs::stream_frame(f, &p, 1, b, panel);
}

}  // namespace

TEST_CASE("st7789: the panel's RAM after a streamed frame equals the full-frame render") {
  struct Case {
    display::PanelConfig cfg;
    int32_t rows;
  };
  const Case cases[] = {
      {{display::Controller::kSt7789, 240, 240, 0, 80, display::kMadctlMx | display::kMadctlMy, true}, 40},
      {{display::Controller::kSt7789, 135, 240, 52, 40, 0, true}, 17},
      {{display::Controller::kIli9341, 320, 240, 0, 0, display::kMadctlMv | display::kMadctlBgr, false}, 30},
  };
  for (const Case& c : cases) {
    CAPTURE(c.cfg.width);
    CAPTURE(c.rows);
    std::vector<uint8_t> record;
    display::SpiCapture capture(append, &record);
    display::SpiPanel panel(capture.hal(), c.cfg);
    REQUIRE(panel.init() == fs::Status::kOk);
    for (uint32_t frame = 0; frame < 2; ++frame) REQUIRE(stream(panel, c.cfg, c.rows, frame) == fs::Status::kOk);
    PanelModel model;
    model.decode(record);
    CHECK(model.visible(c.cfg.width, c.cfg.height, c.cfg.x_offset, c.cfg.y_offset) ==
          full_frame(c.cfg.width, c.cfg.height, 1));
    CHECK(model.pixels_written == static_cast<uint32_t>(2 * c.cfg.width * c.cfg.height));
    CHECK(model.bytes_deselected == 0);
    CHECK(!model.selected);  // released after each frame's last band
    CHECK(model.colmod == display::kRgb565);
    CHECK(model.madctl == c.cfg.madctl);
    const int bands = (c.cfg.height + c.rows - 1) / c.rows;
    CHECK(capture.transfers == static_cast<uint32_t>(2 * bands));  // one DMA transfer per band
    // init() then per frame one window and one RAM write.
    std::vector<uint8_t> want = {display::kSoftwareReset,
                                 display::kSleepOut,
                                 display::kPixelFormat,
                                 display::kMemoryAccess,
                                 c.cfg.invert ? display::kInversionOn : display::kInversionOff,
                                 display::kNormalMode,
                                 display::kDisplayOn};
    for (int frame = 0; frame < 2; ++frame)
      want.insert(want.end(), {display::kColumnAddress, display::kRowAddress, display::kMemoryWrite});
    CHECK(model.commands == want);
    CHECK(model.delays_ms >= 240);  // the datasheets' waits after reset and sleep out
  }
}

TEST_CASE("st7789: a frame in native byte order, a band out of sequence, a failed transfer") {
  const display::PanelConfig cfg = {display::Controller::kSt7789, 240, 240, 0, 0, 0, true};
  std::vector<uint8_t> record;
  display::SpiCapture capture(append, &record);
  display::SpiPanel panel(capture.hal(), cfg);
  // Before init(): nothing is sent.
  CHECK(stream(panel, cfg, 40, 0) == fs::Status::kSinkFailed);
  CHECK(record.empty());
  REQUIRE(panel.init() == fs::Status::kOk);
  const size_t after_init = record.size();
  CHECK(stream(panel, cfg, 40, 0, fs::PixelOrder::kNative) == fs::Status::kBadBuffer);
  CHECK(record.size() == after_init);  // refused before the window was opened

  fs::Band band;
  std::vector<uint16_t> px(240 * 8, 0);
  band.pixels = px.data();
  band.width = 240;
  band.rows = 8;
  band.order = fs::PixelOrder::kBigEndian;
  band.index = 1;  // a second band without a first
  band.y = 8;
  CHECK(panel.ship(band) == fs::Status::kBufferMismatch);
  band.width = 200;
  band.index = 0;
  band.y = 0;
  CHECK(panel.ship(band) == fs::Status::kBadBuffer);

  capture.fail_next_dma = true;
  CHECK(stream(panel, cfg, 40, 0) == fs::Status::kSinkFailed);
  PanelModel model;
  model.decode(record);
  CHECK(!model.selected);  // a failed transfer releases the chip select
  // The next frame starts afresh.
  CHECK(stream(panel, cfg, 40, 0) == fs::Status::kOk);
}

TEST_CASE("st7789: an incomplete HAL or a panel size the controllers do not have is refused") {
  std::vector<uint8_t> record;
  display::SpiCapture capture(append, &record);
  display::SpiHal hal = capture.hal();
  hal.dma_wait = nullptr;
  display::SpiPanel no_dma(hal, display::PanelConfig{});
  CHECK(no_dma.init() == fs::Status::kSinkFailed);
  display::PanelConfig too_wide;
  too_wide.width = 400;
  display::SpiPanel wide(capture.hal(), too_wide);
  CHECK(wide.init() == fs::Status::kBadBuffer);
  CHECK(record.empty());
  hal = capture.hal();
  hal.set_reset = nullptr;  // RESX tied to the MCU's reset: allowed
  display::SpiPanel no_reset(hal, display::PanelConfig{});
  CHECK(no_reset.init() == fs::Status::kOk);
}
