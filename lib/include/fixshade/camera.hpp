// SPDX-License-Identifier: MIT
// fixshade/camera.hpp — look-at view, perspective and orthographic projection.
//
// Eye space is right-handed, the camera at the origin looking down −z, +y up (GL).
// Clip space is GL's: x, y, z in [−w, w] inside the view volume, w = −z_eye for
// perspective and 1 for orthographic. The viewport (raster.hpp) maps x_ndc = −1 to the
// left edge of the frame and y_ndc = +1 to its top edge; depth = (z_ndc + 1)/2 scaled to
// [0, 65535], smaller is nearer.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include "fixshade/config.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/status.hpp"

namespace fixshade {

struct Camera {
  Mat4 view;        // world → eye
  Mat4 projection;  // eye → clip
  bool orthographic = false;
};

// View matrix looking from eye towards target with the given up hint.
// Rejects (kDegenerateCamera, *out untouched) eye == target, and up parallel to the view
// direction (|forward × up| < 2^-12·|forward|·|up|). Inputs in Q16.16; the basis vectors are
// normalised with 64-bit integer square roots, each component within 2^-16 of exact.
[[nodiscard]] Status look_at(Vec3q eye, Vec3q target, Vec3q up, Mat4* out);

// GL perspective with horizontal field of view fov_x in (0°, 180°) exclusive, for a frame of
// width × height pixels (square pixels), near > 0, far > near. kBadProjection otherwise.
// fov_x is a binary angle; use Angle::degrees(90) for 90°.
[[nodiscard]] Status perspective(Angle fov_x, int32_t width, int32_t height, Q16_16 near, Q16_16 far, Mat4* out);

// GL orthographic projection of the box [−half_w, half_w] × [−half_h, half_h] × [−far, −near]
// in eye space. half_w, half_h > 0, far > near. kBadProjection otherwise, also when a matrix
// entry (1/half_w, 1/half_h, 2/(far − near), (far + near)/(far − near)) does not fit Q16.16.
[[nodiscard]] Status orthographic(Q16_16 half_w, Q16_16 half_h, Q16_16 near, Q16_16 far, Mat4* out);

}  // namespace fixshade
