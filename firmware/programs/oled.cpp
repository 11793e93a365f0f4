// SPDX-License-Identifier: MIT
// A bundled scene on a real display controller: the LM3S6965EVB's SSD0323 OLED (128×64, 4-bit
// grey) on the Stellaris SSI0, as QEMU's lm3s6965evb models it.
//
// The scene (FW_SCENE, a tools/scene2header header) is drawn at the panel's 128×64 with the
// scene's camera, its projection narrowed to the panel's 2:1 (the horizontal field of view
// kept), band by band with fixshade::stream_draws() into a ping-pong pair of 128×8 bands. The
// sink converts each finished band to the panel's grey (ssd0323.hpp), sets the controller's
// column and row window to the band and sends the band's bytes, D/C high. Then the program
// prints "fw: frame sent" and sleeps, so the test (tools/qemu-screendump) can take a
// screendump through the QEMU monitor, which must equal oled.ppm, the image the host build of
// this program writes from the same render and the same conversion.
//
// Wiring (QEMU hw/arm/stellaris.c, as on the board): SSI0 at 0x40008000 (a PL022) carries
// clock and data to the controller; GPIO C7 is its D/C line (low: command, high: data);
// GPIO D0 is the SD card's chip select on the same bus, driven high so the card is deselected
// (QEMU routes SSI0 to the OLED while it is high).
#include <cstdint>

#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "fw.hpp"
#include "ssd0323.hpp"

#define FW_STR2(x) #x
#define FW_STR(x) FW_STR2(x)
#include FW_STR(FW_SCENE.hpp)

namespace fs = fixshade;
namespace sc = FW_SCENE;

namespace {

constexpr int32_t kBandRows = 8;
fs::StreamStorage<ssd0323::kWidth, kBandRows> g_bands;
fs::PreparedVertex g_scratch[sc::kMaxVertices];
fs::Prepared g_work;
fs::DrawCall g_calls[sc::kDrawCount];
fs::Camera g_camera;

#if defined(__arm__)

// The Stellaris SSI0 and GPIO, register by register (LM3S6965 datasheet).
template <typename T = uint32_t>
volatile T& reg(uintptr_t address) {
  return *reinterpret_cast<volatile T*>(address);
}
constexpr uintptr_t kSysctlRcgc1 = 0x400FE104;  // bit 4: SSI0 clock
constexpr uintptr_t kSysctlRcgc2 = 0x400FE108;  // bits 0, 2, 3: GPIO A, C, D clocks
constexpr uintptr_t kGpioA = 0x40004000, kGpioC = 0x40006000, kGpioD = 0x40007000;
constexpr uintptr_t kGpioDir = 0x400, kGpioAfsel = 0x420, kGpioDen = 0x51C;
// GPIODATA: address bits 9..2 mask the bits a write changes.
constexpr uintptr_t gpio_data(uintptr_t port, uint32_t bits) {
  return port + (bits << 2);
}
constexpr uint32_t kPinDc = 1u << 7;    // GPIO C7
constexpr uint32_t kPinSdCs = 1u << 0;  // GPIO D0
constexpr uint32_t kPinsSsi = 0x2C;     // GPIO A2 clock, A3 frame (the OLED's select), A5 data out
constexpr uintptr_t kSsi0 = 0x40008000;
constexpr uintptr_t kSsiCr0 = kSsi0 + 0x00, kSsiCr1 = kSsi0 + 0x04, kSsiDr = kSsi0 + 0x08, kSsiSr = kSsi0 + 0x0C,
                    kSsiCpsr = kSsi0 + 0x10;
constexpr uint32_t kSrTfe = 1u << 0, kSrTnf = 1u << 1, kSrRne = 1u << 2, kSrBsy = 1u << 4;
constexpr uint32_t kCr1Sse = 1u << 1;

// Every byte sent clocks one in; the receive FIFO (8 entries) must be drained or the
// transmitter stops.
void drain_rx() {
  while ((reg(kSsiSr) & kSrRne) != 0) {
    const uint32_t received = reg(kSsiDr);
    (void)received;
  }
}
void wait_idle() {
  while ((reg(kSsiSr) & (kSrTfe | kSrBsy)) != kSrTfe) drain_rx();
  drain_rx();
}
void send(const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) {
    while ((reg(kSsiSr) & kSrTnf) == 0) drain_rx();
    reg(kSsiDr) = bytes[i];
    drain_rx();
  }
}
// D/C changes only once the bytes before it have left the shift register.
void set_data_mode(bool data) {
  wait_idle();
  reg(gpio_data(kGpioC, kPinDc)) = data ? kPinDc : 0;
}
void command(const uint8_t* bytes, uint32_t n) {
  set_data_mode(false);
  send(bytes, n);
}

void panel_init() {
  reg(kSysctlRcgc1) = reg(kSysctlRcgc1) | (1u << 4);
  reg(kSysctlRcgc2) = reg(kSysctlRcgc2) | 0xDu;
  reg(kGpioA + kGpioAfsel) = reg(kGpioA + kGpioAfsel) | kPinsSsi;
  reg(kGpioA + kGpioDen) = reg(kGpioA + kGpioDen) | kPinsSsi;
  reg(kGpioC + kGpioDir) = reg(kGpioC + kGpioDir) | kPinDc;
  reg(kGpioC + kGpioDen) = reg(kGpioC + kGpioDen) | kPinDc;
  reg(kGpioD + kGpioDir) = reg(kGpioD + kGpioDir) | kPinSdCs;
  reg(kGpioD + kGpioDen) = reg(kGpioD + kGpioDen) | kPinSdCs;
  reg(gpio_data(kGpioD, kPinSdCs)) = kPinSdCs;
  // SSI0: master, Motorola SPI mode 3 (SPO = SPH = 1), 8-bit frames, clock = system clock / 2
  // (CPSR 2, SCR 0). QEMU models neither clock polarity nor timing: check them against the
  // controller's datasheet on hardware.
  reg(kSsiCr1) = 0;
  reg(kSsiCpsr) = 2;
  reg(kSsiCr0) = (1u << 7) | (1u << 6) | 7u;
  reg(kSsiCr1) = kCr1Sse;
  // Contrast, current, remap, offset and timing values are typical SSD0323 settings for this
  // panel; QEMU's model uses only the address window and the increment direction (remap bit 2),
  // so those are what the screendump checks.
  // One command and its arguments per line.
  // clang-format off
  static const uint8_t kInit[] = {
      ssd0323::kDisplayOff,
      ssd0323::kSetColumn, 0, ssd0323::kBytesPerRow - 1,
      ssd0323::kSetRow, 0, ssd0323::kHeight - 1,
      ssd0323::kContrast, 0x73,
      ssd0323::kHalfCurrent,
      ssd0323::kRemap, 0x50,  // bit 2 clear: horizontal address increment
      ssd0323::kStartLine, 0,
      ssd0323::kOffset, 0x4C,
      ssd0323::kNormalDisplay,
      ssd0323::kMultiplex, ssd0323::kHeight - 1,
      ssd0323::kPhaseLength, 0x22,
      ssd0323::kRowPeriod, 0x46,
      ssd0323::kClock, 0x41,
      ssd0323::kGreyTable, 0x01, 0x11, 0x22, 0x32, 0x43, 0x54, 0x65, 0x76,  // linear ramp
      ssd0323::kPrecharge, 0x0F,
      ssd0323::kVcomh, 0x0F,
      ssd0323::kVsl, 0x0B,
      ssd0323::kDisplayOn,
  };
  // clang-format on

  command(kInit, sizeof kInit);
}

// Sends rows [y, y + rows) of panel RAM: the window first, then the bytes in data mode.
bool panel_write(int32_t y, int32_t rows, const uint8_t* bytes) {
  const uint8_t window[6] = {ssd0323::kSetColumn,       0,
                             ssd0323::kBytesPerRow - 1, ssd0323::kSetRow,
                             static_cast<uint8_t>(y),   static_cast<uint8_t>(y + rows - 1)};
  command(window, sizeof window);
  set_data_mode(true);
  send(bytes, static_cast<uint32_t>(rows * ssd0323::kBytesPerRow));
  return true;
}

bool panel_finish() {
  wait_idle();
  return true;
}

#else  // host: the panel's RAM as an image, written as the screendump QEMU would take

uint8_t g_panel[ssd0323::kHeight][ssd0323::kBytesPerRow];

void panel_init() {}

bool panel_write(int32_t y, int32_t rows, const uint8_t* bytes) {
  for (int32_t r = 0; r < rows; ++r)
    for (int32_t x = 0; x < ssd0323::kBytesPerRow; ++x) g_panel[y + r][x] = bytes[r * ssd0323::kBytesPerRow + x];
  return true;
}

// oled.ppm: binary PPM (P6), kScreenWidth × kScreenHeight, maxval 255.
bool panel_finish() {
  const fw::File f = fw::open_write("oled.ppm");
  const char header[] = "P6\n512 256\n255\n";
  static_assert(ssd0323::kScreenWidth == 512 && ssd0323::kScreenHeight == 256);
  bool ok = fw::write(f, header, sizeof header - 1);
  uint8_t line[ssd0323::kScreenWidth * 3];
  for (int32_t y = 0; y < ssd0323::kHeight; ++y) {
    for (int32_t x = 0; x < ssd0323::kWidth; ++x) {
      const uint8_t byte = g_panel[y][x / 2];
      const uint8_t level = ssd0323::screen_level(static_cast<uint8_t>(x % 2 == 0 ? byte >> 4 : byte & 15));
      for (int32_t k = 0; k < ssd0323::kMagnify * 3; ++k) line[(x * ssd0323::kMagnify) * 3 + k] = level;
    }
    for (int32_t k = 0; k < ssd0323::kMagnify; ++k) ok = fw::write(f, line, sizeof line) && ok;
  }
  fw::close(f);
  return ok && f.ok();
}

#endif

// Converts each finished band to panel grey and sends it. The panel bytes have their own small
// buffer, so the colour band is free again when ship() returns (wait() has nothing to wait for).
class PanelSink : public fs::BandSink {
 public:
  fs::Status ship(const fs::Band& band) override {
    for (int32_t r = 0; r < band.rows; ++r)
      ssd0323::pack_row(band.pixels + r * band.width, bytes_ + r * ssd0323::kBytesPerRow);
    ++bands;
    return panel_write(band.y, band.rows, bytes_) ? fs::Status::kOk : fs::Status::kSinkFailed;
  }
  fs::Status wait() override { return fs::Status::kOk; }
  uint32_t bands = 0;

 private:
  uint8_t bytes_[kBandRows * ssd0323::kBytesPerRow];
};

}  // namespace

int fw_main() {
  // The scene's camera for a 2:1 panel: projection row 1 scaled so that the vertical scale is
  // the horizontal one times width/height (perspective() does the same for the scene's size).
  g_camera = sc::kCamera;
  g_camera.projection.m[1][1] =
      fs::Q16_16::from_raw(g_camera.projection.m[0][0].raw() * ssd0323::kWidth / ssd0323::kHeight);
  for (uint32_t i = 0; i < sc::kDrawCount; ++i) {
    g_calls[i] = sc::kDraws[i];
    g_calls[i].camera = &g_camera;
  }
  panel_init();
  PanelSink sink;
  fs::StreamFrame frame;
  frame.width = ssd0323::kWidth;
  frame.height = ssd0323::kHeight;
  frame.clear_color = sc::kClearColor;
  fs::DrawStats stats;
  const fs::Status s = fs::stream_draws(frame, g_calls, sc::kDrawCount, g_scratch, sc::kMaxVertices, &g_work,
                                        g_bands.buffers(), sink, &stats);
  if (s != fs::Status::kOk) {
    fw::print("oled: stream_draws failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
  if (!panel_finish()) {
    fw::print("oled: cannot finish the frame\n");
    return 1;
  }
  fw::print("scene ");
  fw::print(sc::kName);
  fw::print("\n");
  fw::print_value("bands", sink.bands);
  fw::print_value("pixels_covered", stats.pixels_covered);
  fw::print_value("stack used", fw::stack_used());
#if defined(__arm__)
  fw::print("fw: frame sent\n");
  for (;;) asm volatile("wfi");  // until the test has taken its screendump and quits QEMU
#else
  return 0;
#endif
}
