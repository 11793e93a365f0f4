// SPDX-License-Identifier: MIT
// fuzz/fuzz_obj.cpp — arbitrary bytes as a Wavefront OBJ (and its MTL) through load_obj.
//
// The loader reads files, so the input is written to a private temporary directory: the
// bytes before the first line "#MTL" become fuzz.obj, the rest fuzz.mtl (seeds say
// "mtllib fuzz.mtl"). Whatever the bytes, load_obj must return; when it accepts, every mesh
// must honour its documented limits (indices in range, at most 65535 vertices, finite
// coordinates below 32768, unit normals when present).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "obj_load.hpp"

namespace fs = std::filesystem;
using fixshade::fuzz::fail;

namespace {

const fs::path& dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("fixshade-fuzz-obj-" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

void write(const fs::path& p, const char* data, size_t n) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(n));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t cut = text.find("\n#MTL");
  const size_t obj_n = cut == std::string::npos ? size : cut + 1;
  write(dir() / "fuzz.obj", text.data(), obj_n);
  if (cut != std::string::npos)
    write(dir() / "fuzz.mtl", text.data() + cut + 5, size - cut - 5);
  else
    fs::remove(dir() / "fuzz.mtl");

  std::vector<fixshade::host::MeshD> meshes;
  std::string error;
  if (!fixshade::host::load_obj((dir() / "fuzz.obj").string(), &meshes, &error)) {
    if (error.empty()) fail("rejected without a message");
    if (!meshes.empty()) fail("a rejected file changed the output");
    return 0;
  }
  for (const auto& m : meshes) {
    if (m.positions.empty() || m.positions.size() > 65535) fail("vertex count", static_cast<long>(m.positions.size()));
    if (m.indices.size() % 3 != 0) fail("index count not a multiple of 3");
    for (uint32_t i : m.indices)
      if (i >= m.positions.size()) fail("index out of range", i);
    for (const auto& p : m.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || std::fabs(p.x) >= 32768 ||
          std::fabs(p.y) >= 32768 || std::fabs(p.z) >= 32768)
        fail("coordinate not finite or beyond Q16.16");
    if (!m.normals.empty() && m.normals.size() != m.positions.size()) fail("one normal per vertex");
    for (const auto& n : m.normals) {
      const double l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      if (!(std::fabs(l - 1) < 1e-6)) fail("normal not unit");
    }
  }
  return 0;
}
