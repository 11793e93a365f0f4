// SPDX-License-Identifier: MIT
// The board under QEMU for the examples (examples/common/board.hpp): the panel's SPI traffic is
// recorded (examples/st7789/spi_capture.hpp) into panel.spi through semihosting, the counter
// counts guest instructions (fw_icount), reports go to the console. The host build writes the
// same file; ctest compares the two byte for byte, and the host tests decode it with a model
// of the panel (examples/st7789/test_st7789.cpp).
#include <cstdint>

#include "board.hpp"
#include "fw.hpp"
#include "spi_capture.hpp"

namespace {

fw::File g_file;
bool g_ok = true;

void out(void*, const uint8_t* bytes, uint32_t size) {
  g_ok = fw::write(g_file, bytes, size) && g_ok;
}

display::SpiCapture g_capture(out, nullptr);

}  // namespace

display::SpiHal board::display_hal() {
  return g_capture.hal();
}
uint32_t board::counter() {
  return fw_icount();
}
void board::report(const char* label, uint32_t value) {
  fw::print_value(label, value);
}

int fw_main() {
  g_file = fw::open_write("panel.spi");
  if (!g_file.ok()) {
    fw::print("example: cannot open panel.spi\n");
    return 1;
  }
  const int result = example_main();
  fw::close(g_file);
  fw::print_value("dma transfers", g_capture.transfers);
  fw::print_value("stack used", fw::stack_used());
  if (!g_ok) {
    fw::print("example: cannot write panel.spi\n");
    return 1;
  }
  return result;
}
