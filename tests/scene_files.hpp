// SPDX-License-Identifier: MIT
// tests/scene_files.hpp — where the tests find the scene files: scenes/ next to tests/, or
// the directory FIXSHADE_SCENES names. Sorted, so test order and messages are stable.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace fixshade::test {

inline std::filesystem::path scenes_dir() {
  if (const char* env = std::getenv("FIXSHADE_SCENES")) return env;
  return std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes";
}

// The *.json files directly in dir, sorted; empty if dir does not exist.
inline std::vector<std::filesystem::path> json_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> v;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

// The bundled scenes (scenes/*.json).
inline std::vector<std::filesystem::path> bundled_scenes() {
  return json_files(scenes_dir());
}

// The bundled scenes, then the effect-measurement scenes (scenes/fx/*.json).
inline std::vector<std::filesystem::path> all_scenes() {
  std::vector<std::filesystem::path> v = json_files(scenes_dir());
  const std::vector<std::filesystem::path> fx = json_files(scenes_dir() / "fx");
  v.insert(v.end(), fx.begin(), fx.end());
  return v;
}

}  // namespace fixshade::test
