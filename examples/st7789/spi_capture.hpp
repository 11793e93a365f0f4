// SPDX-License-Identifier: MIT
// examples/st7789/spi_capture.hpp — an SpiHal that sends nothing and records everything: the
// bytes on the wire with their D/C level, chip select, reset and delays, in order. For tests
// (a host-side model of the panel decodes the record) and for runs under QEMU, where the
// record goes to a file through semihosting and must equal the host's byte for byte.
//
// A DMA transfer is recorded when dma_wait() is called, from the buffer as it is then, the way
// a real DMA engine reads memory while the CPU goes on: a buffer the driver reused before
// waiting shows up as wrong pixels.
//
// Record format: a sequence of entries, each a one-byte tag and then
//   'c' / 'd'  u32 n, n bytes   bytes sent with D/C low (commands) / high (parameters, pixels)
//   'S' / 's'                   chip select asserted / released
//   'R' / 'r'                   reset asserted / released
//   'W'        u32 ms           a delay
// (u32: 4 bytes, little-endian). Writes and DMA transfers are recorded alike.
#pragma once

#include <cstdint>

#include "spi_hal.hpp"

namespace display {

class SpiCapture {
 public:
  // out(context, bytes, n) receives the record as it grows.
  using Out = void (*)(void* context, const uint8_t* bytes, uint32_t size);
  SpiCapture(Out out, void* out_context) : out_(out), out_context_(out_context) {}

  SpiHal hal();
  uint32_t transfers = 0;      // DMA transfers started
  bool fail_next_dma = false;  // tests: the next dma_wait() reports a failed transfer

 private:
  static void set_dc(void* self, bool data);
  static void set_cs(void* self, bool selected);
  static void set_reset(void* self, bool active);
  static void delay_ms(void* self, uint32_t ms);
  static void write(void* self, const uint8_t* bytes, uint32_t size);
  static void dma_start(void* self, const uint8_t* bytes, uint32_t size);
  static bool dma_wait(void* self);
  void tag(char t);
  void u32(uint32_t v);
  void chunk(const uint8_t* bytes, uint32_t size);

  Out out_;
  void* out_context_;
  bool dc_ = false;
  const uint8_t* dma_bytes_ = nullptr;
  uint32_t dma_size_ = 0;
};

}  // namespace display
