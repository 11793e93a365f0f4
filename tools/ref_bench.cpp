// SPDX-License-Identifier: MIT
// fixshade_ref_bench — renders one frame of a scene with the library (for its traced
// triangles), then the double reference once, so that callgrind can count the reference's
// instructions alone (tools/effects-report toggles collection on
// fixshade::host::render_reference). Prints the effect sets the reference used and skipped.
//
//   fixshade_ref_bench SCENE.json [--general] [--shading flat|gouraud|phong]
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
        "usage: fixshade_ref_bench SCENE.json [--general] [--shading flat|gouraud|phong]\n"
        "  Renders the scene with the library, then with the double reference; --general\n"
        "  makes the reference evaluate every term (ReferenceOptions::specialise = false).\n");
    return argc < 2 ? 2 : 0;
  }
  bool general = false;
  int mode = -1;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--general") == 0) {
      general = true;
    } else if (std::strcmp(argv[i], "--shading") == 0 && i + 1 < argc) {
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
  ReferenceOptions opt;
  opt.specialise = !general;
  ReferenceFrame ref;
  if (!render_reference(fs.snapped, frame.traces, &ref, &error, opt)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  fixshade::EffectMask used = 0, skipped = ~fixshade::EffectMask{0};
  for (fixshade::EffectMask m : ref.effects) used |= m, skipped &= reference_skipped(m);
  if (ref.effects.empty()) skipped = 0;
  std::printf("reference %s skipped %s\n", effect_names(used).c_str(), effect_names(skipped).c_str());
  return 0;
}
