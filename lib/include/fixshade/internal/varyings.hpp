// SPDX-License-Identifier: MIT
// fixshade/internal/varyings.hpp — the values a triangle interpolates, by name.
//
// Every varying is a raw int32 in the format named below; a vertex carries a Varyings, a
// triangle a Slots<Plane> (setup.hpp), a span Slots<uint32_t> values being stepped. Which slots a
// draw interpolates is a SlotList chosen per compiled span loop (raster.cpp), so a loop over a
// list touches exactly the live slots and nothing else.
//
//   depth        depth·2^F + 2^(F−1) (F = depth_frac_bits, so >> F rounds), in
//                [2^(F−1), 65535.5·2^F] ⊂ [0, 2^30]: a few raw units of overshoot never wrap it
//   r, g, b      colour in LSB units with C fraction bits: (k·c + ½)·2^C, k = 31, 63, 31
//   nx, ny, nz   the eye-space normal, Q2.14 components ·2^14 (Phong)
//   ex, ey, ez   the eye-space position, Q16.16 (Phong, for positional lights and a local viewer)
//   u, v         texture coordinates in texels of the base level ·2^16 (textured draws)
//   lx, ly, lz   a light-space position: shadow-map texel coordinates ·2^16 and depth (shadows)
//   q            2^28·w_min/w, the perspective weight (perspective-correct builds and textures)
//
// Perspective-correct slots are interpolated premultiplied by q and divided by q per pixel (or
// every N pixels); depth and q themselves are screen-linear.
#pragma once

#include <cstdint>
#include <new>
#include <type_traits>

#include "fixshade/config.hpp"

namespace fixshade::internal {

enum class Slot : uint8_t { kDepth, kR, kG, kB, kNx, kNy, kNz, kEx, kEy, kEz, kU, kV, kLx, kLy, kLz, kQ };
inline constexpr int kSlotCount = 16;

template <typename T>
struct Slots {
  T depth;
  T r, g, b;
  T nx, ny, nz;
  T ex, ey, ez;
  T u, v;
  T lx, ly, lz;
  T q;

  static constexpr T Slots::*kMember[kSlotCount] = {
      &Slots::depth, &Slots::r,  &Slots::g, &Slots::b, &Slots::nx, &Slots::ny, &Slots::nz, &Slots::ex,
      &Slots::ey,    &Slots::ez, &Slots::u, &Slots::v, &Slots::lx, &Slots::ly, &Slots::lz, &Slots::q};
  constexpr T& operator[](Slot s) {
    if constexpr (kCompactCode) return *std::launder(reinterpret_cast<T*>(byte_of(s)));
    return this->*kMember[static_cast<int>(s)];
  }
  constexpr const T& operator[](Slot s) const { return const_cast<Slots&>(*this)[s]; }

 private:
  // Armv6-M: a slot's address from its index, not from a table of member pointers per T (the
  // parts with the least flash): the members are consecutive Ts, the first at the start.
  unsigned char* byte_of(Slot s) {
    static_assert(std::is_standard_layout_v<Slots> && sizeof(Slots) == kSlotCount * sizeof(T), "no padding");
    return reinterpret_cast<unsigned char*>(this) + static_cast<int>(s) * sizeof(T);
  }
};

using Varyings = Slots<int32_t>;

// A compile-time list of slots: `for (Slot s : L::kSlots)` visits them in order (and unrolls).
template <Slot... S>
struct SlotList {
  static constexpr int kCount = sizeof...(S);
  static constexpr Slot kSlots[kCount] = {S...};
  // The same list with more slots appended.
  template <Slot... T>
  using Plus = SlotList<S..., T...>;
  static constexpr bool contains(Slot s) {
    for (Slot x : kSlots)
      if (x == s) return true;
    return false;
  }
};

}  // namespace fixshade::internal
