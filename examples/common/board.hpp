// SPDX-License-Identifier: MIT
// examples/common/board.hpp — what an example needs from its board besides the library: the
// display's SPI HAL (examples/st7789/spi_hal.hpp), a counter to time frames, and a line of
// text out. A board file implements these three; the examples call nothing else.
//
// Under QEMU (firmware/programs/example_board.cpp, what CI runs) the HAL records the panel's
// traffic to a file, the counter counts guest instructions and text goes to semihosting.
// On a real board: the HAL on its SPI + DMA (Pico SDK spi_write_blocking / dma_channel_*,
// STM32 HAL_SPI_Transmit / HAL_SPI_Transmit_DMA, Teensy SPI.transfer + DMAChannel), the
// counter on DWT->CYCCNT (M3, M4, M7) or SysTick (M0+), text to a UART.
#pragma once

#include <cstdint>

#include "spi_hal.hpp"

namespace board {

display::SpiHal display_hal();
// A free-running counter: core cycles on hardware, instructions under QEMU.
uint32_t counter();
// "<label> <value>\n" wherever the board prints.
void report(const char* label, uint32_t value);

}  // namespace board

// Each example defines it; the board's main (or reset handler) calls it. Returns 0 on success.
int example_main();
