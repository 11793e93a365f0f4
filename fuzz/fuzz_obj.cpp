// SPDX-License-Identifier: MIT
// fuzz/fuzz_obj.cpp — arbitrary bytes as a Wavefront OBJ (and its MTL) through load_obj_text.
//
// The bytes before the first line "#MTL" are fuzz.obj, the rest fuzz.mtl, served from memory
// to the loader's mtllib reader (seeds say "mtllib fuzz.mtl"; any other name is a missing
// file). Whatever the bytes, the loader must return; a refusal must name the OBJ file and
// leave the output as it was; when it accepts, every mesh must honour its documented limits
// (indices in range, at most 65535 vertices and triangles, finite coordinates below 32768,
// unit normals when present, materials in range).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "obj_load.hpp"

using fixshade::fuzz::fail;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t cut = text.find("\n#MTL");
  const std::string obj = cut == std::string::npos ? text : text.substr(0, cut + 1);
  const bool has_mtl = cut != std::string::npos;
  const std::string mtl = has_mtl ? text.substr(cut + 5) : std::string();
  const fixshade::host::ReadFile read_mtl = [&](const std::string& path, size_t max_bytes, std::string* out,
                                                std::string* error) {
    const std::string name = "fuzz/fuzz.mtl";
    if (!has_mtl || path != name) {
      *error = path + ": no such file";
      return false;
    }
    if (mtl.size() > max_bytes) {
      *error = path + ": file too large";
      return false;
    }
    *out = mtl;
    return true;
  };

  std::vector<fixshade::host::MeshD> meshes;
  std::string error;
  if (!fixshade::host::load_obj_text(obj, "fuzz/fuzz.obj", read_mtl, &meshes, &error)) {
    if (error.find("fuzz/fuzz.obj") == std::string::npos) fail("the message does not name the file");
    if (!meshes.empty()) fail("a rejected file changed the output");
    if (error.size() > 4096) fail("an unbounded message", static_cast<long>(error.size()));
    return 0;
  }
  size_t triangles = 0;
  for (const auto& m : meshes) {
    if (m.positions.empty() || m.positions.size() > 65535) fail("vertex count", static_cast<long>(m.positions.size()));
    if (m.indices.size() % 3 != 0) fail("index count not a multiple of 3");
    triangles += m.indices.size() / 3;
    for (uint32_t i : m.indices)
      if (i >= m.positions.size()) fail("index out of range", i);
    for (const auto& p : m.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || std::fabs(p.x) >= 32768 ||
          std::fabs(p.y) >= 32768 || std::fabs(p.z) >= 32768)
        fail("coordinate not finite or beyond Q16.16");
    if (m.normals.size() != m.positions.size()) fail("one normal per vertex");
    for (const auto& n : m.normals) {
      const double l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      if (!(std::fabs(l - 1) < 1e-6)) fail("normal not unit");
    }
    for (const auto& c : {m.material.ambient, m.material.diffuse, m.material.specular, m.material.emission})
      if (!(c.x >= 0 && c.x <= 256 && c.y >= 0 && c.y <= 256 && c.z >= 0 && c.z <= 256)) fail("material colour");
    if (!(m.material.shininess >= 0 && m.material.shininess <= 2048)) fail("shininess");
  }
  if (triangles > 65535) fail("more than 65535 triangles", static_cast<long>(triangles));
  return 0;
}
