// SPDX-License-Identifier: MIT
// examples/st7789/spi_capture.cpp — the recording SpiHal (spi_capture.hpp).
#include "spi_capture.hpp"

namespace display {

namespace {
SpiCapture& self_of(void* p) {
  return *static_cast<SpiCapture*>(p);
}
}  // namespace

SpiHal SpiCapture::hal() {
  SpiHal h;
  h.context = this;
  h.set_dc = &SpiCapture::set_dc;
  h.set_cs = &SpiCapture::set_cs;
  h.set_reset = &SpiCapture::set_reset;
  h.delay_ms = &SpiCapture::delay_ms;
  h.write = &SpiCapture::write;
  h.dma_start = &SpiCapture::dma_start;
  h.dma_wait = &SpiCapture::dma_wait;
  return h;
}

void SpiCapture::tag(char t) {
  const uint8_t b = static_cast<uint8_t>(t);
  out_(out_context_, &b, 1);
}

void SpiCapture::u32(uint32_t v) {
  const uint8_t b[4] = {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v >> 16),
                        static_cast<uint8_t>(v >> 24)};
  out_(out_context_, b, 4);
}

void SpiCapture::chunk(const uint8_t* bytes, uint32_t size) {
  tag(dc_ ? 'd' : 'c');
  u32(size);
  out_(out_context_, bytes, size);
}

void SpiCapture::set_dc(void* self, bool data) {
  self_of(self).dc_ = data;
}
void SpiCapture::set_cs(void* self, bool selected) {
  self_of(self).tag(selected ? 'S' : 's');
}
void SpiCapture::set_reset(void* self, bool active) {
  self_of(self).tag(active ? 'R' : 'r');
}
void SpiCapture::delay_ms(void* self, uint32_t ms) {
  self_of(self).tag('W');
  self_of(self).u32(ms);
}
void SpiCapture::write(void* self, const uint8_t* bytes, uint32_t size) {
  self_of(self).chunk(bytes, size);
}
void SpiCapture::dma_start(void* self, const uint8_t* bytes, uint32_t size) {
  SpiCapture& s = self_of(self);
  s.dma_bytes_ = bytes;
  s.dma_size_ = size;
  ++s.transfers;
}
bool SpiCapture::dma_wait(void* self) {
  SpiCapture& s = self_of(self);
  if (s.dma_bytes_ == nullptr) return true;
  const bool ok = !s.fail_next_dma;
  s.fail_next_dma = false;
  if (ok) s.chunk(s.dma_bytes_, s.dma_size_);
  s.dma_bytes_ = nullptr;
  return ok;
}

}  // namespace display
