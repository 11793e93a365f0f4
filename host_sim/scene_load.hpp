// SPDX-License-Identifier: MIT
// host_sim/scene_load.hpp — the JSON scene file (docs/scene-format.md) into a SceneD, an OBJ
// file framed as a scene, and the simulator's work budget.
//
// Strict: unknown keys, keys given twice (compared decoded), wrong types, non-finite numbers,
// values outside their documented ranges, coordinates the library's Q16.16 cannot hold
// (|v| ≥ 32768 in model, world or eye space), and values inside their ranges that the fixed
// formats or the library still refuse (a field of view that rounds to 180°, a depth range
// below the Q16.16 step, …: the scene is quantised while loading) are errors. Every error
// names the file and, where one applies, the line, and quotes input only boundedly:
//   "scenes/foo.json, line 12: lights[2].kc: must be in [0, 32767] (got -1)"
// and for a mesh file "scenes/foo.json, line 30: meshes[1].obj: scenes/x.obj, line 7: ...".
// Lines end at \n, \r\n and a lone \r. Memory is bounded by the file size and the work
// budget; running out of it is an error naming the file. Never throws.
#pragma once

#include <cstdint>
#include <string>

#include "scene.hpp"

namespace fixshade::host {

// What one run (a scene in one shading mode) may cost the simulator. Triangles are checked
// while loading (they bound its memory), the rest by check_work before rendering. Defaults
// in docs/scene-format.md ("Work budget"); fixshade_sim raises each with an option.
struct WorkBudget {
  uint64_t triangles = uint64_t{1} << 20;    // Σ over draws (--max-triangles)
  uint64_t pixel_draws = uint64_t{1} << 28;  // width × height × draws (--max-pixel-draws)
  uint64_t fragments = uint64_t{1} << 28;    // Σ over triangles of their screen boxes (--max-fragments)
};

// What a scene asks for, as check_work counts it.
struct WorkEstimate {
  uint64_t draws = 0, triangles = 0, pixel_draws = 0;
  // Σ over triangles of the frame pixels their screen bounding box covers (the whole frame
  // for a triangle crossing the eye plane): an upper bound on the pixels rasterised, per renderer.
  uint64_t fragments = 0;
};

// The estimate of scene; false with *error ("<file>: the run would ..., over the work budget
// of N <what> (raise it with --max-...)") when it exceeds budget.
bool check_work(const SceneD& scene, const WorkBudget& budget, WorkEstimate* estimate, std::string* error);

// Loads the scene file at path; OBJ paths in it are relative to its directory.
// On failure returns false, sets *error, and *out is unspecified.
bool load_scene(const std::string& path, SceneD* out, std::string* error, const WorkBudget& budget = {});

// The same from text already in memory (fuzzing, tests); path names the file in messages
// and is the base for relative OBJ paths.
bool load_scene_text(const std::string& text, const std::string& path, SceneD* out, std::string* error,
                     const WorkBudget& budget = {});

// An OBJ file (and its MTL) as a scene with defaults (docs/scene-format.md, "An OBJ file as
// a scene"): the mesh moved and scaled by a power of two so its bounding box's centre is the
// origin and its half diagonal lies in (0.5, 1], seen from +z by a perspective camera fitted
// to that sphere, lit by a directional headlight.
bool load_obj_scene(const std::string& path, SceneD* out, std::string* error, const WorkBudget& budget = {});

// RGB565 of a linear colour in [0, 1]: round(31·r), round(63·g), round(31·b), clamped.
uint16_t rgb565_of(double r, double g, double b);

}  // namespace fixshade::host
