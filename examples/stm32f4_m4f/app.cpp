// SPDX-License-Identifier: MIT
// examples/stm32f4_m4f — an STM32F4-class board (STM32F407): Cortex-M4F at 168 MHz, 128 KiB of
// SRAM (+ 64 KiB CCM, which DMA cannot reach), a 320×240 ILI9341 module in landscape on SPI1
// at 42 MHz (APB2 / 2), fed by DMA2.
//
// RAM: bands of 320 × 30 rows, two colour + one depth (56.3 KiB: eight bands per frame), vertex
// scratch for the sphere's 482 vertices (28.2 KiB), one Prepared (~1 KiB). The colour bands must
// sit in the 128 KiB SRAM (DMA-reachable); depth, scratch and Prepared may go to CCM.
#include <cstdint>

#include "board.hpp"
#include "demo_loop.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "st7789.hpp"

namespace {

constexpr uint32_t kCoreHz = 168'000'000;
// Landscape: MADCTL row/column exchange; ILI9341 modules are BGR.
constexpr display::PanelConfig kPanel = {
    display::Controller::kIli9341, 320, 240, 0, 0, display::kMadctlMv | display::kMadctlBgr, /*invert*/ false};
fixshade::StreamStorage<320, 30> g_bands;
fixshade::PreparedVertex g_scratch[demo::kVertices];
fixshade::Prepared g_prepared;

}  // namespace

int example_main() {
  board::report("core clock Hz", kCoreHz);
  return demo::run_frames(kPanel, g_bands, g_scratch, &g_prepared, 2);
}
