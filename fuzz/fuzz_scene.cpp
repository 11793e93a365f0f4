// SPDX-License-Identifier: MIT
// fuzz/fuzz_scene.cpp — arbitrary bytes as a JSON scene through load_scene_text, and every
// scene it accepts quantised (make_fixed_scene) and rendered by the library and the double
// reference at a small frame size.
//
// OBJ paths in the scene resolve against fuzz/data/ (a few small committed OBJ and MTL
// files), so scenes that name "cube.obj" exercise the OBJ path too. Properties: the loader
// always returns; a rejection names the scene file and quotes input boundedly; an accepted
// scene quantises at its own size (the loader promised that every value it let through
// draws) and, at the small size, renders whenever it quantises there.
#include <cstdint>
#include <string>

#include "fixed_scene.hpp"
#include "fuzz_input.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

#ifndef FIXSHADE_FUZZ_OBJ_DIR
#define FIXSHADE_FUZZ_OBJ_DIR "."
#endif

using fixshade::fuzz::fail;
using namespace fixshade::host;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = std::string(FIXSHADE_FUZZ_OBJ_DIR) + "/fuzz.json";
  SceneD scene;
  std::string error;
  WorkBudget budget;
  budget.triangles = 20000;  // keep each run cheap
  if (!load_scene_text(text, path, &scene, &error, budget)) {
    if (error.find("fuzz.json") == std::string::npos) fail("the message does not name the scene file");
    if (error.size() > 4096) fail("an unbounded message", static_cast<long>(error.size()));
    return 0;
  }
  {
    FixedScene f;
    if (!make_fixed_scene(scene, &f, &error)) fail("the loader accepted a scene that does not quantise");
  }
  scene.width = scene.width > 24 ? 24 : scene.width;
  scene.height = scene.height > 18 ? 18 : scene.height;
  FixedScene small;
  if (!make_fixed_scene(scene, &small, &error)) return 0;  // e.g. a field of view too narrow for 24 x 18
  RunOptions opt;
  SceneRun run;
  if (!run_scene(scene, opt, &run, &error)) fail("a scene that quantises is refused when drawn");
  if (run.fixed.color.size() != static_cast<size_t>(scene.width * scene.height)) fail("frame size");
  return 0;
}
