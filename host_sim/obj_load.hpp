// SPDX-License-Identifier: MIT
// host_sim/obj_load.hpp — Wavefront OBJ + MTL into MeshD, via tinyobjloader.
//
// Before tinyobjloader parses the file, a line-by-line check rejects what it would
// accept silently or mishandle, each with the file and line: non-finite numbers,
// coordinates with |v| ≥ 32768 (Q16.16), face indices of 0 or out of range, faces of fewer
// than 3 or more than 255 vertices, zero-length normals, more than 65535 triangles, a
// missing mtllib file, usemtl of an undefined material, and in the MTL: Ka/Kd/Ks/Ke without
// exactly three values ≥ 0, Ns outside [0, 2048].
//
// Faces are triangulated as fans. The file's normals are used when every face vertex has
// one (renormalised); otherwise all normals are estimated from the faces (area-weighted,
// in double) and normals_estimated is set. One MeshD per material in use (usemtl), each with
// its own vertices, at most 65535 of them. MTL Ka, Kd, Ks, Ke, Ns map to the material's
// ambient, diffuse, specular, emission and shininess (Ns rounded to an integer); faces
// without a material get MaterialD's defaults.
#pragma once

#include <string>
#include <vector>

#include "scene.hpp"

namespace fixshade::host {

// Appends to *out. On failure returns false, leaves *out as it was and sets *error to
// "<file>, line N: <what>" (or "<file>: <what>" when no line applies).
bool load_obj(const std::string& path, std::vector<MeshD>* out, std::string* error);

// Reads a whole regular file (not a directory or device) of at most max_bytes.
bool read_text_file(const std::string& path, size_t max_bytes, std::string* text, std::string* error);

}  // namespace fixshade::host
