// SPDX-License-Identifier: MIT
// host_sim/ref_texture.cpp — see ref_texture.hpp.
#include "ref_texture.hpp"

#include <algorithm>
#include <cmath>

namespace fixshade::host {

namespace {
long wrap(long i, long n, fixshade::Wrap w) {
  if (w == fixshade::Wrap::kClamp) return std::clamp(i, 0L, n - 1);
  return ((i % n) + n) % n;
}
}  // namespace

TexRgb ref_texel(const TextureD& t, int k, long i, long j) {
  const TextureD::Level& l = t.levels[static_cast<size_t>(k)];
  const long x = wrap(i, l.width, t.wrap_s), y = wrap(j, l.height, t.wrap_t);
  const uint16_t c = l.rgb565[static_cast<size_t>(y * l.width + x)];
  return {(c >> 11) / 31.0, ((c >> 5) & 63) / 63.0, (c & 31) / 31.0};
}

TexRgb ref_sample(const TextureD& t, int k, double s, double tt) {
  const TextureD::Level& l = t.levels[static_cast<size_t>(k)];
  const double u = s * l.width, v = tt * l.height;
  if (t.filter == fixshade::TextureFilter::kNearest)
    return ref_texel(t, k, static_cast<long>(std::floor(u)), static_cast<long>(std::floor(v)));
  const double x = u - 0.5, y = v - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double a = std::floor((x - fx) * 32) / 32, b = std::floor((y - fy) * 32) / 32;  // quantised weights
  const long i = static_cast<long>(fx), j = static_cast<long>(fy);
  const TexRgb c00 = ref_texel(t, k, i, j), c10 = ref_texel(t, k, i + 1, j), c01 = ref_texel(t, k, i, j + 1),
               c11 = ref_texel(t, k, i + 1, j + 1);
  const auto mix = [&](double p, double q, double r, double w) {
    return (1 - a) * (1 - b) * p + a * (1 - b) * q + (1 - a) * b * r + a * b * w;
  };
  return {mix(c00.r, c10.r, c01.r, c11.r), mix(c00.g, c10.g, c01.g, c11.g), mix(c00.b, c10.b, c01.b, c11.b)};
}

int ref_mip_level(const TextureD& t, double rho) {
  const int last = static_cast<int>(t.levels.size()) - 1;
  if (last == 0 || !(rho > std::sqrt(2.0))) return 0;
  const int d = static_cast<int>(std::ceil(std::log2(rho) + 0.5)) - 1;
  return std::min(d, last);
}

TexRgb ref_ideal(const TextureD& t, double x, double y, double rho,
                 const std::function<void(double, double, double*, double*)>& st) {
  const int n = std::clamp(static_cast<int>(std::ceil(4 * rho)), 4, 32);
  const TextureD::Level& l = t.levels[0];
  TexRgb sum;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double s = 0, tt = 0;
      st(x + (i + 0.5) / n, y + (j + 0.5) / n, &s, &tt);
      const TexRgb c =
          ref_texel(t, 0, static_cast<long>(std::floor(s * l.width)), static_cast<long>(std::floor(tt * l.height)));
      sum.r += c.r, sum.g += c.g, sum.b += c.b;
    }
  const double inv = 1.0 / (n * n);
  return {sum.r * inv, sum.g * inv, sum.b * inv};
}

FeatureMask ref_texture_features(const SceneD& scene, const MeshD& mesh) {
  if (mesh.texture < 0 || static_cast<size_t>(mesh.texture) >= scene.textures.size()) return 0;
  const TextureD& t = scene.textures[static_cast<size_t>(mesh.texture)];
  FeatureMask f = feature::kTexture;
  if (t.filter == fixshade::TextureFilter::kBilinear) f |= feature::kTextureBilinear;
  if (t.format != fixshade::TexelFormat::kRgb565) f |= feature::kTextureFormats;
  if (t.levels.size() > 1) f |= feature::kMipmap;
  return f;
}

FeatureMask ref_draw_features(const SceneD& scene, const MeshD& mesh, FeatureMask lit_features) {
  const FeatureMask tf = ref_texture_features(scene, mesh);
  const bool replace = tf != 0 && mesh.texture_function == fixshade::TextureFunction::kReplace;
  return (replace ? 0 : lit_features) | tf;
}

}  // namespace fixshade::host
