// SPDX-License-Identifier: MIT
// fixshade/status.hpp — errors without exceptions.
//
// Setup functions return a [[nodiscard]] Status; hot paths never fail (they clip).
// A broken invariant (a library bug or a precondition the type system cannot carry)
// reaches the assert hook, which the user may replace per build by defining
// FIXSHADE_ASSERT_HOOK (see config.hpp). It is never used for bad *input*: bad input
// gets a Status.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"

namespace fixshade {

enum class Status : uint8_t {
  kOk = 0,
  kDegenerateCamera,    // eye == target, or up parallel to the view direction
  kBadProjection,       // near <= 0, far <= near, fov outside (0°, 180°), zero-size view
  kBadBuffer,           // null data, zero size, stride < width, size above the 16-bit limit
  kBufferMismatch,      // colour and depth views differ in size, or band outside the frame
  kBadMesh,             // null arrays, index >= vertex_count, counts above the limits
  kScratchTooSmall,     // caller scratch cannot hold the mesh's vertices
  kTooManyLights,       // more than kMaxLights
  kBadLight,            // non-unit direction, negative attenuation, cutoff outside [0°,90°]∪{180°}
  kBadMaterial,         // shininess above 2048, negative coefficient
  kFeatureNotCompiled,  // the draw needs a feature this build left out (features.hpp, missing_features)
  kOutOfRange,          // a value the fixed formats cannot represent (e.g. |coordinate| ≥ 32768)
  kBadCamera,           // a draw call without a camera
  kBadArgument,         // a null output pointer, or an area light without its state (light.hpp)
  kBadBand,             // the band's rows lie outside the frame, or its width is not the frame's
  kSinkFailed,          // a band sink (stream.hpp) could not send a band to the display
  kBadTexture,          // null texels or palette, a level of the wrong size, an unknown mode (texture.hpp)
  kBadShape,            // shape parameters out of range (shapes.hpp: shape_counts states them)
  kBufferTooSmall,      // a caller array holds fewer entries than the output needs (shapes.hpp)
};

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kDegenerateCamera:
      return "degenerate camera (eye == target or up parallel to view)";
    case Status::kBadProjection:
      return "bad projection parameters";
    case Status::kBadBuffer:
      return "bad buffer (null, empty, stride < width or too large)";
    case Status::kBufferMismatch:
      return "colour and depth buffers do not match";
    case Status::kBadMesh:
      return "bad mesh (null arrays, index out of range or too many elements)";
    case Status::kScratchTooSmall:
      return "scratch buffer too small for the mesh";
    case Status::kTooManyLights:
      return "too many lights";
    case Status::kBadLight:
      return "bad light parameters";
    case Status::kBadMaterial:
      return "bad material parameters";
    case Status::kFeatureNotCompiled:
      return "a feature the draw needs is not compiled into this build (see missing_features)";
    case Status::kOutOfRange:
      return "value outside the representable range";
    case Status::kBadCamera:
      return "draw call without a camera";
    case Status::kBadArgument:
      return "null output pointer, or an area light without its area_state";
    case Status::kBadBand:
      return "band outside the frame (rows past its height, or not as wide as the frame)";
    case Status::kSinkFailed:
      return "the band sink could not send a band";
    case Status::kBadTexture:
      return "bad texture (null texels or palette, wrong level size or unknown mode)";
    case Status::kBadShape:
      return "bad shape parameters (tessellation, sizes or vertex count out of range)";
    case Status::kBufferTooSmall:
      return "caller buffer too small for the output";
  }
  return "unknown status";
}

// Assert hook. Signature of a user replacement: void f(const char* file, int line, const char* expr).
// The default hook traps (__builtin_trap), so a firmware debugger stops at the fault.
using AssertHook = void (*)(const char* file, int line, const char* expr);

}  // namespace fixshade
