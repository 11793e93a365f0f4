// SPDX-License-Identifier: MIT
// host_sim/ideal.hpp — the ideal reference of area lights and shadows (model error).
//
// The same traced triangles as the reference (reference.hpp), exact top-left coverage and the
// depth test in double; at each visible pixel the eye-space position and normal interpolated
// in screen space (as Phong shading does, whatever the scene's mode), and the lighting of
// ref_lighting with ideal = true: area lights integrated densely (kIdealSamples² points) and
// every shadowed light's visibility by exact ray casts against all the scene's triangles (eye
// space, raycast.hpp). Against the library's frame this measures the model: the disc as a
// polygon, the sample counts, the representative point, the shadow map's resolution, bias
// (acne, peter-panning), PCF and PCSS — and the shading mode's interpolation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference.hpp"
#include "scene.hpp"

namespace fixshade::host {

struct IdealFrame {
  int width = 0, height = 0;
  std::vector<uint16_t> color;  // RGB565, round to nearest
  std::vector<double> exact;    // 3 per pixel, linear [0, 1]
  std::vector<uint8_t> written;
};

// Renders the ideal frame of scene (normally FixedScene::snapped) from the traced triangles.
// False with *error if the traces do not fit the scene.
bool render_ideal(const SceneD& scene, const TraceLog& traces, IdealFrame* out, std::string* error,
                  const ReferenceOptions& options = {});

}  // namespace fixshade::host
