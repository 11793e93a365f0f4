// SPDX-License-Identifier: MIT
// The per-triangle pipeline (internal/raster.hpp): one triangle loop for every mode, which makes
// the mode's per-triangle choices (lighting, drawing) at run time; the span passes are compiled
// per mode.
#include "fixshade/internal/raster.hpp"

#include <type_traits>

#include "fixshade/internal/clip.hpp"
#include "fixshade/internal/imath.hpp"

#if defined(__SSE2__) && !defined(FIXSHADE_NO_SIMD)
#include <emmintrin.h>
#endif

#if FIXSHADE_COMPACT_CODE
namespace fixshade::scanline {
FIXSHADE_V6M_OUTLINE void sort_triangle_outline(const int32_t x[3], const int32_t y[3], int64_t area2, Triangle* t) {
  sort_triangle_of(x, y, area2, t);
}
}  // namespace fixshade::scanline
#endif

namespace fixshade::internal {

namespace {

// The exact colour of a span's current chunk and the steps to the next, for the Arm loops (which
// read and update it through one base register): r, g with their steps, then b with its step.
struct ChunkColor {
  uint32_t r, g, r_chunk, g_chunk, b, b_chunk;
};

// The Arm loops: a chunk of 16 pixels is straight-line code, each pixel's buffer offsets
// immediates, and a chunk of m < 16 pixels (a span's last) enters it at pixel 16 − m with both
// pointers moved back by 16 − m pixels. GCC reserves r8–r11 on Thumb-1 when optimising for size,
// and without optimisation it keeps a frame pointer; the Armv6-M loop needs all eight low
// registers and three high ones, so at -Os and -O0 the C loop is compiled instead.
#if (defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)) && defined(__OPTIMIZE__) && !defined(__OPTIMIZE_SIZE__)
#define FIXSHADE_SPAN_V6M 1
#elif (defined(__ARM_ARCH_7M__) || defined(__ARM_ARCH_7EM__)) && defined(__OPTIMIZE__)
#define FIXSHADE_SPAN_V7M 1
#elif defined(__SSE2__) && !defined(FIXSHADE_NO_SIMD)
// x86 (SSE2 is part of x86-64): the packed Gouraud span in blocks of 8 pixels. Defining
// FIXSHADE_NO_SIMD compiles the C loop instead.
#define FIXSHADE_SPAN_SSE2 1
#endif

#if defined(FIXSHADE_SPAN_V6M)
// One pixel at byte offset `off` of the chunk, 12 instructions of 2 bytes (the entry jump relies on
// the 24-byte size; the assembler checks it).
#define FIXSHADE_PX(off)        \
  "ldrh  %[t0], [%[ze], #" #off \
  "]\n\t"                       \
  "lsrs  %[t1], %[z], %[f]\n\t" \
  "cmp   %[t0], %[t1]\n\t"      \
  "bls   2f\n\t"                \
  "strh  %[t1], [%[ze], #" #off \
  "]\n\t"                       \
  "lsrs  %[t0], %[w], #5\n\t"   \
  "ands  %[t0], %[mask]\n\t"    \
  "lsrs  %[t1], %[t0], #16\n\t" \
  "orrs  %[t0], %[t1]\n\t"      \
  "strh  %[t0], [%[ce], #" #off \
  "]\n"                         \
  "2:\n\t"                      \
  "add   %[z], %[dz]\n\t"       \
  "add   %[w], %[dw]\n\t"
#elif defined(FIXSHADE_SPAN_V7M)
// One pixel at byte offset `off` of the chunk, 10 instructions, labelled for the entry's table
// branch.
#define FIXSHADE_PX(off)                   \
  "fs" #off                                \
  "_%=:\n\t"                               \
  "ldrh  %[t0], [%[ze], #" #off            \
  "]\n\t"                                  \
  "cmp   %[t0], %[z], lsr %[f]\n\t"        \
  "bls   2f\n\t"                           \
  "lsr   %[t0], %[z], %[f]\n\t"            \
  "strh  %[t0], [%[ze], #" #off            \
  "]\n\t"                                  \
  "and   %[t0], %[mask], %[w], lsr #5\n\t" \
  "orr   %[t0], %[t0], %[t0], lsr #16\n\t" \
  "strh  %[t0], [%[ce], #" #off            \
  "]\n"                                    \
  "2:\n\t"                                 \
  "add   %[z], %[z], %[dz]\n\t"            \
  "add   %[w], %[w], %[dw]\n\t"
#endif
#if defined(FIXSHADE_SPAN_V6M) || defined(FIXSHADE_SPAN_V7M)
// clang-format off
#define FIXSHADE_CHUNK                                                                                 \
  FIXSHADE_PX(0) FIXSHADE_PX(2) FIXSHADE_PX(4) FIXSHADE_PX(6) FIXSHADE_PX(8) FIXSHADE_PX(10)           \
  FIXSHADE_PX(12) FIXSHADE_PX(14) FIXSHADE_PX(16) FIXSHADE_PX(18) FIXSHADE_PX(20) FIXSHADE_PX(22)      \
  FIXSHADE_PX(24) FIXSHADE_PX(26) FIXSHADE_PX(28) FIXSHADE_PX(30)
// clang-format on
#endif

}  // namespace

// C: n ≤ kChunk pixels of one chunk, an odd pixel first, then two per iteration (from the end
// pointers at a negative offset counting up to 0).
__attribute__((always_inline)) inline void packed_chunk_c(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z, uint32_t w,
                                                          uint32_t dz, uint32_t dw) {
  if (n & 1) {
    const uint32_t zv = z >> kDepthFrac;  // z < 2^30, so zv < 2^16
    if (zv < *zp) {
      *zp = static_cast<uint16_t>(zv);
      *cp = PackedColor::pixel(w);
    }
    z += dz, w += dw, ++zp, ++cp;
  }
  const intptr_t m = n & ~1;
  uint16_t* const ze = zp + m;
  uint16_t* const ce = cp + m;
  for (intptr_t k = -m; k != 0; k += 2) {
    uint32_t zv = z >> kDepthFrac;
    if (zv < ze[k]) {
      ze[k] = static_cast<uint16_t>(zv);
      ce[k] = PackedColor::pixel(w);
    }
    z += dz, w += dw;
    zv = z >> kDepthFrac;
    if (zv < ze[k + 1]) {
      ze[k + 1] = static_cast<uint16_t>(zv);
      ce[k + 1] = PackedColor::pixel(w);
    }
    z += dz, w += dw;
  }
}

#if defined(FIXSHADE_SPAN_SSE2)
// SSE2: a span in blocks of 8 pixels, lane k holding pixel k of the block. Depth: the lanes hold
// z − 2^(15+kDepthFrac) as int32 (z < 2^(16+kDepthFrac), so it fits), and an arithmetic shift
// gives depth − 2^15, which packs to int16 exactly; flipping bit 15 of the buffer's depth makes
// the unsigned GL_LESS test a signed compare. Colour: lane k holds the packed word at pixel k,
// the pixel is (W >> 5 & kPixelMask) | its high half, as in the scalar loop. A lane that fails
// the test or lies past the span keeps the buffer's value: a block past the span's end is read
// and rewritten unchanged, so it must lie inside the row (room ≥ 8); when it would not, the
// last pixels take the scalar loop. Blocks of a span start at its first pixel, so when kChunk is a multiple of 8
// each block lies inside one chunk, and its words are the chunk's exact start word plus k·dw,
// the same words the scalar loop computes.
struct SseSteps {
  __m128i z0, w0;  // lane k (0..3): k·dz − 2^(15+kDepthFrac), k·dw
  __m128i z4, w4;  // every lane: 4·dz, 4·dw
  __m128i z8, w8;  // every lane: 8·dz, 8·dw
  __m128i chunk;   // (0, r, g, b) steps over kChunk pixels
};
inline __m128i lanes(uint32_t d, uint32_t base = 0) {
  return _mm_setr_epi32(static_cast<int32_t>(base), static_cast<int32_t>(base + d), static_cast<int32_t>(base + 2 * d),
                        static_cast<int32_t>(base + 3 * d));
}
inline __m128i splat(uint32_t v) {
  return _mm_set1_epi32(static_cast<int32_t>(v));
}
inline __m128i vec4(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  return _mm_setr_epi32(static_cast<int32_t>(a), static_cast<int32_t>(b), static_cast<int32_t>(c),
                        static_cast<int32_t>(d));
}
inline SseSteps sse_steps(const PackedSteps& s) {
  static_assert(kDepthFrac <= 15, "z − 2^(15+kDepthFrac) must fit in int32");
  return {lanes(s.dz, 0u - (1u << (15 + kDepthFrac))),
          lanes(s.dw),
          splat(4 * s.dz),
          splat(4 * s.dw),
          splat(8 * s.dz),
          splat(8 * s.dw),
          vec4(0, s.r_chunk, s.g_chunk, s.b_chunk)};
}
// The lanes (z, r, g, b) at column x ∈ [0, 2^16) of a row whose column-0 values are `base`:
// base + x·dx lane by lane, mod 2^32. SSE2 has no 32-bit lane multiply; with dx = h·2^16 + l,
// x·dx mod 2^32 is the low 32 bits of x·l plus (x·h mod 2^16)·2^16: mullo gives x·l's low half
// and x·h's, mulhi x·l's high half.
inline __m128i sse_at(__m128i base, __m128i dx, int32_t x) {
  const __m128i xv = _mm_set1_epi16(static_cast<int16_t>(x));
  return _mm_add_epi32(base, _mm_add_epi32(_mm_mullo_epi16(xv, dx), _mm_slli_epi32(_mm_mulhi_epu16(xv, dx), 16)));
}
// PackedColor::pack() of the lanes (·, r, g, b) of c, in every lane: each of its three terms
// formed in its own lane, then the lanes summed (mod 2^32, as the scalar sum).
inline __m128i sse_pack(__m128i c) {
  const __m128i s11 = _mm_srli_epi32(c, 11);
  const __m128i r = _mm_and_si128(c, vec4(0, ~0x3FFu, 0, 0));                                  // r >> 10 << 10
  const __m128i g = _mm_and_si128(_mm_slli_epi32(s11, 21), vec4(0, 0, ~0u, 0));                // g >> 11 << 21
  const __m128i t = _mm_or_si128(r, _mm_or_si128(g, _mm_and_si128(s11, vec4(0, 0, 0, ~0u))));  // b >> 11
  const __m128i t2 = _mm_add_epi32(t, _mm_shuffle_epi32(t, _MM_SHUFFLE(1, 0, 3, 2)));
  return _mm_add_epi32(t2, _mm_shuffle_epi32(t2, _MM_SHUFFLE(2, 3, 0, 1)));
}
// The 8 pixels of the colour lanes a (pixels 0..3) and b (4..7). y = W >> 5 & kPixelMask has
// its halves' bits apart, so the pixel y_lo | y_hi is y_lo + y_hi, which _mm_madd_epi16 forms
// with weights 1 sign-extended from bit 15 (y_hi < 2^11): the pack to int16 is then exact.
inline __m128i sse_pixels(__m128i a, __m128i b) {
  const __m128i mask = splat(PackedColor::kPixelMask), ones = _mm_set1_epi16(1);
  a = _mm_madd_epi16(_mm_and_si128(_mm_srli_epi32(a, 5), mask), ones);
  b = _mm_madd_epi16(_mm_and_si128(_mm_srli_epi32(b, 5), mask), ones);
  return _mm_packs_epi32(a, b);
}
// where m: a, else b (per 16-bit lane; m is all ones or zero there).
inline __m128i select(__m128i m, __m128i a, __m128i b) {
  return _mm_or_si128(_mm_and_si128(m, a), _mm_andnot_si128(m, b));
}

// A packed Gouraud span of n ≥ 1 pixels with the depth test, as packed_span(), its first
// pixel's z, r, g, b in the lanes of c, with room ≥ n pixels of the row from cp/zp on.
// kRoomy: the caller guarantees 8 pixels of room from the start of the span's last block on,
// so room is not tracked.
template <bool kRoomy = false>
__attribute__((always_inline)) inline void packed_span_sse2(uint16_t* cp, uint16_t* zp, int32_t n, int32_t room,
                                                            __m128i c, const PackedSteps& s, const SseSteps& v) {
  const __m128i flip = _mm_set1_epi16(static_cast<int16_t>(0x8000));
  __m128i z0 = _mm_add_epi32(_mm_shuffle_epi32(c, 0), v.z0);
  __m128i w0, w1;
  // The block at cp/zp, its lanes in `live` (all, or the first n of a span's last block).
  const auto block = [&](__m128i live) {
    const __m128i zv =
        _mm_packs_epi32(_mm_srai_epi32(z0, kDepthFrac), _mm_srai_epi32(_mm_add_epi32(z0, v.z4), kDepthFrac));
    const __m128i zold = _mm_loadu_si128(reinterpret_cast<const __m128i*>(zp));
    const __m128i pass = _mm_and_si128(live, _mm_cmpgt_epi16(_mm_xor_si128(zold, flip), zv));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(zp), select(pass, _mm_xor_si128(zv, flip), zold));
    const __m128i cold = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cp));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cp), select(pass, sse_pixels(w0, w1), cold));
  };
  // One block per pass; every kChunk / 8 blocks a chunk starts, with its exact colour word.
  w0 = _mm_add_epi32(sse_pack(c), v.w0);
  w1 = _mm_add_epi32(w0, v.w4);
  for (int blocks_left = kChunk / 8;;) {
    if (n < 8) {  // the span's last
      if (!kRoomy && room < 8)
        packed_chunk_c(cp, zp, n, static_cast<uint32_t>(_mm_cvtsi128_si32(z0)) + (1u << (15 + kDepthFrac)),
                       static_cast<uint32_t>(_mm_cvtsi128_si32(w0)), s.dz, s.dw);
      else
        block(_mm_cmpgt_epi16(_mm_set1_epi16(static_cast<int16_t>(n)), _mm_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7)));
      return;
    }
    block(_mm_set1_epi32(-1));
    if ((n -= 8) == 0) return;
    if constexpr (!kRoomy) room -= 8;
    cp += 8, zp += 8;
    z0 = _mm_add_epi32(z0, v.z8);
    if (--blocks_left == 0) {  // the next chunk
      blocks_left = kChunk / 8;
      c = _mm_add_epi32(c, v.chunk);
      w0 = _mm_add_epi32(sse_pack(c), v.w0);
      w1 = _mm_add_epi32(w0, v.w4);
    } else {
      w0 = _mm_add_epi32(w0, v.w8), w1 = _mm_add_epi32(w1, v.w8);
    }
  }
}
#endif

// The span of packed_span() with its colour in *stp (r, g, b at the first pixel and the chunk
// steps), in C: chunk by chunk, each from its exact colour.
__attribute__((always_inline)) inline void packed_span_c(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z,
                                                         const ChunkColor* stp, const PackedSteps& s) {
  uint32_t w = PackedColor::pack(stp->r, stp->g, stp->b);
  const uint32_t dz = s.dz, dw = s.dw;
  uint32_t r = stp->r, g = stp->g, b = stp->b;
  for (;;) {
    const int32_t c = n < kChunk ? n : kChunk;
    packed_chunk_c(cp, zp, c, z, w, dz, dw);
    n -= c;
    if (n <= 0) return;
    zp += c, cp += c;
    z += static_cast<uint32_t>(c) * dz;
    r += s.r_chunk, g += s.g_chunk, b += s.b_chunk;
    w = PackedColor::pack(r, g, b);
  }
}

// The span of packed_span() with its colour in *stp (r, g, b at the first pixel and the chunk
// steps; updated), inlined where the caller keeps *stp from span to span.
__attribute__((always_inline)) inline void packed_span_body(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z,
                                                            ChunkColor* stp, const PackedSteps& s) {
#if defined(FIXSHADE_SPAN_V6M) || defined(FIXSHADE_SPAN_V7M)
  if constexpr (kChunk == 16) {
    uint32_t w = PackedColor::pack(stp->r, stp->g, stp->b);
    uint32_t t0 = static_cast<uint32_t>(n), t1;
    uint32_t left = static_cast<uint32_t>(n);  // pixels from the current chunk's first on
    const uint32_t mask = PackedColor::kPixelMask, dz = s.dz, dw = s.dw;
#if defined(FIXSHADE_SPAN_V6M)
    asm volatile(
        ".syntax unified\n\t"  // GCC wraps Thumb-1 inline assembly in the divided syntax
        "cmp   %[t0], #16\n\t"
        "bhs   fsblk_%=\n"
        "fsdisp_%=:\n\t"  // t0 = m ∈ [1, 15] pixels left: enter at pixel j = 16 − m
        "movs  %[t1], #16\n\t"
        "subs  %[t1], %[t1], %[t0]\n\t"
        "lsls  %[t0], %[t1], #1\n\t"
        "subs  %[ze], %[ze], %[t0]\n\t"
        "subs  %[ce], %[ce], %[t0]\n\t"
        "movs  %[t0], #24\n\t"
        "muls  %[t0], %[t1], %[t0]\n\t"
        "adr   %[t1], fsblk_%=\n\t"
        "adds  %[t0], %[t0], %[t1]\n\t"
        "mov   pc, %[t0]\n\t"
        ".balign 4\n"
        "fsblk_%=:\n\t" FIXSHADE_CHUNK
        "fsend_%=:\n\t"
        ".if (fsend_%= - fsblk_%=) != 16 * 24\n\t"
        ".error \"fixshade: a span pixel is not 24 bytes\"\n\t"
        ".endif\n\t"
        "mov   %[t0], %[left]\n\t"
        "subs  %[t0], #16\n\t"
        "ble   fsdone_%=\n\t"
        "mov   %[left], %[t0]\n\t"
        "adds  %[ze], #32\n\t"
        "adds  %[ce], #32\n\t"
        // The next chunk's exact colour and its packed word.
        "ldr   %[t0], [%[st], #0]\n\t"
        "ldr   %[t1], [%[st], #8]\n\t"
        "adds  %[t0], %[t0], %[t1]\n\t"
        "str   %[t0], [%[st], #0]\n\t"
        "lsrs  %[t0], %[t0], #10\n\t"
        "lsls  %[w], %[t0], #10\n\t"
        "ldr   %[t0], [%[st], #4]\n\t"
        "ldr   %[t1], [%[st], #12]\n\t"
        "adds  %[t0], %[t0], %[t1]\n\t"
        "str   %[t0], [%[st], #4]\n\t"
        "lsrs  %[t0], %[t0], #11\n\t"
        "lsls  %[t0], %[t0], #21\n\t"
        "adds  %[w], %[w], %[t0]\n\t"
        "ldr   %[t0], [%[st], #16]\n\t"
        "ldr   %[t1], [%[st], #20]\n\t"
        "adds  %[t0], %[t0], %[t1]\n\t"
        "str   %[t0], [%[st], #16]\n\t"
        "lsrs  %[t0], %[t0], #11\n\t"
        "adds  %[w], %[w], %[t0]\n\t"
        "mov   %[t0], %[left]\n\t"
        "cmp   %[t0], #16\n\t"
        "bhs   1f\n\t"
        "b     fsdisp_%=\n"
        "1:\n\t"
        "b     fsblk_%=\n"
        "fsdone_%=:\n\t"
        : [t0] "+l"(t0), [t1] "=&l"(t1), [ze] "+l"(zp), [ce] "+l"(cp), [z] "+l"(z), [w] "+l"(w), [left] "+h"(left)
        : [mask] "l"(mask), [st] "l"(stp), [dz] "h"(dz), [dw] "h"(dw), [f] "I"(kDepthFrac)
        : "cc", "memory");
#else
    asm volatile(
        "cmp   %[t0], #16\n\t"
        "bhs   fs0_%=\n"
        "fsdisp_%=:\n\t"  // t0 = m ∈ [1, 15] pixels left: enter at pixel j = 16 − m
        "rsb   %[t1], %[t0], #16\n\t"
        "sub   %[ze], %[ze], %[t1], lsl #1\n\t"
        "sub   %[ce], %[ce], %[t1], lsl #1\n\t"
        "tbh   [pc, %[t1], lsl #1]\n"
        "fstab_%=:\n\t"
        ".hword 0, (fs2_%= - fstab_%=) / 2, (fs4_%= - fstab_%=) / 2, (fs6_%= - fstab_%=) / 2\n\t"
        ".hword (fs8_%= - fstab_%=) / 2, (fs10_%= - fstab_%=) / 2, (fs12_%= - fstab_%=) / 2\n\t"
        ".hword (fs14_%= - fstab_%=) / 2, (fs16_%= - fstab_%=) / 2, (fs18_%= - fstab_%=) / 2\n\t"
        ".hword (fs20_%= - fstab_%=) / 2, (fs22_%= - fstab_%=) / 2, (fs24_%= - fstab_%=) / 2\n\t"
        ".hword (fs26_%= - fstab_%=) / 2, (fs28_%= - fstab_%=) / 2, (fs30_%= - fstab_%=) / 2\n\t" FIXSHADE_CHUNK
        "subs  %[left], %[left], #16\n\t"
        "ble   fsdone_%=\n\t"
        "add   %[ze], %[ze], #32\n\t"
        "add   %[ce], %[ce], #32\n\t"
        // The next chunk's exact colour and its packed word.
        "ldrd  %[t0], %[t1], [%[st]]\n\t"
        "ldr   %[w], [%[st], #8]\n\t"
        "add   %[t0], %[t0], %[w]\n\t"
        "ldr   %[w], [%[st], #12]\n\t"
        "add   %[t1], %[t1], %[w]\n\t"
        "strd  %[t0], %[t1], [%[st]]\n\t"
        "lsr   %[t1], %[t1], #11\n\t"
        "lsl   %[w], %[t1], #21\n\t"
        "lsr   %[t0], %[t0], #10\n\t"
        "add   %[w], %[w], %[t0], lsl #10\n\t"
        "ldrd  %[t0], %[t1], [%[st], #16]\n\t"
        "add   %[t0], %[t0], %[t1]\n\t"
        "str   %[t0], [%[st], #16]\n\t"
        "add   %[w], %[w], %[t0], lsr #11\n\t"
        "cmp   %[left], #16\n\t"
        "bhs   fs0_%=\n\t"
        "mov   %[t0], %[left]\n\t"
        "b     fsdisp_%=\n"
        "fsdone_%=:\n\t"
        : [t0] "+r"(t0), [t1] "=&r"(t1), [ze] "+r"(zp), [ce] "+r"(cp), [z] "+r"(z), [w] "+r"(w), [left] "+r"(left)
        : [mask] "r"(mask), [st] "r"(stp), [dz] "r"(dz), [dw] "r"(dw), [f] "I"(kDepthFrac)
        : "cc", "memory");
#endif
    return;
  }
#undef FIXSHADE_PX
#endif
  packed_span_c(cp, zp, n, z, stp, s);
}
#undef FIXSHADE_CHUNK

#if !defined(FIXSHADE_SPAN_V6M)
// Not compiled where the Armv6-M assembly loop is (at -O1 and above, not -Os): packed_part and
// packed_rows inline that loop, and nothing else in the library calls packed_span there.
void packed_span(uint16_t* cp, uint16_t* zp, int32_t n, [[maybe_unused]] int32_t room, uint32_t z, uint32_t r,
                 uint32_t g, uint32_t b, const PackedSteps& s) {
#if defined(FIXSHADE_SPAN_SSE2)
  if constexpr (kChunk % 8 == 0) {
    packed_span_sse2(cp, zp, n, room, vec4(z, r, g, b), s, sse_steps(s));
    return;
  }
#endif
  ChunkColor st{r, g, s.r_chunk, s.g_chunk, b, s.b_chunk};
  packed_span_body(cp, zp, n, z, &st, s);
}
#endif

#if defined(FIXSHADE_SPAN_V7M)
// The span pass over one batch of rows (RowWalker::next): everything a row needs is recomputed
// from the triangle's constants, so the loop keeps nothing in memory between rows and the
// pixel loop has the core's registers to itself.
uint32_t packed_rows(const PackedTriangle& t, const RowBatch& batch) {
  uint32_t covered = 0;
  uint16_t* cp = t.color + static_cast<intptr_t>(batch.row0 - t.band_y) * t.color_stride;
  uint16_t* zp = t.depth + static_cast<intptr_t>(batch.row0 - t.band_y) * t.depth_stride;
  uint32_t row = static_cast<uint32_t>(batch.row0);
  if (!compiled(feature::kNoDepthTest) || t.depth_test) {
    ChunkColor st{0, 0, t.steps.r_chunk, t.steps.g_chunk, 0, t.steps.b_chunk};
    // Locals: the span loop's memory clobber would reload the batch's fields every row.
    const uint32_t row_end = row + static_cast<uint32_t>(batch.n);
    for (int i = 0; row != row_end; ++i, ++row, cp += t.color_stride, zp += t.depth_stride) {
      const int32_t x0 = batch.x0[i], x1 = batch.x1[i];
      if (x0 >= x1) continue;
      covered += static_cast<uint32_t>(x1 - x0);
      const uint32_t x = static_cast<uint32_t>(x0);
      const auto at = [&](const PackedTriangle::Linear& l) { return l.a + x * l.dx + row * l.dy; };
      st.r = at(t.v[1]), st.g = at(t.v[2]), st.b = at(t.v[3]);
      packed_span_body(cp + x0, zp + x0, x1 - x0, at(t.v[0]), &st, t.steps);
    }
    return covered;
  }
  for (int i = 0; i < batch.n; ++i, ++row, cp += t.color_stride, zp += t.depth_stride) {
    const int32_t x0 = batch.x0[i], x1 = batch.x1[i];
    if (x0 >= x1) continue;
    const uint32_t x = static_cast<uint32_t>(x0);
    covered += static_cast<uint32_t>(x1 - x0);
    const auto at = [&](const PackedTriangle::Linear& l) { return l.a + x * l.dx + row * l.dy; };
    span_packed(cp + x0, zp + x0, x1 - x0, at(t.v[0]), at(t.v[1]), at(t.v[2]), at(t.v[3]), t.steps, false);
  }
  return covered;
}
#else
namespace {
#if defined(FIXSHADE_SPAN_SSE2)
// packed_part() below with x86's blocks (kChunk a multiple of 8), for depth-tested triangles
// (packed_walk gives the others to packed_part): the four values of a row's first covered pixel
// are formed in one register from the row's column-0 values, which step by dy (exactly, mod
// 2^32: the same values as the plane's at the row). kClamp: clamp the columns to [0, width)
// (false where every vertex lies in [0, width] in x, so that every edge's column does).
// kRoomy: unclamped, and every vertex at least 9 pixels left of the row's end, so that a span's
// last block (which starts left of the span's end) has 8 pixels of room (packed_span_sse2).
template <bool kClamp, bool kRoomy>
inline uint32_t packed_part_sse2(const PackedTriangle& t, scanline::Edge& le, scanline::Edge& re, int32_t from,
                                 int32_t to, int32_t width) {
  scanline::Edge l = le, r = re;
  uint16_t* cp = t.color + static_cast<intptr_t>(from - t.band_y) * t.color_stride;
  uint16_t* zp = t.depth + static_cast<intptr_t>(from - t.band_y) * t.depth_stride;
  uint32_t covered = 0;
  const SseSteps sse = sse_steps(t.steps);
  const __m128i dx = vec4(t.v[0].dx, t.v[1].dx, t.v[2].dx, t.v[3].dx);
  const __m128i dy = vec4(t.v[0].dy, t.v[1].dy, t.v[2].dy, t.v[3].dy);
  const uint32_t f = static_cast<uint32_t>(from);
  __m128i base = vec4(t.v[0].a + f * t.v[0].dy, t.v[1].a + f * t.v[1].dy, t.v[2].a + f * t.v[2].dy,
                      t.v[3].a + f * t.v[3].dy);  // the values at column 0 of the row
  // Unclamped, a row's first column is the left edge's, which moves by step or, on a carry,
  // step + 1 columns per row: the values there step by dy + step·dx, plus dx on a carry.
  [[maybe_unused]] __m128i left{}, on_step{};
  if constexpr (!kClamp) {
    left = sse_at(base, dx, l.q);  // 0 ≤ l.q ≤ width
    const uint32_t s = static_cast<uint32_t>(l.step);
    on_step = vec4(t.v[0].dy + s * t.v[0].dx, t.v[1].dy + s * t.v[1].dx, t.v[2].dy + s * t.v[2].dx,
                   t.v[3].dy + s * t.v[3].dx);
  }
  for (int32_t rows = to - from; rows != 0; --rows, cp += t.color_stride, zp += t.depth_stride) {
    int32_t x0, x1;
    __m128i c;
    if constexpr (kClamp) {
      x0 = l.q < 0 ? 0 : l.q;
      x1 = r.q > width ? width : r.q;
      l.advance();
      r.advance();
      const __m128i row_base = base;
      base = _mm_add_epi32(base, dy);
      if (x0 >= x1) continue;
      c = sse_at(row_base, dx, x0);
    } else {
      x0 = l.q;
      x1 = r.q;
      c = left;
      left = _mm_add_epi32(left, on_step);
      if (l.advance() != 0) left = _mm_add_epi32(left, dx);
      r.advance();
      if (x0 >= x1) continue;
    }
    const int32_t n = x1 - x0;
    covered += static_cast<uint32_t>(n);
    packed_span_sse2<kRoomy>(cp + x0, zp + x0, n, kRoomy ? 0 : width - x0, c, t.steps, sse);
  }
  le = l;
  re = r;
  return covered;
}
#endif

// Rows [from, to) of a packed triangle between edges l and r (positioned at row `from`; both
// are left at row `to`). A row's values come from the triangle's constants at its first
// covered column, so nothing accumulates from row to row; the edges step exactly as
// RowWalker's do, so the covered pixels are the same.
inline uint32_t packed_part(const PackedTriangle& t, scanline::Edge& le, scanline::Edge& re, int32_t from, int32_t to,
                            int32_t width) {
  scanline::Edge l = le, r = re;
  uint16_t* cp = t.color + static_cast<intptr_t>(from - t.band_y) * t.color_stride;
  uint16_t* zp = t.depth + static_cast<intptr_t>(from - t.band_y) * t.depth_stride;
  uint32_t covered = 0;
  const bool depth_test = !compiled(feature::kNoDepthTest) || t.depth_test;
  [[maybe_unused]] ChunkColor st{0, 0, t.steps.r_chunk, t.steps.g_chunk, 0, t.steps.b_chunk};
  for (uint32_t row = static_cast<uint32_t>(from); row != static_cast<uint32_t>(to);
       ++row, cp += t.color_stride, zp += t.depth_stride) {
    const int32_t x0 = l.q < 0 ? 0 : l.q;
    const int32_t x1 = r.q > width ? width : r.q;
    l.advance();
    r.advance();
    if (x0 >= x1) continue;
    const int32_t n = x1 - x0;
    covered += static_cast<uint32_t>(n);
    const uint32_t x = static_cast<uint32_t>(x0);
    const auto at = [&](const PackedTriangle::Linear& v) { return v.a + x * v.dx + row * v.dy; };
    if (depth_test) {
#if defined(FIXSHADE_SPAN_V6M)
      st.r = at(t.v[1]), st.g = at(t.v[2]), st.b = at(t.v[3]);
      packed_span_body(cp + x0, zp + x0, n, at(t.v[0]), &st, t.steps);
#else
      if (n <= kChunk)  // one chunk: inline
        packed_chunk_c(cp + x0, zp + x0, n, at(t.v[0]), PackedColor::pack(at(t.v[1]), at(t.v[2]), at(t.v[3])),
                       t.steps.dz, t.steps.dw);
      else
        packed_span(cp + x0, zp + x0, n, width - x0, at(t.v[0]), at(t.v[1]), at(t.v[2]), at(t.v[3]), t.steps);
#endif
    } else {
      span_packed(cp + x0, zp + x0, n, at(t.v[0]), at(t.v[1]), at(t.v[2]), at(t.v[3]), t.steps, false);
    }
  }
  le = l;
  re = r;
  return covered;
}
}  // namespace

#endif

namespace {
// Draws the packed Gouraud triangle t over the rows of tri inside [row_begin, row_end), columns
// clipped to [0, width); returns the pixels covered. Both forms step the edges exactly as
// RowWalker does, so they cover the pixels every other shader covers. On Armv7-M the row batch
// keeps the edge walk and the span loop apart: the span loop needs every register, and the edge
// walk stays in registers in its own loop. Elsewhere edge walk and spans share one loop, which
// saves storing and reloading the columns.
inline uint32_t packed_walk(const PackedTriangle& t, const scanline::Triangle& tri, int32_t row_begin, int32_t row_end,
                            int32_t width) {
#if defined(FIXSHADE_SPAN_V7M)
  RowWalker w;
  if (!w.start(tri, row_begin, row_end, width)) return 0;
  uint32_t covered = 0;
  RowBatch b;
  while (w.next(&b)) covered += packed_rows(t, b);
  return covered;
#else
  RowWalker w;  // its set-up and the short edge's switch, shared with the other shaders
  if (!w.start(tri, row_begin, row_end, width)) return 0;
  const int32_t mid = w.split(), hi = w.end();
  const auto parts = [&](auto part) {  // the rows above the middle vertex's, then those below
    uint32_t covered = part(t, w.left(), w.right(), w.first_row(), mid, width);
    if (mid < hi) {
      w.switch_short();
      covered += part(t, w.left(), w.right(), mid, hi, width);
    }
    return covered;
  };
#if defined(FIXSHADE_SPAN_SSE2)
  if constexpr (kChunk % 8 == 0) {
    if (!compiled(feature::kNoDepthTest) || t.depth_test) {
      // Every edge lies between its vertices: inside [0, width] in x, its columns need no clamp.
      int32_t x_lo = tri.x[0], x_hi = tri.x[0];
      for (int k = 1; k < 3; ++k) x_lo = tri.x[k] < x_lo ? tri.x[k] : x_lo, x_hi = tri.x[k] > x_hi ? tri.x[k] : x_hi;
      if (x_lo >= 0 && x_hi <= (width - 9) * scanline::kSubpixel) return parts(packed_part_sse2<false, true>);
      if (x_lo >= 0 && x_hi <= width * scanline::kSubpixel) return parts(packed_part_sse2<false, false>);
      return parts(packed_part_sse2<true, false>);
    }
  }
#endif
  return parts(packed_part);
#endif
}
}  // namespace

bool RowWalker::start(const scanline::Triangle& t, int32_t row_begin, int32_t row_end, int32_t width) {
  lo_ = t.row_top > row_begin ? t.row_top : row_begin;
  hi_ = t.row_bottom < row_end ? t.row_bottom : row_end;
  if (lo_ >= hi_) return false;
  t_ = &t;
  row_ = lo_;
  width_ = width;
  scanline::Edge& lng = t.long_left ? left_ : right_;  // set up in place
  scanline::Edge& shrt = t.long_left ? right_ : left_;
  scanline::start_edge(lng, t.x[0], t.y[0], t.x[2], t.y[2], lo_);
  if (lo_ < t.row_mid)
    scanline::start_edge(shrt, t.x[0], t.y[0], t.x[1], t.y[1], lo_);
  else
    scanline::start_edge(shrt, t.x[1], t.y[1], t.x[2], t.y[2], lo_);
  return true;
}

namespace {
// The short edge v1→v2, started at the middle vertex's row mid, in place of the edge on the
// triangle's short side (r when the long edge is on the left, else l).
[[gnu::always_inline]] inline void take_short(const scanline::Triangle& t, int32_t mid, scanline::Edge& l,
                                              scanline::Edge& r) {
  scanline::Edge e;
  scanline::start_edge(e, t.x[1], t.y[1], t.x[2], t.y[2], mid);
  if (t.long_left)
    r = e;
  else
    l = e;
}

// Rows [from, to) between edges l and r (both plain locals of the caller's loop); with kCount,
// returns the pixels they cover.
template <bool kCount>
inline uint32_t edge_rows(scanline::Edge& l, scanline::Edge& r, int32_t from, int32_t to, int32_t width, int16_t* x0,
                          int16_t* x1) {
  uint32_t c = 0;
  for (int32_t n = to - from; n > 0; --n) {
    const int32_t xl = l.q < 0 ? 0 : l.q;
    const int32_t xr = r.q > width ? width : r.q;
    *x0++ = static_cast<int16_t>(xl);
    *x1++ = static_cast<int16_t>(xr);
    if (kCount && xl < xr) c += static_cast<uint32_t>(xr - xl);
    l.advance();
    r.advance();
  }
  return c;
}
}  // namespace

template <bool kCount>
bool RowWalker::next_rows(RowBatch* b, uint32_t* covered) {
  if (row_ >= hi_) return false;
  const int32_t end = hi_ - row_ < kRowBatch ? hi_ : row_ + kRowBatch;
  const int32_t mid = t_->row_mid;
  b->row0 = row_;
  b->n = static_cast<int>(end - row_);
  scanline::Edge l = left_, r = right_;
  uint32_t c = 0;
  int32_t row = row_;
  if constexpr (kCompactCode) {
    // Armv6-M: one copy of the edge loop for the rows above the middle vertex's and those below
    // (the parts with the least flash); the same rows and edges as the form below.
    int32_t stop = mid > lo_ && mid >= row && mid < end ? mid : end;
    for (;;) {
      c += edge_rows<kCount>(l, r, row, stop, width_, b->x0 + (row - row_), b->x1 + (row - row_));
      if (stop == end) break;
      take_short(*t_, mid, l, r);
      row = mid;
      stop = end;
    }
  } else {
    if (mid > lo_ && mid >= row && mid < end) {  // the middle vertex's row lies in this batch
      c += edge_rows<kCount>(l, r, row, mid, width_, b->x0, b->x1);
      take_short(*t_, mid, l, r);
      row = mid;
    }
    c += edge_rows<kCount>(l, r, row, end, width_, b->x0 + (row - row_), b->x1 + (row - row_));
  }
  left_ = l;
  right_ = r;
  row_ = end;
  if (kCount) *covered += c;
  return true;
}

bool RowWalker::next(RowBatch* b, uint32_t* covered) {
  return next_rows<true>(b, covered);
}
#if defined(FIXSHADE_SPAN_V7M)  // its only caller: packed_walk()
bool RowWalker::next(RowBatch* b) {
  return next_rows<false>(b, nullptr);
}
#endif

#undef FIXSHADE_SPAN_V6M
#undef FIXSHADE_SPAN_V7M

namespace {

// ---- clipping --------------------------------------------------------------------------------

// The polygon of the source triangle inside every plane its vertices' outcodes name; returns
// its vertex count (< 3: nothing left). out has room for 12 vertices. Out of line except on
// Armv6-M, where inline is smaller: a clipped triangle is rare, and inlined into raster_triangles
// this path costs the triangle loop registers on the other cores.
#if FIXSHADE_COMPACT_CODE
#define FIXSHADE_CLIP_PATH
#else
#define FIXSHADE_CLIP_PATH [[gnu::noinline]]
#endif
FIXSHADE_CLIP_PATH int clip_triangle(const Prepared& p, const uint16_t idx[3], uint8_t oc_or, ClipVertex* buf_a,
                                     ClipVertex* buf_b, ClipVertex** result) {
  for (int k = 0; k < 3; ++k) {
    clip_coords(p.transform, p.mesh->positions[idx[k]], buf_a[k].c);
    for (int j = 0; j < 3; ++j) buf_a[k].bary[j] = (j == k) ? (1 << 30) : 0;
  }
  return clip_triangle_planes(buf_a, buf_b, oc_or, p.transform.guard, result);
}
#undef FIXSHADE_CLIP_PATH

// round(Σ w_j·a_j / 2^30) for Q2.30 weights summing to 2^30.
int32_t combine(const int32_t w[3], int32_t a0, int32_t a1, int32_t a2) {
  const int64_t s = mul64_local(w[0], a0) + mul64_local(w[1], a1) + mul64_local(w[2], a2);
  return static_cast<int32_t>(detail::shift_round(s, 30));
}

// ---- vertices -----------------------------------------------------------------------------------

// Whether a draw's lighting reads eye positions. Only positional lights, the local viewer, area
// lights and shadows do (prepare_lighting), so without all of them no position is formed or linked.
constexpr bool kEyePositions = compiled(feature::kPointLight) || compiled(feature::kSpecular | feature::kLocalViewer) ||
                               compiled(feature::kAreaLight) || compiled(feature::kShadow);
bool needs_position(const LightingSetup& lit) {
  return kEyePositions && lit.needs_position;
}

// The eye-space normal of a source vertex, or the face normal when the mesh has none.
Vec3u vertex_normal(const Prepared& p, uint16_t i, Vec3u face) {
  if (p.mesh->normals == nullptr) return face;
  Vec3u n;
  eye_normal(p.transform, p.mesh->normals[i], &n);
  return n;
}

Vec3u face_normal(const Prepared& p, const uint16_t idx[3]) {
  Vec3u n{};
  const Vec3q* pos = p.mesh->positions;
  eye_face_normal(p.transform, pos[idx[0]], pos[idx[1]], pos[idx[2]], &n);
  return n;
}

// ---- the screen triangles of a source triangle, in each mode ---------------------------------

// What a mode's emit() receives per screen triangle: snapped vertices and their area.
struct ScreenTriangle {
  int32_t x[3], y[3];
  int64_t area2;
};

// Without the diagnostics feature prepare() refuses a draw asking for either, so neither is linked.
constexpr bool kDiagnostics = compiled(feature::kDiagnostics);

// Out of line: host instrumentation, kept out of the triangle loop's code.
[[gnu::noinline]] void trace(const Prepared& p, uint32_t tri, const uint16_t idx[3], const ScreenTriangle& st,
                             const ClipVertex* poly, const int corner[3]) {
  TriangleSink* sink = static_cast<TriangleSink*>(const_cast<void*>(p.trace));
  TracedTriangle tt{};
  tt.source_triangle = tri;
  for (int j = 0; j < 3; ++j) {
    tt.source_vertex[j] = idx[j];
    tt.x[j] = st.x[j];
    tt.y[j] = st.y[j];
    for (int q = 0; q < 3; ++q)
      tt.bary_q30[j][q] = poly != nullptr ? poly[corner[j]].bary[q] : (corner[j] == q ? (1 << 30) : 0);
  }
  sink->triangle(tt);
}

// Host diagnostics: the pixels the drawing walk covers (the same RowWalker the spans use, so the
// reference's exact coverage check tests what is drawn), counted before the depth test.
[[gnu::noinline]] void count_coverage(const RasterContext& ctx, const scanline::Triangle& t) {
  uint8_t* const counts = ctx.p->coverage_counts;
  const int32_t fw = ctx.p->frame_width;
  RowWalker w;
  if (!w.start(t, ctx.row_begin, ctx.row_end, ctx.width)) return;
  RowBatch b;
  uint32_t ignored = 0;
  while (w.next(&b, &ignored))
    for (int i = 0; i < b.n; ++i) {
      uint8_t* row = counts + static_cast<intptr_t>(b.row0 + i) * fw;
      for (int32_t x = b.x0[i]; x < b.x1[i]; ++x)
        if (row[x] != 255) ++row[x];
    }
}

// A constant colour over the triangle: depth only.
struct ConstantShader {
  ConstantShader(const RasterContext& c, const TriangleGradients& gg, const Plane& d, uint16_t col)
      : ctx(c), g(gg), depth(d), color(col) {}
  const RasterContext& ctx;
  const TriangleGradients& g;
  const Plane& depth;
  uint16_t color;
  RowValue z;  // set by start()
  uint16_t* crow;
  uint16_t* zrow;
  void start(int32_t row) {
    z.start(depth, g, row);
    crow = ctx.rows.color_row(row);
    zrow = ctx.rows.depth_row(row);
  }
  void rows(const RowBatch& batch) {
    for (int i = 0; i < batch.n; ++i, z.base += z.dy, crow += ctx.rows.color_stride, zrow += ctx.rows.depth_stride) {
      const int32_t x0 = batch.x0[i], x1 = batch.x1[i];
      if (x0 >= x1) continue;
      uint32_t zz = z.at(x0);
      uint16_t* cp = crow + x0;
      uint16_t* zp = zrow + x0;
      if (!kCompactCode && g.clamped) {  // a sliver: each value clamped to the vertices' range
        for (int32_t k = 0; k < x1 - x0; ++k, zz += z.dx) {
          const uint16_t zv = static_cast<uint16_t>(depth.clamp(static_cast<int32_t>(zz)) >> kDepthFrac);
          if (!ctx.tested() || zv < zp[k]) {
            if (ctx.tested()) zp[k] = zv;
            cp[k] = color;
          }
        }
        continue;
      }
      span_constant(cp, zp, x1 - x0, zz, z.dx, color, ctx.tested());
    }
  }
};

// ---- textures ---------------------------------------------------------------------------------

// The lit colour as TexColor (shade() clamps each channel to [0, 1]). Armv6-M: one out-of-line
// copy (the parts with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE TexColor tex_color_of(Rgb c) {
  const auto u = [](Q16_16 v) { return static_cast<uint32_t>(v.raw() < 0 ? 0 : (v.raw() > 65536 ? 65536 : v.raw())); };
  return {u(c.r), u(c.g), u(c.b)};
}
// The vertex cache's form of a TexColor: c·1023 rounded, 10 bits per channel; and back, within
// 2^-11 of c (1023 ↦ 65536 exactly, 0 ↦ 0).
[[maybe_unused]] uint32_t encode_tex_color(TexColor c) {
  const auto e = [](uint32_t v) { return (v * 1023 + 32768) >> 16; };
  return (e(c.r) << 20) | (e(c.g) << 10) | e(c.b);
}
[[maybe_unused]] TexColor decode_tex_color(uint32_t w) {
  const auto d = [](uint32_t v) { return (v * 65600 + 512) >> 10; };
  return {d((w >> 20) & 0x3FFu), d((w >> 10) & 0x3FFu), d(w & 0x3FFu)};
}

// One textured pixel shaded per pixel (Phong): the texel at (x, row) with lit colour c.
[[maybe_unused]] uint16_t textured_pixel(const TexturedTriangle& t, const TexLevel& lv, int32_t x, int32_t row,
                                         TexColor c) {
  const TexPoint tp = textured_point(t, lv, x, row);
  const uint32_t f = sample(*t.tex, lv, tp.u, tp.v);
  if (compiled(feature::kDither) && t.dither) {
    const ModulatedUnits m = modulate_units(f, c);
    return pack565_dither<16>(m.r, m.g, m.b, x, row);
  }
  return modulate(f, c);
}

// (s − k)·size for s in Q16.16 texture units (raw): Q16.16 texels → Q.12, rounded and saturated.
// Armv6-M: one out-of-line copy (the parts with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE int32_t texcoord_texels(int32_t raw, int32_t k, int32_t size) {
  const int64_t v = ((int64_t{raw} - int64_t{k} * 65536) * size + (1 << 3)) >> (16 - kTexFrac);
  return static_cast<int32_t>(v > kTexLimit ? kTexLimit : (v < -kTexLimit ? -kTexLimit : v));
}

// The texture coordinates of a source triangle's vertices (the u, v slots): level-0 texels, on
// repeat axes shifted by the whole periods below the smallest coordinate.
[[maybe_unused]] void source_texcoords(const Prepared& p, const uint16_t idx[3], Varyings* var) {
  const TextureSetup& tex = p.texture;
  const TexCoord* tc = p.mesh->texcoords;
  const bool rep_s = tex.levels[0].s.wrap == Wrap::kRepeat, rep_t = tex.levels[0].t.wrap == Wrap::kRepeat;
  int32_t ks = INT32_MAX, kt = INT32_MAX;
  for (int k = 0; k < 3; ++k) {
    const int32_t fs = tc[idx[k]].s.raw() >> 16, ft = tc[idx[k]].t.raw() >> 16;  // floor
    ks = fs < ks ? fs : ks;
    kt = ft < kt ? ft : kt;
  }
  if (!rep_s) ks = 0;
  if (!rep_t) kt = 0;
  for (int k = 0; k < 3; ++k) {
    var[k].u = texcoord_texels(tc[idx[k]].s.raw(), ks, tex.width0);
    var[k].v = texcoord_texels(tc[idx[k]].t.raw(), kt, tex.height0);
  }
}

// A list of slots at run time: the per-triangle loops that visit the slots of a mode once per
// vertex (the span loops keep compile-time lists).
struct SlotSpan {
  const Slot* slots;
  int count;
};

// Premultiplies the perspective-correct slots of `list` of each of the count ≤ 12 vertices and
// sets q = 2^28·w_min/w. Untextured: every slot but depth and q by q/2^28; returns kTexQShift.
// Textured: u, v (texture_perspective) and the colours (perspective) by q/2^shift, normals and
// eye positions (perspective) by q/2^28; returns the shift: the smallest in [0, kTexQShift] with
// every premultiplied |a·q/2^shift| < 2^30 (|u| < 2^27 and q ≤ 2^28 make kTexQShift always enough).
[[maybe_unused]] int premultiply(Varyings* a, const int32_t* w, int count, SlotSpan list, bool textured) {
  constexpr bool kTexPerspOn = kTexPersp != precision::Perspective::kAffine;
  const auto by_shift = [textured](Slot s) {
    const bool tex_slot = s == Slot::kU || s == Slot::kV;
    const bool colour = s == Slot::kR || s == Slot::kG || s == Slot::kB;
    return textured && ((tex_slot && kTexPerspOn) || (colour && kPerspOn));
  };
  // By q/2^28: the slots of an untextured list (premultiplied only in perspective-correct builds)
  // and a textured list's normals and eye positions when `perspective` asks for it.
  const bool by_q = kPerspOn || !textured;
  int32_t wmin = INT32_MAX;
  for (int k = 0; k < count; ++k) wmin = w[k] < wmin ? w[k] : wmin;
  int64_t q[12];
  uint64_t largest = 0;  // max |a·q| over the slots premultiplied by the shift
  for (int k = 0; k < count; ++k) {
    q[k] = (int64_t{wmin} << kQBits) / w[k];
    for (int j = 0; j < list.count; ++j)
      if (const Slot s = list.slots[j]; by_shift(s)) {
        const int64_t p = int64_t{a[k][s]} * q[k];
        const uint64_t m = p < 0 ? 0u - static_cast<uint64_t>(p) : static_cast<uint64_t>(p);
        largest = m > largest ? m : largest;
      }
  }
  int shift = 0;
  if constexpr (kCompactCode) {
    // Armv6-M: the same shift from the bit length of `largest`, without a variable 64-bit shift
    // per step (the parts with the least flash): the smallest s with largest >> s < 2^30 is
    // max(0, bit length − 30).
    shift = 64 - math_detail::clz64(largest) - 30;
    shift = shift < 0 ? 0 : (shift > kTexQShift ? kTexQShift : shift);
  } else {
    while (shift < kTexQShift && (largest >> shift) >= (uint64_t{1} << 30)) ++shift;
  }
  for (int k = 0; k < count; ++k) {
    for (int j = 0; j < list.count; ++j) {
      const Slot s = list.slots[j];
      if (by_shift(s))
        a[k][s] = static_cast<int32_t>((int64_t{a[k][s]} * q[k]) >> shift);
      else if (s != Slot::kDepth && s != Slot::kQ && by_q)
        a[k][s] = static_cast<int32_t>((int64_t{a[k][s]} * q[k]) >> kQBits);
    }
    a[k].q = static_cast<int32_t>(q[k]);
  }
  return textured ? shift : kTexQShift;
}

// The span pass of a textured triangle with loop L.
template <TexLoop L>
struct TexturedShader {
  const TexturedTriangle& tri;
  void start(int32_t) {}
  void rows(const RowBatch& batch) { textured_rows<L>(tri, batch); }
};

// The span pass of a textured triangle with the loop chosen at run time (Armv6-M's one row walk).
struct TexturedRowsShader {
  const TexturedTriangle& tri;
  void (*rows_of)(const TexturedTriangle&, const RowBatch&);
  void start(int32_t) {}
  void rows(const RowBatch& batch) { rows_of(tri, batch); }
};

// Per-pixel colour: the packed path's fallback (slivers, dither) and the wide-colour and
// perspective-correct builds. Each value is clamped to its vertices' range.
template <typename L>
struct WideShader {
  WideShader(const RasterContext& c, const TriangleGradients& gg, const Slots<Plane>& p) : ctx(c), g(gg), pl(p) {}
  const RasterContext& ctx;
  const TriangleGradients& g;
  const Slots<Plane>& pl;
  Slots<RowValue> e;  // the slots of L, set by start()
  int32_t row = 0;
  void start(int32_t first) {
    row = first;
    for (Slot k : L::kSlots) e[k].start(pl[k], g, first);
  }
  void rows(const RowBatch& batch) {
    for (int j = 0; j < batch.n; ++j, ++row) {
      const int32_t x0 = batch.x0[j], x1 = batch.x1[j];
      Slots<uint32_t> v;
      for (Slot k : L::kSlots) v[k] = e[k].at(x0), e[k].base += e[k].dy;
      if (x0 >= x1) continue;
      uint16_t* cp = ctx.rows.color_row(row);
      uint16_t* zp = ctx.rows.depth_row(row);
      for (int32_t x = x0; x < x1; ++x) {
        const uint16_t zv = static_cast<uint16_t>(pl.depth.clamp(static_cast<int32_t>(v.depth)) >> kDepthFrac);
        if (!ctx.tested() || zv < zp[x]) {
          if (ctx.tested()) zp[x] = zv;
          const auto colour = [&](Slot k) {
            int32_t a = static_cast<int32_t>(v[k]);
            if constexpr (L::contains(Slot::kQ)) a = perspective_correct(a, static_cast<int32_t>(v.q));
            return pl[k].clamp(a);
          };
          const int32_t r = colour(Slot::kR), gg = colour(Slot::kG), b = colour(Slot::kB);
          cp[x] = ctx.dithered() ? pack565_dither<kColorFrac>(r, gg, b, x, row) : pack565_frac<kColorFrac>(r, gg, b);
        }
        for (Slot k : L::kSlots) v[k] += e[k].dx;
      }
    }
  }
};

// Phong shading: normal and eye position interpolated, renormalised and lit per pixel. kPlain:
// the leading slots of L an untextured draw (tex == nullptr) steps; the others are the texture's.
template <typename L, int kPlain = L::kCount>
struct PhongShader {
  PhongShader(const RasterContext& c, const TriangleGradients& gg, const Slots<Plane>& p, Vec3u f,
              const TexturedTriangle* t = nullptr, bool sh = true, TexColor tc = {})
      : ctx(c), g(gg), pl(p), face(f), tex(t), shaded(sh), tex_color(tc) {}
  const RasterContext& ctx;
  const TriangleGradients& g;
  const Slots<Plane>& pl;
  Vec3u face;
  const TexturedTriangle* tex;  // textured draws: texture coordinates and level
  bool shaded;                  // false: the textured colour is tex_color everywhere
  TexColor tex_color;
  Slots<RowValue> e;  // the slots of L, set by start()
  int32_t row = 0;
  // The slots the draw steps: L's first `live()` (all of L but for an untextured draw).
  int live() const { return tex != nullptr ? L::kCount : kPlain; }
  void start(int32_t first) {
    row = first;
    if constexpr (kPlain == L::kCount)
      for (Slot k : L::kSlots) e[k].start(pl[k], g, first);
    else
      for (int j = 0; j < live(); ++j) e[L::kSlots[j]].start(pl[L::kSlots[j]], g, first);
  }
  void rows(const RowBatch& batch) {
    const LightingSetup& lit = ctx.p->lighting;
    for (int j = 0; j < batch.n; ++j, ++row) {
      const int32_t x0 = batch.x0[j], x1 = batch.x1[j];
      Slots<uint32_t> v;
      if constexpr (kPlain == L::kCount)
        for (Slot k : L::kSlots) v[k] = e[k].at(x0), e[k].base += e[k].dy;
      else
        for (int i = 0; i < live(); ++i) {
          const Slot k = L::kSlots[i];
          v[k] = e[k].at(x0), e[k].base += e[k].dy;
        }
      if (x0 >= x1) continue;
      uint16_t* cp = ctx.rows.color_row(row);
      uint16_t* zp = ctx.rows.depth_row(row);
      const TexLevel* lv = nullptr;
      if (tex != nullptr) lv = &tex->tex->levels[tex->level >= 0 ? tex->level : textured_span_level(*tex, x0, row)];
      for (int32_t x = x0; x < x1; ++x) {
        const int32_t zz = g.clamped ? pl.depth.clamp(static_cast<int32_t>(v.depth)) : static_cast<int32_t>(v.depth);
        const uint16_t zv = static_cast<uint16_t>(zz >> kDepthFrac);
        if (!ctx.tested() || zv < zp[x]) {
          if (ctx.tested()) zp[x] = zv;
          if (tex != nullptr && !shaded) {
            cp[x] = textured_pixel(*tex, *lv, x, row, tex_color);
            if constexpr (kPlain == L::kCount)
              for (Slot k : L::kSlots) v[k] += e[k].dx;
            else
              for (int i = 0; i < live(); ++i) v[L::kSlots[i]] += e[L::kSlots[i]].dx;
            continue;
          }
          const auto value = [&](Slot k) {
            int32_t a = static_cast<int32_t>(v[k]);
            // q is in L for a textured draw's coordinates too; the normals and eye positions are
            // premultiplied (and so divided here) only where `perspective` asks for it.
            if constexpr (L::contains(Slot::kQ) && kPerspOn) a = perspective_correct(a, static_cast<int32_t>(v.q));
            return g.clamped ? pl[k].clamp(a) : a;
          };
          const int32_t nx = value(Slot::kNx), ny = value(Slot::kNy), nz = value(Slot::kNz);
          Vec3u nn = face;
          // Interpolated normals shrink; renormalise, falling back to the face normal when the
          // length is below 1/100 of unit (squared < 1e-4).
          // Armv6-M: the same exact squares from this object's one 32×32 → 64 multiply.
          const auto sq = [](int32_t c) {
            return kCompactCode ? mul64_local(c >> 12, c >> 12) : int64_t{c >> 12} * (c >> 12);
          };
          const int64_t l2 = sq(nx) + sq(ny) + sq(nz);  // unit ↦ 2^32
          if (l2 > (int64_t{1} << 32) / 10000) {
            Vec3u u;
            if (normalize(nx, ny, nz, &u)) nn = u;
          }
          const Vec3q pos{Q16_16::from_raw(value(Slot::kEx)), Q16_16::from_raw(value(Slot::kEy)),
                          Q16_16::from_raw(value(Slot::kEz))};
          if (tex != nullptr) {
            cp[x] = textured_pixel(*tex, *lv, x, row, tex_color_of(shade(lit, pos, nn)));
          } else {
            const ColorUnits c = to_units(shade(lit, pos, nn));
            cp[x] = ctx.dithered() ? pack565_dither<16>(c.r, c.g, c.b, x, row) : pack565(c);
          }
        }
        if constexpr (kPlain == L::kCount)
          for (Slot k : L::kSlots) v[k] += e[k].dx;
        else
          for (int i = 0; i < live(); ++i) v[L::kSlots[i]] += e[L::kSlots[i]].dx;
      }
    }
  }
};

// Lighting of one source triangle, before clipping splits it (every mode's).
struct Source {
  uint16_t color = 0;       // flat colour, or a constant Gouraud/Phong colour
  bool constant = false;    // one colour for the whole triangle
  ColorUnits flat_units{};  // flat: the units (dithered spans)
  Varyings var[3];          // per source vertex: the mode's slots (set by its light(), depth by the caller)
  Vec3u face{};
  bool shaded = true;        // textured Phong: lit per pixel (else tex_color everywhere)
  TexColor tex_color{};      // textured: the constant lit colour
  int q_shift = kTexQShift;  // textured, perspective: the premultiplication's shift

  // One lit colour c for the triangle, packed and as units; `constant` is the caller's choice.
  void set_flat(Rgb c) {
    flat_units = to_units(c);
    color = pack565(flat_units);
  }
};

// ---- lighting of a source triangle, per mode ---------------------------------------------------

// round((a + b + c)/3). Armv6-M: one out-of-line copy for the three coordinates (the parts
// with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE Q16_16 centroid_of(Q16_16 a, Q16_16 b, Q16_16 c) {
  return Q16_16::from_raw(static_cast<int32_t>(div_round(int64_t{a.raw()} + b.raw() + c.raw(), 3)));
}

// The flat lit colour of a source triangle: at its centroid, with the face normal.
[[maybe_unused]] Rgb flat_rgb(const Prepared& p, const uint16_t idx[3]) {
  const LightingSetup& lit = p.lighting;
  Vec3u n{};
  if (lit.needs_normal) n = face_normal(p, idx);
  Vec3q centre{};
  if (needs_position(lit)) {
    const Vec3q* pos = p.mesh->positions;
    auto avg = [](Q16_16 a, Q16_16 b, Q16_16 c) { return centroid_of(a, b, c); };
    const Vec3q mc{avg(pos[idx[0]].x, pos[idx[1]].x, pos[idx[2]].x), avg(pos[idx[0]].y, pos[idx[1]].y, pos[idx[2]].y),
                   avg(pos[idx[0]].z, pos[idx[1]].z, pos[idx[2]].z)};
    centre = eye_position(p.transform, mc);
  }
  return shade(lit, centre, n);
}

// The lighting inputs at source vertex i: its normal (face where the mesh has none) where the
// lighting reads normals and its eye position where it reads positions, else zero. Armv6-M: one
// out-of-line copy for Phong and textured lighting (the parts with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE void vertex_inputs(const Prepared& p, uint16_t i, Vec3u face, Vec3u* n,
                                                         Vec3q* e) {
  *n = p.lighting.needs_normal ? vertex_normal(p, i, face) : Vec3u{};
  *e = needs_position(p.lighting) ? eye_position(p.transform, p.mesh->positions[i]) : Vec3q{};
}

// Flat: one colour for the triangle.
[[maybe_unused]] void light_flat(const Prepared& p, const uint16_t idx[3], Source& s) {
  s.set_flat(flat_rgb(p, idx));
  s.constant = true;
}

// Gouraud: each vertex lit once (its packed colour cached in the vertex) unless the normals are
// per face; r, g, b with kColorFrac fraction bits.
[[maybe_unused]] void light_gouraud(const Prepared& p, const uint16_t idx[3], Source& s) {
  const LightingSetup& lit = p.lighting;
  const Mesh& mesh = *p.mesh;
  if (!lit.needs_normal && !needs_position(lit)) {
    s.set_flat(shade(lit, {}, {}));
    s.constant = true;
    return;
  }
  const bool per_face = mesh.normals == nullptr && lit.needs_normal;  // colours differ per triangle
  Vec3u face{};
  if (per_face) face = face_normal(p, idx);
  uint32_t w[3];
  for (int k = 0; k < 3; ++k) {
    PreparedVertex& v = p.vertices[idx[k]];
    if (!per_face && v.color != kUnlit) {
      w[k] = v.color;
      continue;
    }
    if constexpr (kCompactCode) {  // Armv6-M: the same inputs, from vertex_inputs()
      Vec3u n;
      Vec3q e;
      vertex_inputs(p, idx[k], face, &n, &e);
      w[k] = PackedColor::pack(to_units(shade(lit, e, n)));
      if (!per_face) v.color = w[k];
      continue;
    }
    const Vec3u n = lit.needs_normal ? vertex_normal(p, idx[k], face) : Vec3u{};
    const Vec3q e = needs_position(lit) ? eye_position(p.transform, mesh.positions[idx[k]]) : Vec3q{};
    w[k] = PackedColor::pack(to_units(shade(lit, e, n)));
    if (!per_face) v.color = w[k];
  }
  if (w[0] == w[1] && w[0] == w[2]) {
    s.color = PackedColor::pixel(w[0]);
    s.flat_units = PackedColor::units(w[0]);
    s.constant = true;
  }
  for (int k = 0; k < 3; ++k) {
    const ColorUnits u = PackedColor::units(w[k]);
    s.var[k].r = u.r >> (16 - kColorFrac);
    s.var[k].g = u.g >> (16 - kColorFrac);
    s.var[k].b = u.b >> (16 - kColorFrac);
  }
}

// Phong: the normals and eye positions of the vertices, and the face normal.
[[maybe_unused]] void light_phong(const Prepared& p, const uint16_t idx[3], Source& s) {
  const LightingSetup& lit = p.lighting;
  const Mesh& mesh = *p.mesh;
  if (!lit.needs_normal && !needs_position(lit)) {
    s.set_flat(shade(lit, {}, {}));
    s.constant = !p.dither;  // dithered spans shade per pixel
  }
  s.face = face_normal(p, idx);
  if constexpr (kCompactCode) {  // Armv6-M: the same inputs, from vertex_inputs()
    for (int k = 0; k < 3; ++k) {
      Vec3u n;
      Vec3q e;
      vertex_inputs(p, idx[k], s.face, &n, &e);
      s.var[k].nx = n.x.raw() * (1 << 14);
      s.var[k].ny = n.y.raw() * (1 << 14);
      s.var[k].nz = n.z.raw() * (1 << 14);
      s.var[k].ex = e.x.raw(), s.var[k].ey = e.y.raw(), s.var[k].ez = e.z.raw();
    }
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3u n = lit.needs_normal ? vertex_normal(p, idx[k], s.face) : Vec3u{};
    s.var[k].nx = n.x.raw() * (1 << 14);
    s.var[k].ny = n.y.raw() * (1 << 14);
    s.var[k].nz = n.z.raw() * (1 << 14);
    const Vec3q e = needs_position(lit) ? eye_position(p.transform, mesh.positions[idx[k]]) : Vec3q{};
    s.var[k].ex = e.x.raw(), s.var[k].ey = e.y.raw(), s.var[k].ez = e.z.raw();
  }
}

// Textured, every mode: the texture coordinates, and the lit colour as TexColor (1 for replace):
// Phong's normals and eye positions, or the colours of the vertices (flat: of the centroid).
[[maybe_unused]] void light_textured(const Prepared& p, const uint16_t idx[3], Source& s) {
  source_texcoords(p, idx, s.var);
  const LightingSetup& lit = p.lighting;
  const bool modulate = p.texture.function == TextureFunction::kModulate;
  const bool varies = modulate && (lit.needs_normal || needs_position(lit));
  s.constant = false;
  if (!modulate)
    s.tex_color = {65536, 65536, 65536};
  else if (!varies)
    s.tex_color = tex_color_of(shade(lit, {}, {}));
  if (compiled(feature::kPhongShading) && p.shading == ShadingMode::kPhong) {
    s.shaded = varies;
    if (varies) light_phong(p, idx, s);  // normals and eye positions
    s.constant = false;
    return;
  }
  TexColor c[3] = {s.tex_color, s.tex_color, s.tex_color};
  if (varies && compiled(feature::kFlatShading) && p.shading == ShadingMode::kFlat) {
    c[0] = c[1] = c[2] = tex_color_of(flat_rgb(p, idx));
  } else if (varies) {
    const Mesh& mesh = *p.mesh;
    const bool per_face = mesh.normals == nullptr && lit.needs_normal;
    Vec3u face{};
    if (per_face) face = face_normal(p, idx);
    if constexpr (kCompactCode) {  // Armv6-M: the same inputs, from vertex_inputs()
      for (int k = 0; k < 3; ++k) {
        PreparedVertex& v = p.vertices[idx[k]];
        if (!per_face && v.color != kUnlit) {
          c[k] = decode_tex_color(v.color);
          continue;
        }
        Vec3u n;
        Vec3q e;
        vertex_inputs(p, idx[k], face, &n, &e);
        const uint32_t w = encode_tex_color(tex_color_of(shade(lit, e, n)));
        if (!per_face) v.color = w;
        c[k] = decode_tex_color(w);
      }
    } else {
      for (int k = 0; k < 3; ++k) {
        PreparedVertex& v = p.vertices[idx[k]];
        if (!per_face && v.color != kUnlit) {
          c[k] = decode_tex_color(v.color);
          continue;
        }
        const Vec3u n = lit.needs_normal ? vertex_normal(p, idx[k], face) : Vec3u{};
        const Vec3q e = needs_position(lit) ? eye_position(p.transform, mesh.positions[idx[k]]) : Vec3q{};
        const uint32_t w = encode_tex_color(tex_color_of(shade(lit, e, n)));
        if (!per_face) v.color = w;
        c[k] = decode_tex_color(w);
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    s.var[k].r = static_cast<int32_t>(c[k].r);
    s.var[k].g = static_cast<int32_t>(c[k].g);
    s.var[k].b = static_cast<int32_t>(c[k].b);
  }
}

// ---- drawing a screen triangle ------------------------------------------------------------------
//
// Compiled per span pass: untextured colour (flat and Gouraud: a flat source is constant, so
// only its depth is read), untextured Phong, textured colour (flat and Gouraud) and textured Phong.

// The slots a mode interpolates.
template <ShadingMode M, bool kTextured>
struct ModeSlots {
  static constexpr bool kFlat = M == ShadingMode::kFlat;
  static constexpr bool kGouraud = M == ShadingMode::kGouraud;
  static constexpr bool kPhong = M == ShadingMode::kPhong;
  using Base = std::conditional_t<
      kFlat, SlotList<Slot::kDepth>,
      std::conditional_t<kGouraud, SlotList<Slot::kDepth, Slot::kR, Slot::kG, Slot::kB>,
                         SlotList<Slot::kDepth, Slot::kNx, Slot::kNy, Slot::kNz, Slot::kEx, Slot::kEy, Slot::kEz>>>;
  // Textured: Phong's slots and u, v; otherwise the lit colour (constant for flat) and u, v.
  using TexBase = std::conditional_t<kPhong, typename Base::template Plus<Slot::kU, Slot::kV>,
                                     SlotList<Slot::kDepth, Slot::kR, Slot::kG, Slot::kB, Slot::kU, Slot::kV>>;
  static constexpr bool kPerspective =
      kTextured ? (kTexPersp != precision::Perspective::kAffine || kPerspOn) : kPerspOn && !kFlat;
  using Slots0 = std::conditional_t<kTextured, TexBase, Base>;
  using List = std::conditional_t<kPerspective, typename Slots0::template Plus<Slot::kQ>, Slots0>;
};

// Armv6-M's one Phong span pass, textured or not: the untextured Phong list, then the textured
// list's other slots (u, v, and q where only the textured list holds it), so that an untextured
// draw steps its first kPlain slots alone.
struct PhongSlots {
  using Plain = ModeSlots<ShadingMode::kPhong, false>::List;
  using Textured = ModeSlots<ShadingMode::kPhong, true>::List;
  static constexpr bool kExtraQ = Textured::contains(Slot::kQ) && !Plain::contains(Slot::kQ);
  using List = std::conditional_t<kExtraQ, Plain::Plus<Slot::kU, Slot::kV, Slot::kQ>, Plain::Plus<Slot::kU, Slot::kV>>;
  static constexpr int kPlain = Plain::kCount;
  static constexpr bool same_slots() {
    for (Slot k : List::kSlots)
      if (!Textured::contains(k)) return false;
    return List::kCount == Textured::kCount;
  }
};
static_assert(PhongSlots::same_slots(), "the textured Phong list's slots, the untextured ones first");

// The span pass of a textured Phong triangle (lit per pixel); with tri == nullptr, of an
// untextured one (Armv6-M's one Phong pass), whose planes of u, v and q (if the untextured list
// lacks it) are never read. Armv6-M: one out-of-line copy for both (the parts with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE uint32_t walk_phong(const RasterContext& ctx, const Source& s,
                                                          const TriangleGradients& g, const Slots<Plane>& pl,
                                                          const TexturedTriangle* tri, const scanline::Triangle& t) {
  if constexpr (kCompactCode) {
    PhongShader<PhongSlots::List, PhongSlots::kPlain> sh{ctx, g, pl, s.face, tri, s.shaded, s.tex_color};
    return walk_rows(t, ctx, sh);
  } else {
    PhongShader<ModeSlots<ShadingMode::kPhong, true>::List> sh{ctx, g, pl, s.face, tri, s.shaded, s.tex_color};
    return walk_rows(t, ctx, sh);
  }
}

// A screen triangle's set-up: its gradients, its sorted edges, the planes of the slots of `list`
// and the host's coverage count.
[[gnu::always_inline]] inline void set_up_triangle_of(const RasterContext& ctx, const ScreenTriangle& st,
                                                      const Varyings* const a[3], SlotSpan list, TriangleGradients& g,
                                                      scanline::Triangle& t, Slots<Plane>& pl) {
  const Prepared& p = *ctx.p;
  make_gradients(st.x, st.y, st.area2, &g);
  scanline::sort_triangle(st.x, st.y, st.area2, &t);
  for (int j = 0; j < list.count; ++j) {
    const Slot k = list.slots[j];
    set_plane(g, (*a[0])[k], (*a[1])[k], (*a[2])[k], pl[k]);
  }
  if (kDiagnostics && p.coverage_counts != nullptr) count_coverage(ctx, t);
}
// Armv6-M only: its one out-of-line copy, for the textured pass and both Phong passes (the parts
// with the least flash).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE void set_up_triangle(const RasterContext& ctx, const ScreenTriangle& st,
                                                           const Varyings* const a[3], SlotSpan list,
                                                           TriangleGradients& g, scanline::Triangle& t,
                                                           Slots<Plane>& pl) {
  set_up_triangle_of(ctx, st, a, list, g, t, pl);
}

// Plane q as the span pass reads it: its value at pixel (0, 0) and its steps; draw_textured's
// conversion, out of line for Armv6-M (the parts with the least flash).
FIXSHADE_V6M_OUTLINE TexturedTriangle::Linear linear_of(const Plane& q, const TriangleGradients& g) {
  return TexturedTriangle::Linear{static_cast<uint32_t>(q.at(0, 0, g.px_ref, g.py_ref)), static_cast<uint32_t>(q.dx),
                                  static_cast<uint32_t>(q.dy)};
}

// A textured screen triangle, every mode: Phong lit per pixel, flat and Gouraud by their colours.
[[maybe_unused]] void draw_textured(RasterContext& ctx, const Source& s, const ScreenTriangle& st,
                                    const Varyings* const a[3]) {
  using Phong = ModeSlots<ShadingMode::kPhong, true>;
  using Colour = ModeSlots<ShadingMode::kGouraud, true>;
  static_assert(Phong::kPerspective == Colour::kPerspective, "textured lists hold q alike");
  constexpr bool kPerspective = Colour::kPerspective;
  const Prepared& p = *ctx.p;
  const bool phong = compiled(feature::kPhongShading) && p.shading == ShadingMode::kPhong;
  const SlotSpan list =
      phong ? SlotSpan{Phong::List::kSlots, Phong::List::kCount} : SlotSpan{Colour::List::kSlots, Colour::List::kCount};
  TriangleGradients g;
  scanline::Triangle t;
  Slots<Plane> pl;
  if constexpr (kCompactCode)
    set_up_triangle(ctx, st, a, list, g, t, pl);
  else
    set_up_triangle_of(ctx, st, a, list, g, t, pl);
  const TextureSetup& tex = p.texture;
  TexturedTriangle tri{};
  tri.z = linear_of(pl.depth, g);
  tri.u = linear_of(pl.u, g);
  tri.v = linear_of(pl.v, g);
  if (!phong) tri.r = linear_of(pl.r, g), tri.g = linear_of(pl.g, g), tri.b = linear_of(pl.b, g);
  if constexpr (kPerspective) tri.q = linear_of(pl.q, g);
  tri.ru = {pl.u.lo, pl.u.hi};
  tri.rv = {pl.v.lo, pl.v.hi};
  tri.color = ctx.rows.color;
  tri.depth = ctx.rows.depth;
  tri.color_stride = ctx.rows.color_stride;
  tri.depth_stride = ctx.rows.depth_stride;
  tri.band_y = ctx.rows.band_y;
  tri.tex = &tex;
  tri.perspective = kPerspective && kTexPersp != precision::Perspective::kAffine;
  tri.q_shift = s.q_shift;
  tri.color_perspective = kPerspective && kPerspOn && !phong;
  tri.depth_test = ctx.tested();
  tri.dither = ctx.dithered();
  tri.clamped = g.clamped;
  if (tex.level_count == 1) {
    tri.level = 0;
  } else if (!tri.perspective) {  // screen-linear coordinates: one level for the triangle
    uint32_t rho = 0;
    const int32_t steps[4] = {pl.u.dx, pl.u.dy, pl.v.dx, pl.v.dy};
    for (const int32_t d : steps) {
      const uint32_t m = d < 0 ? 0u - static_cast<uint32_t>(d) : static_cast<uint32_t>(d);
      rho = m > rho ? m : rho;
    }
    tri.level = mip_level(rho, tex.level_count);
  } else {
    tri.level = -1;
  }
  uint32_t covered = 0;
  if (phong) {
    covered = walk_phong(ctx, s, g, pl, &tri, t);
  } else {
    const bool fast = tex.fast && ctx.tested() && !ctx.dithered() && !g.clamped;
    if constexpr (kCompactCode) {
      // Armv6-M: one row walk for the three span loops (the parts with the least flash).
      TexturedRowsShader sh{tri, &textured_rows<TexLoop::kGeneric>};
      if (fast && tex.filter == TextureFilter::kNearest)
        sh.rows_of = &textured_rows<TexLoop::kFastNearest>;
      else if (fast && compiled(feature::kTextureBilinear))
        sh.rows_of = &textured_rows<TexLoop::kFastBilinear>;
      covered = walk_rows(t, ctx, sh);
    } else if (fast && tex.filter == TextureFilter::kNearest) {
      TexturedShader<TexLoop::kFastNearest> sh{tri};
      covered = walk_rows(t, ctx, sh);
    } else if (fast && compiled(feature::kTextureBilinear)) {
      TexturedShader<TexLoop::kFastBilinear> sh{tri};
      covered = walk_rows(t, ctx, sh);
    } else {
      TexturedShader<TexLoop::kGeneric> sh{tri};
      covered = walk_rows(t, ctx, sh);
    }
  }
  ctx.covered += covered;
  ++ctx.drawn;
}

// An untextured screen triangle (kPhong: lit per pixel; else flat or Gouraud).
template <bool kPhong>
[[maybe_unused]] FIXSHADE_V6M_OUTLINE void draw_untextured(RasterContext& ctx, const Source& s,
                                                           const ScreenTriangle& st, const Varyings* const a[3]) {
  using Md = ModeSlots<kPhong ? ShadingMode::kPhong : ShadingMode::kGouraud, false>;
  using List = typename Md::List;
  constexpr bool kPerspective = Md::kPerspective;
  if constexpr (kPhong && kCompactCode) {
    // Armv6-M: the textured Phong pass's set-up and span pass, without the texture (the parts
    // with the least flash). It steps the untextured list's slots alone, from the same planes,
    // so it draws the same pixels.
    static_assert(std::is_same_v<List, PhongSlots::Plain>, "the untextured Phong list");
    static_assert(List::kSlots[0] == Slot::kDepth, "depth first: a constant source sets up depth alone");
    // light_phong() sets `constant` only without dither, so a constant source never reaches the
    // Phong pass with its planes unset. A constant colour is Gouraud's (its flat units set).
    if (s.constant && !ctx.dithered()) {
      draw_untextured<false>(ctx, s, st, a);
      return;
    }
    TriangleGradients g;
    scanline::Triangle t;
    Slots<Plane> pl;
    set_up_triangle(ctx, st, a, {List::kSlots, List::kCount}, g, t, pl);
    ctx.covered += walk_phong(ctx, s, g, pl, nullptr, t);
    ++ctx.drawn;
    return;
  }
  // Armv6-M: the shared set-up's one out-of-line copy (the parts with the least flash), with the
  // same planes (depth alone for a constant source); other cores inline it.
  TriangleGradients g;
  if constexpr (!kCompactCode) make_gradients(st.x, st.y, st.area2, &g);
  scanline::Triangle t;
  if constexpr (!kCompactCode) scanline::sort_triangle(st.x, st.y, st.area2, &t);
  Slots<Plane> pl;
  // Flat-only builds: every source is constant.
  const bool constant = (!kPhong && !compiled(feature::kGouraudShading)) || s.constant;
  if constexpr (kCompactCode) {
    static_assert(List::kSlots[0] == Slot::kDepth, "depth first: a constant source sets up depth alone");
    set_up_triangle(ctx, st, a, {List::kSlots, constant ? 1 : List::kCount}, g, t, pl);
  } else {
    if (constant)
      set_plane(g, a[0]->depth, a[1]->depth, a[2]->depth, pl.depth);
    else
      for (Slot k : List::kSlots) set_plane(g, (*a[0])[k], (*a[1])[k], (*a[2])[k], pl[k]);
    if (kDiagnostics && ctx.p->coverage_counts != nullptr) count_coverage(ctx, t);
  }
  uint32_t covered = 0;
  // Armv6-M: a constant colour without dither takes the packed Gouraud pass with zero colour
  // steps, so it has no span loop of its own (the parts with the least flash): the packed word
  // of its units is its RGB565 colour (s.color) at every pixel, and depth is the same plane
  // stepped the same way (modulo 2^32). A sliver of constant colour takes the per-pixel path
  // below (slivers are rare).
  constexpr bool kConstantPacked = kCompactCode && kPacked;
  if (!kConstantPacked && constant && !ctx.dithered() && !(kCompactCode && g.clamped)) {
    ConstantShader sh{ctx, g, pl.depth, s.color};
    covered = walk_rows(t, ctx, sh);
  } else if constexpr (kPhong) {
    PhongShader<List> sh{ctx, g, pl, s.face};
    covered = walk_rows(t, ctx, sh);
  } else {
    using Colour = SlotList<Slot::kDepth, Slot::kR, Slot::kG, Slot::kB>;
    using Wide = std::conditional_t<kPerspective, Colour::Plus<Slot::kQ>, Colour>;
    // Dithered constant colour (Armv6-M: or a sliver): the per-pixel path with constant units.
    if (constant && !(kConstantPacked && !g.clamped && !ctx.dithered())) {
      const auto flat = [](int32_t u) { return Plane{u, 0, 0, u, u}; };
      pl.r = flat(s.flat_units.r >> (16 - kColorFrac));
      pl.g = flat(s.flat_units.g >> (16 - kColorFrac));
      pl.b = flat(s.flat_units.b >> (16 - kColorFrac));
      WideShader<Colour> sh{ctx, g, pl};
      covered = walk_rows(t, ctx, sh);
    } else if (kPacked && !g.clamped && !ctx.dithered()) {
      const PackedShader sh(ctx, g, pl, kConstantPacked && constant ? &s.flat_units : nullptr);
      covered = packed_walk(sh.tri, t, ctx.row_begin, ctx.row_end, ctx.width);
    } else {
      WideShader<Wide> sh{ctx, g, pl};
      covered = walk_rows(t, ctx, sh);
    }
  }
  ctx.covered += covered;
  ++ctx.drawn;
}

// A shading mode's per-triangle steps, chosen per draw.
struct ModeOps {
  void (*light)(const Prepared& p, const uint16_t idx[3], Source& s);  // sets the slots of `list` but depth
  void (*draw)(RasterContext& ctx, const Source& s, const ScreenTriangle& st, const Varyings* const a[3]);
  SlotSpan list;     // the slots the mode interpolates
  bool perspective;  // list holds q: the slots are premultiplied
  bool textured;
};

template <ShadingMode M, bool kTextured>
constexpr ModeOps mode_ops() {
  using Md = ModeSlots<M, kTextured>;
  ModeOps ops{};
  if constexpr (kTextured)
    ops.light = &light_textured;
  else if constexpr (Md::kFlat)
    ops.light = &light_flat;
  else if constexpr (Md::kGouraud)
    ops.light = &light_gouraud;
  else
    ops.light = &light_phong;
  if constexpr (kTextured)
    ops.draw = &draw_textured;
  else
    ops.draw = &draw_untextured<Md::kPhong>;
  ops.list = {Md::List::kSlots, Md::List::kCount};
  ops.perspective = Md::kPerspective;
  ops.textured = kTextured;
  return ops;
}

// The steps of a mode, textured or not (untextured where textures are not compiled).
template <ShadingMode M>
const ModeOps& ops_of(bool textured) {
  static constexpr ModeOps kPlain = mode_ops<M, false>();
  if constexpr (compiled(feature::kTexture)) {
    static constexpr ModeOps kTextured = mode_ops<M, true>();
    if (textured) return kTextured;
  }
  return kPlain;
}

// The steps of p's mode, which is compiled (prepare() refuses any other mode): a build
// with one shading mode has no choice to make.
const ModeOps& ops_of(const Prepared& p) {
  constexpr bool kFlat = compiled(feature::kFlatShading), kGouraud = compiled(feature::kGouraudShading),
                 kPhong = compiled(feature::kPhongShading);
  if constexpr (kFlat)
    if (p.shading == ShadingMode::kFlat || (!kGouraud && !kPhong)) return ops_of<ShadingMode::kFlat>(p.textured);
  if constexpr (kPhong)
    if (p.shading == ShadingMode::kPhong || !kGouraud) return ops_of<ShadingMode::kPhong>(p.textured);
  return ops_of<ShadingMode::kGouraud>(p.textured);
}

}  // namespace

// The triangles of a prepared draw (render.cpp's raster()): culling, clipping, and the steps of its
// mode, which prepare() has checked is compiled.
Status raster_triangles(const Prepared& p, const Target& target, DrawStats* stats) {
  const ModeOps& ops = ops_of(p);
  RasterContext ctx{};
  ctx.p = &p;
  ctx.rows = {target.color.data, target.depth.data, target.color.stride, target.depth.stride, target.band_y};
  ctx.width = target.frame_width;
  ctx.row_begin = target.band_y;
  ctx.row_end = target.band_y + target.color.height;
  ctx.depth_test = !compiled(feature::kNoDepthTest) || p.depth_test;
  ctx.dither = compiled(feature::kDither) && p.dither;
  ctx.cull = p.cull_back;
  const Mesh& mesh = *p.mesh;
  const PreparedVertex* vs = p.vertices;
  const int32_t band_top = ctx.row_begin * scanline::kSubpixel;
  const int32_t band_bottom = ctx.row_end * scanline::kSubpixel;
  constexpr int32_t kInside = -scanline::kMaxCoord;  // sy of every inside vertex is ≥ this
  uint32_t culled = 0, clipped = 0;

  for (uint32_t tri = 0; tri < mesh.triangle_count; ++tri) {
    const uint16_t idx[3] = {mesh.indices[3 * tri], mesh.indices[3 * tri + 1], mesh.indices[3 * tri + 2]};
    const PreparedVertex& v0 = vs[idx[0]];
    const PreparedVertex& v1 = vs[idx[1]];
    const PreparedVertex& v2 = vs[idx[2]];
    const int32_t y0 = v0.sy, y1 = v1.sy, y2 = v2.sy;
    const bool inside = y0 >= kInside && y1 >= kInside && y2 >= kInside;
    if (inside) {
      // y down: a counter-clockwise (front) triangle in GL's y-up NDC has area2 < 0 here.
      const int32_t x0 = v0.sx, x1 = v1.sx, x2 = v2.sx;
      const int64_t area2 = cross2(x1 - x0, y2 - y0, x2 - x0, y1 - y0);
      if (area2 == 0 || (ctx.cull && area2 > 0)) {
        ++culled;
        continue;
      }
      int32_t ymin = y0, ymax = y0;
      ymin = y1 < ymin ? y1 : ymin, ymax = y1 > ymax ? y1 : ymax;
      ymin = y2 < ymin ? y2 : ymin, ymax = y2 > ymax ? y2 : ymax;
      if (ymax + scanline::kHalf <= band_top || ymin - scanline::kHalf >= band_bottom) continue;
      const ScreenTriangle st{{x0, x1, x2}, {y0, y1, y2}, area2};
      Source s;
      ops.light(p, idx, s);
      s.var[0].depth = static_cast<int32_t>(v0.z);
      s.var[1].depth = static_cast<int32_t>(v1.z);
      s.var[2].depth = static_cast<int32_t>(v2.z);
      if (ops.perspective) {
        int32_t w[3];
        for (int k = 0; k < 3; ++k) {
          int32_t c[4];
          clip_coords(p.transform, mesh.positions[idx[k]], c);
          w[k] = c[3];
        }
        s.q_shift = premultiply(s.var, w, 3, ops.list, ops.textured);
      }
      if (kDiagnostics && p.trace != nullptr) {
        static constexpr int kCorner[3] = {0, 1, 2};
        trace(p, tri, idx, st, nullptr, kCorner);
      }
      const Varyings* const a[3] = {&s.var[0], &s.var[1], &s.var[2]};
      ops.draw(ctx, s, st, a);
      continue;
    }
    const int32_t o0 = v0.sy >= kInside ? 0 : (v0.sy & 63), o1 = v1.sy >= kInside ? 0 : (v1.sy & 63),
                  o2 = v2.sy >= kInside ? 0 : (v2.sy & 63);
    if ((o0 & o1 & o2) != 0) {
      ++culled;
      continue;
    }
    ++clipped;
    ClipVertex buf_a[12], buf_b[12];
    ClipVertex* poly = nullptr;
    const int n = clip_triangle(p, idx, static_cast<uint8_t>(o0 | o1 | o2), buf_a, buf_b, &poly);
    if (n < 3) continue;
    Source s;
    bool lit = false;
    // Screen positions and varyings of each polygon vertex.
    int32_t sx[12], sy[12], w[12];
    Varyings a[12];
    bool ok = true;
    for (int k = 0; k < n && ok; ++k) {
      if (poly[k].c[3] <= 0)
        ok = false;  // cannot happen after the near clip; be safe
      else {
        const ScreenVertex sv = project(p.transform, poly[k].c);
        sx[k] = sv.x, sy[k] = sv.y, a[k].depth = static_cast<int32_t>(sv.z), w[k] = poly[k].c[3];
      }
    }
    if (!ok) continue;
    for (int k = 1; k + 1 < n; ++k) {
      const int corner[3] = {0, k, k + 1};
      ScreenTriangle st{{sx[0], sx[k], sx[k + 1]}, {sy[0], sy[k], sy[k + 1]}, 0};
      const int32_t ex1 = st.x[1] - st.x[0], ey2 = st.y[2] - st.y[0], ex2 = st.x[2] - st.x[0], ey1 = st.y[1] - st.y[0];
      // Armv6-M: the exact products from this object's one 32×32 → 64 multiply (the parts with
      // the least flash; a clipped triangle is rare).
      st.area2 = kCompactCode ? mul64_local(ex1, ey2) - mul64_local(ex2, ey1) : cross2(ex1, ey2, ex2, ey1);
      if (st.area2 == 0 || (ctx.cull && st.area2 > 0)) continue;
      if (!lit) {
        ops.light(p, idx, s);
        for (int m = 0; m < n; ++m)
          for (int j = 0; j < ops.list.count; ++j)
            if (const Slot sl = ops.list.slots[j]; sl != Slot::kDepth && sl != Slot::kQ)
              a[m][sl] = combine(poly[m].bary, s.var[0][sl], s.var[1][sl], s.var[2][sl]);
        if (ops.perspective) s.q_shift = premultiply(a, w, n, ops.list, ops.textured);
        lit = true;
      }
      if (kDiagnostics && p.trace != nullptr) trace(p, tri, idx, st, poly, corner);
      const Varyings* const a3[3] = {&a[corner[0]], &a[corner[1]], &a[corner[2]]};
      ops.draw(ctx, s, st, a3);
    }
  }
  if (stats != nullptr) {
    stats->triangles_in += mesh.triangle_count;
    stats->triangles_culled += culled;
    stats->triangles_clipped += clipped;
    stats->triangles_drawn += ctx.drawn;
    stats->pixels_covered += ctx.covered;
  }
  return Status::kOk;
}

}  // namespace fixshade::internal
