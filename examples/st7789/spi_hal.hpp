// SPDX-License-Identifier: MIT
// examples/st7789/spi_hal.hpp — what a board provides to drive an SPI display panel: a few
// functions on its SPI peripheral, one DMA channel and three GPIO lines. A board file fills an
// SpiHal with its own functions (Pico SDK, STM32 HAL/LL, Teensy SPI + DMAChannel, or registers);
// the driver (st7789.hpp) calls nothing else.
//
// Contract: calls come from one thread; set_dc, set_cs, set_reset and write are only called
// while no DMA transfer is running (the driver calls dma_wait first). SPI mode 0 or 3, 8-bit
// frames, MSB first, as fast as the panel allows (ST7789: 62.5 MHz write cycle, ILI9341:
// 10 MHz nominal, commonly run at 40 MHz or more).
#pragma once

#include <cstdint>

namespace display {

struct SpiHal {
  void* context = nullptr;  // passed to every call: the board's SPI/DMA state
  // D/C line: false = the next bytes are a command, true = parameters or pixel data.
  void (*set_dc)(void* context, bool data) = nullptr;
  // Chip select: true = the panel is selected (CS low on the wire).
  void (*set_cs)(void* context, bool selected) = nullptr;
  // Reset line: true = held in reset (RESX low). May be null when RESX is tied to the MCU reset.
  void (*set_reset)(void* context, bool active) = nullptr;
  void (*delay_ms)(void* context, uint32_t ms) = nullptr;
  // Sends size bytes and returns when they have left the SPI shift register (commands,
  // parameters: a few bytes, blocking).
  void (*write)(void* context, const uint8_t* bytes, uint32_t size) = nullptr;
  // Starts sending size bytes by DMA and returns at once. bytes stay untouched, and no other
  // call but dma_wait is made, until dma_wait returns.
  void (*dma_start)(void* context, const uint8_t* bytes, uint32_t size) = nullptr;
  // Returns when the transfer dma_start began has ended (its last byte left the shift
  // register). Returns at once when none is running. False: the transfer failed.
  bool (*dma_wait)(void* context) = nullptr;

  bool complete() const {
    return set_dc != nullptr && set_cs != nullptr && delay_ms != nullptr && write != nullptr && dma_start != nullptr &&
           dma_wait != nullptr;
  }
};

}  // namespace display
