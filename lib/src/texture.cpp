// SPDX-License-Identifier: MIT
// Textures: validation and the per-draw sampling set-up (internal/texture.hpp).
#include "fixshade/texture.hpp"

#include "fixshade/internal/texture.hpp"

namespace fixshade {

namespace {
constexpr bool is_pow2(int32_t n) {
  return n > 0 && (n & (n - 1)) == 0;
}
// Size of level k of an axis of level-0 size n: max(1, floor(n/2^k)).
constexpr int32_t level_size(int32_t n, int k) {
  const int32_t s = n >> k;
  return s < 1 ? 1 : s;
}
int32_t row_bytes(TexelFormat f, int32_t width) {
  switch (f) {
    case TexelFormat::kRgb565:
      return 2 * width;
    case TexelFormat::kIndexed8:
      return width;
    case TexelFormat::kGrey4:
      return (width + 1) / 2;
  }
  return 0;
}
}  // namespace

FIXSHADE_V6M_COLD Status Texture::validate() const {
  if (levels == nullptr || level_count < 1 || level_count > kMaxTextureLevels) return Status::kBadTexture;
  if (format != TexelFormat::kRgb565 && format != TexelFormat::kIndexed8 && format != TexelFormat::kGrey4)
    return Status::kBadTexture;
  if ((wrap_s != Wrap::kRepeat && wrap_s != Wrap::kClamp) || (wrap_t != Wrap::kRepeat && wrap_t != Wrap::kClamp) ||
      (filter != TextureFilter::kNearest && filter != TextureFilter::kBilinear))
    return Status::kBadTexture;
  const int32_t w0 = levels[0].width, h0 = levels[0].height;
  if (w0 < 1 || h0 < 1 || w0 > kMaxTextureDim || h0 > kMaxTextureDim) return Status::kBadTexture;
  if (format == TexelFormat::kIndexed8 && palette == nullptr) return Status::kBadTexture;
  for (int k = 0; k < level_count; ++k) {
    const TextureLevel& l = levels[k];
    if (l.texels == nullptr || l.width != level_size(w0, k) || l.height != level_size(h0, k))
      return Status::kBadTexture;
    if (k > 0 && levels[k - 1].width == 1 && levels[k - 1].height == 1) return Status::kBadTexture;  // past 1×1
  }
  return Status::kOk;
}

namespace internal {

namespace {
// One copy for both axes of every level.
[[gnu::noinline]] TexAxis make_axis(int32_t size, Wrap wrap) {
  TexAxis a{};
  a.size = size;
  a.pow2 = is_pow2(size);
  a.mask = static_cast<uint32_t>(size - 1);
  a.recip =
      static_cast<uint32_t>(((uint64_t{1} << 32) + static_cast<uint64_t>(size) - 1) / static_cast<uint64_t>(size));
  a.bias = size * ((65536 + size - 1) / size);
  a.wrap = wrap;
  return a;
}
// round(n_k·2^30/n_0).
[[gnu::noinline]] int32_t scale30(int32_t nk, int32_t n0) {
  return static_cast<int32_t>(((int64_t{nk} << 30) + n0 / 2) / n0);
}
}  // namespace

FIXSHADE_V6M_COLD void prepare_texture(const TextureStage& stage, TextureSetup* out) {
  const Texture& t = *stage.texture;
  TextureSetup& s = *out;
  s = TextureSetup{};
  s.format = t.format;
  s.filter = t.filter;
  s.function = stage.function;
  s.palette = t.palette;
  s.level_count = t.level_count <= kStoredLevels ? t.level_count : static_cast<uint8_t>(kStoredLevels);
  s.width0 = t.levels[0].width;
  s.height0 = t.levels[0].height;
  s.fast = t.format == TexelFormat::kRgb565 && t.wrap_s == Wrap::kRepeat && t.wrap_t == Wrap::kRepeat;
  for (int k = 0; k < s.level_count; ++k) {
    const TextureLevel& l = t.levels[k];
    TexLevel& d = s.levels[k];
    d.texels = static_cast<const uint8_t*>(l.texels);
    d.s = make_axis(l.width, t.wrap_s);
    d.t = make_axis(l.height, t.wrap_t);
    d.row_bytes = row_bytes(t.format, l.width);
    d.scale_s30 = scale30(l.width, s.width0);
    d.scale_t30 = scale30(l.height, s.height0);
    d.log2_width = static_cast<uint8_t>(31 - math_detail::clz32(l.width));
    d.index = static_cast<uint8_t>(k);
    s.fast = s.fast && d.s.pow2 && d.t.pow2;
  }
}

}  // namespace internal

}  // namespace fixshade
