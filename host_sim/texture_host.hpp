// SPDX-License-Identifier: MIT
// host_sim/texture_host.hpp — textures on the host: from image files (stb_image: PNG, JPEG,
// TGA, BMP, …) or procedural patterns to a TextureD in one of the library's formats, with an
// optional mipmap chain, and the library's view of a TextureD.
//
// Conversion to the formats (each rounds to nearest):
//   kRgb565    each channel of the 8-bit image to round(c·k/255), k = 31, 63, 31
//   kIndexed8  the image's RGB565 colours, at most 256 of them (else an error naming the count):
//              the palette lists them in order of first appearance, padded with 0 to 256
//   kGrey4     luma 0.299 r + 0.587 g + 0.114 b of the 8-bit image, to round(15·luma/255)
// Mipmap level k + 1 averages 2×2 texels of level k (the last row or column of an odd size is
// averaged with its clamped neighbour) per RGB565 channel, rounded; kIndexed8 then takes the
// palette entry nearest to the average (squared distance in 565 units), kGrey4 averages levels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fixshade/texture.hpp"
#include "scene.hpp"

namespace fixshade::host {

struct TextureOptions {
  fixshade::TexelFormat format = fixshade::TexelFormat::kRgb565;
  fixshade::Wrap wrap_s = fixshade::Wrap::kRepeat, wrap_t = fixshade::Wrap::kRepeat;
  fixshade::TextureFilter filter = fixshade::TextureFilter::kBilinear;
  bool mipmap = false;
};

// From 8-bit RGB pixels, row 0 first (as they will be stored: t = 0 is row 0). False with
// *error for sizes outside [1, 4096] or an indexed8 image with more than 256 colours.
bool make_texture(const uint8_t* rgb, int width, int height, const std::string& source, const TextureOptions& options,
                  TextureD* out, std::string* error);

// An image file through stb_image, its bottom row stored first (t = 0 at the image's bottom).
// False with *error naming the file and stb_image's reason.
bool load_texture_file(const std::string& path, const TextureOptions& options, TextureD* out, std::string* error);

// A checkerboard of `squares` × `squares` squares alternating colours a and b (8-bit RGB), size
// × size texels, square (0, 0) in colour a.
bool checker_texture(int size, int squares, const uint8_t a[3], const uint8_t b[3], const TextureOptions& options,
                     TextureD* out, std::string* error);

// The library's Texture over a TextureD (which must outlive it): points at its bytes.
struct LibraryTexture {
  std::vector<fixshade::TextureLevel> levels;
  fixshade::Texture texture{};
};
void to_library(const TextureD& t, LibraryTexture* out);

}  // namespace fixshade::host
