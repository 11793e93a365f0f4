// SPDX-License-Identifier: MIT
// host_sim/obj_load.hpp — Wavefront OBJ + MTL into MeshD, via tinyobjloader.
//
// One reading of each file: tinyobjloader's (its callback API for the OBJ, its LoadMtl for
// each MTL). What it parsed is then checked, and each error is located on the line the parser
// was reading when it reported the element (OBJ) or on the line whose statement set the bad
// value (MTL: found by parsing prefixes of the file with the same parser). Rejected, with file,
// line and what: coordinates not finite or with |v| ≥ 32768 (Q16.16), non-finite or zero-length
// normals, face indices that read as 0 or fall outside the elements defined so far (negative,
// relative indices are allowed), faces of fewer than 3 or more than 255 vertices, more than
// 65535 triangles, more than 2^20 v, vn or vt statements, an mtllib file that cannot be read,
// usemtl of a material no mtllib defined, and in an MTL: Ka/Kd/Ks/Ke components outside
// [0, 256], Ns outside [0, 2048]. Numbers are what tinyobjloader's decimal reader makes of
// them (docs/scene-format.md: a word it cannot read, such as nan or 0x1p3, reads as 0). A
// UTF-8 byte-order mark at the start of a file is skipped.
//
// Faces are ear-clipped in their best-fit plane (triangulate_polygon, primitives.hpp). The
// file's normals are used when every face vertex has one (renormalised); otherwise all
// normals are estimated from the faces (area-weighted, in double) and normals_estimated is
// set. One MeshD per material in use (usemtl), each with its own vertices, at most 65535 of
// them. MTL Ka, Kd, Ks, Ke, Ns map to the material's ambient, diffuse, specular, emission and
// shininess (Ns rounded to an integer); faces without a material get MaterialD's defaults.
// Texture coordinates (vt u v, |u|, |v| < 32768) are kept when every face vertex has one; a
// material's map_Kd is returned as texture_file (relative to the OBJ's directory), which the
// scene loader reads (docs/scene-format.md).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "scene.hpp"

namespace fixshade::host {

// Appends to *out. On failure returns false, leaves *out as it was and sets *error to
// "<file>, line N: <what>" (or "<file>: <what>" when no line applies). Never throws; running
// out of memory is an error naming the file.
bool load_obj(const std::string& path, std::vector<MeshD>* out, std::string* error);

// Reads a file the way read_text_file does: (path, max_bytes, *text, *error) → ok.
using ReadFile = std::function<bool(const std::string&, size_t, std::string*, std::string*)>;

// The same for OBJ text already in memory (fuzzing, tests): path names the file in messages
// and is the base for mtllib names, which read_mtl reads.
bool load_obj_text(const std::string& text, const std::string& path, const ReadFile& read_mtl, std::vector<MeshD>* out,
                   std::string* error);

// Reads a whole regular file (not a directory or device) of at most max_bytes. Errors name
// the path and say why: no such file, a directory, not a regular file, too large, or what
// the system reported (a symbolic link loop, permission denied, ...).
bool read_text_file(const std::string& path, size_t max_bytes, std::string* text, std::string* error);

}  // namespace fixshade::host
