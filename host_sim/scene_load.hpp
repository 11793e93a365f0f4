// SPDX-License-Identifier: MIT
// host_sim/scene_load.hpp — the JSON scene file (docs/scene-format.md) into a SceneD.
//
// Strict: unknown keys, wrong types, non-finite numbers, values outside their documented
// ranges, and coordinates the library's Q16.16 cannot hold (|v| ≥ 32768 in model, world
// or eye space) are errors. Every error names the file and, where one applies, the line:
//   "scenes/foo.json, line 12: lights[2].kc: must be >= 0 (got -1)"
// and for a mesh file "scenes/foo.json, line 30: meshes[1].obj: scenes/x.obj, line 7: ...".
// Never throws.
#pragma once

#include <string>

#include "scene.hpp"

namespace fixshade::host {

// Loads the scene file at path; OBJ paths in it are relative to its directory.
// On failure returns false, sets *error, and *out is unspecified.
bool load_scene(const std::string& path, SceneD* out, std::string* error);

// The same from text already in memory (fuzzing, tests); path names the file in messages
// and is the base for relative OBJ paths.
bool load_scene_text(const std::string& text, const std::string& path, SceneD* out, std::string* error);

// RGB565 of a linear colour in [0, 1]: round(31·r), round(63·g), round(31·b), clamped.
uint16_t rgb565_of(double r, double g, double b);

}  // namespace fixshade::host
