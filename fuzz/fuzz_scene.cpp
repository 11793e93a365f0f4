// SPDX-License-Identifier: MIT
// fuzz/fuzz_scene.cpp — arbitrary bytes as a JSON scene through load_scene_text, and every
// scene it accepts quantised (make_fixed_scene) and rendered by the library and the double
// reference at a small frame size.
//
// OBJ paths in the scene resolve against fuzz/data/ (a few small committed OBJ
// and MTL files), so scenes that name "cube.obj" exercise the OBJ path too. Properties:
// the loader always returns, a rejection has a message naming the scene file, and an
// accepted scene is either quantised and rendered or refused with a message.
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
  if (!load_scene_text(text, path, &scene, &error)) {
    if (error.find("fuzz.json") == std::string::npos) fail("the message does not name the scene file");
    return 0;
  }
  // Keep each run cheap: a small frame, and skip scenes with huge meshes.
  size_t tris = 0;
  for (const MeshD& m : scene.meshes) tris += m.indices.size() / 3;
  if (tris > 20000) return 0;
  scene.width = scene.width > 24 ? 24 : scene.width;
  scene.height = scene.height > 18 ? 18 : scene.height;
  RunOptions opt;
  SceneRun run;
  if (!run_scene(scene, opt, &run, &error)) {
    if (error.empty()) fail("a refused scene has no message");
    return 0;
  }
  if (run.fixed.color.size() != static_cast<size_t>(scene.width * scene.height)) fail("frame size");
  return 0;
}
