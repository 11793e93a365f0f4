// SPDX-License-Identifier: MIT
// ppm_compare ACTUAL EXPECTED: compares two images (binary PPM, or any format stb_image reads)
// pixel by pixel. Exit 0 when they have the same size and pixels; 1 when they differ (prints
// how many pixels and the first few); 2 on usage or unreadable files. The expected image must
// not be blank (fewer than 2 distinct colours): a blank reference would match a blank screen.
#include <cstdio>
#include <cstring>
#include <set>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNM
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace {

struct Image {
  int width = 0, height = 0;
  unsigned char* rgb = nullptr;
  ~Image() { stbi_image_free(rgb); }
};

bool load(const char* path, Image* img) {
  int channels = 0;
  img->rgb = stbi_load(path, &img->width, &img->height, &channels, 3);
  if (img->rgb == nullptr) {
    std::fprintf(stderr, "ppm_compare: %s: %s\n", path, stbi_failure_reason());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf(
        "Usage: ppm_compare ACTUAL EXPECTED\n"
        "Compares two images (binary PPM or PNG) pixel by pixel: exit 0 when equal, 1 when they\n"
        "differ or EXPECTED is blank (fewer than 2 colours), 2 when a file cannot be read.\n");
    return 0;
  }
  if (argc != 3) {
    std::fprintf(stderr, "usage: ppm_compare ACTUAL EXPECTED (see --help)\n");
    return 2;
  }
  Image actual, expected;
  if (!load(argv[1], &actual) || !load(argv[2], &expected)) return 2;
  if (actual.width != expected.width || actual.height != expected.height) {
    std::fprintf(stderr, "ppm_compare: %s is %dx%d, %s is %dx%d\n", argv[1], actual.width, actual.height, argv[2],
                 expected.width, expected.height);
    return 1;
  }
  std::set<unsigned> colours;
  long differing = 0;
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const unsigned char* a = actual.rgb + 3 * (static_cast<long>(y) * expected.width + x);
      const unsigned char* e = expected.rgb + 3 * (static_cast<long>(y) * expected.width + x);
      colours.insert(static_cast<unsigned>(e[0] << 16 | e[1] << 8 | e[2]));
      if (std::memcmp(a, e, 3) == 0) continue;
      if (differing < 10)
        std::fprintf(stderr, "ppm_compare: (%d, %d): %u %u %u, expected %u %u %u\n", x, y, a[0], a[1], a[2], e[0], e[1],
                     e[2]);
      ++differing;
    }
  if (colours.size() < 2) {
    std::fprintf(stderr, "ppm_compare: %s is blank (one colour)\n", argv[2]);
    return 1;
  }
  if (differing != 0) {
    std::fprintf(stderr, "ppm_compare: %ld of %d pixels differ\n", differing, expected.width * expected.height);
    return 1;
  }
  std::printf("ppm_compare: %dx%d, %zu colours, identical\n", expected.width, expected.height, colours.size());
  return 0;
}
