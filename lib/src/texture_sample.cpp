// SPDX-License-Identifier: MIT
// Texture sampling (internal/texture.hpp): one copy for the untextured-light and the textured
// span paths.
#include "fixshade/internal/texture.hpp"

namespace fixshade::internal {

constexpr uint16_t kGrey4Rgb565[16] = {grey4_rgb565(0),  grey4_rgb565(1),  grey4_rgb565(2),  grey4_rgb565(3),
                                       grey4_rgb565(4),  grey4_rgb565(5),  grey4_rgb565(6),  grey4_rgb565(7),
                                       grey4_rgb565(8),  grey4_rgb565(9),  grey4_rgb565(10), grey4_rgb565(11),
                                       grey4_rgb565(12), grey4_rgb565(13), grey4_rgb565(14), grey4_rgb565(15)};

uint32_t sample(const TextureSetup& t, const TexLevel& l, int32_t u, int32_t v) {
  const int32_t iu = u >> kTexFrac, iv = v >> kTexFrac;  // floor
  if (t.filter == TextureFilter::kNearest) return nearest_spread(texel(t, l, wrap_index(l.s, iu), wrap_index(l.t, iv)));
  const uint32_t uf = static_cast<uint32_t>(u >> (kTexFrac - kWeight)) & (kWeightOne - 1);
  const uint32_t vf = static_cast<uint32_t>(v >> (kTexFrac - kWeight)) & (kWeightOne - 1);
  const int32_t x0 = wrap_index(l.s, iu), x1 = wrap_index(l.s, iu + 1);
  const int32_t y0 = wrap_index(l.t, iv), y1 = wrap_index(l.t, iv + 1);
  return bilinear(texel(t, l, x0, y0), texel(t, l, x1, y0), texel(t, l, x0, y1), texel(t, l, x1, y1), uf, vf);
}

}  // namespace fixshade::internal
