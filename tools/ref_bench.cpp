// SPDX-License-Identifier: MIT
// fixshade_ref_bench — renders one frame of a scene with the library (for its traced
// triangles), then the double reference once, so that callgrind can count the reference's
// instructions alone (callgrind with collection toggled on fixshade::host::render_reference).
// Prints the lighting features the reference evaluated.
//
//   fixshade_ref_bench SCENE.json [--shading flat|gouraud|phong]
#include <cstdio>
#include <cstring>
#include <string>

#include "fixed_scene.hpp"
#include "reference.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

int main(int argc, char** argv) {
  using namespace fixshade::host;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::printf(
        "usage: fixshade_ref_bench SCENE.json [--shading flat|gouraud|phong]\n"
        "  Renders the scene with the library, then with the double reference.\n");
    return argc < 2 ? 2 : 0;
  }
  int mode = -1;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--shading") == 0 && i + 1 < argc) {
      const std::string m = argv[++i];
      mode = m == "flat" ? 0 : m == "gouraud" ? 1 : m == "phong" ? 2 : -2;
      if (mode == -2) {
        std::fprintf(stderr, "fixshade_ref_bench: bad shading %s\n", m.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr, "fixshade_ref_bench: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  SceneD scene;
  std::string error;
  if (!load_scene(argv[1], &scene, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (mode >= 0) scene.shading = static_cast<Shading>(mode);
  FixedScene fs;
  FixedFrame frame;
  if (!make_fixed_scene(scene, &fs, &error) || !render_fixed(fs, HostRenderOptions{true, false}, &frame, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  ReferenceFrame ref;
  if (!render_reference(fs.snapped, frame.traces, &ref, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  fixshade::FeatureMask used = 0;
  for (fixshade::FeatureMask m : ref.features) used |= m;
  std::printf("reference %s\n", feature_names(used).c_str());
  return 0;
}
