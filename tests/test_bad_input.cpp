// SPDX-License-Identifier: MIT
// Malformed and hostile scene, OBJ and MTL files: each is rejected with a
// message naming the file and, where one applies, the line — never a crash or a hang.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "obj_load.hpp"
#include "scene_load.hpp"

namespace fs = std::filesystem;
using fixshade::host::load_obj;
using fixshade::host::load_scene;
using fixshade::host::load_scene_text;
using fixshade::host::MeshD;
using fixshade::host::SceneD;

namespace {

const fs::path kBad = fs::path(__FILE__).parent_path() / "data" / "bad";
const fs::path kScenes = fs::path(__FILE__).parent_path().parent_path() / "scenes";

struct Case {
  const char* file;    // in tests/data/bad
  int line;            // line of the scene file the message names; 0: none expected
  const char* detail;  // must appear in the message
};

const Case kCases[] = {
    {"empty.json", 1, "file is empty"},
    {"truncated.json", 4, "JSON"},
    {"nan.json", 3, "JSON"},
    {"inf_number.json", 3, "number overflow parsing '1e999'"},
    {"unknown_key.json", 4, "unknown key 'fov'"},
    {"huge_coord.json", 3, "camera.eye[1]"},
    {"negative_attenuation.json", 6, "lights[0].kl"},
    {"shininess_too_big.json", 6, "meshes[0].material.shininess"},
    {"nine_lights.json", 3, "9 lights, at most 8"},
    {"zero_size.json", 2, "size[0]"},
    {"huge_size.json", 3, "size[1]"},
    {"huge_tessellation.json", 4, "65535"},
    {"huge_count.json", 5, "meshes[0].segments"},
    {"world_overflow.json", 4, "world space"},
    {"wrong_type.json", 2, "size: must be [width, height]"},
    {"degenerate_camera.json", 2, "degenerate camera"},
    {"duplicate_key.json", 4, "shading: key given twice"},
    {"not_object.json", 1, "JSON object"},
    {"deep_nesting.json", 1, "nested deeper"},
    {"bad_enum.json", 4, "\"smooth\" is not one of"},
    {"spot_cutoff.json", 5, "lights[0].cutoff_deg"},
    {"area_zero.json", 5, "lights[0].edge_v: edge_u and edge_v must span a rectangle"},
    {"area_samples.json", 5, "lights[0].samples"},
    {"shadow_point.json", 5, "unknown key 'shadow'"},
    {"shadow_filter.json", 6, "lights[0].shadow.filter"},
    {"five_area_lights.json", 3, "5 area or shadowed lights, at most 4"},
    {"garbage.json", 1, "JSON"},
    {"missing_obj.json", 4, "nope.obj: no such file"},
    {"obj_index_out_of_range.json", 4, "index_out_of_range.obj, line 6: vertex index 7 out of range"},
    {"obj_nan.json", 4, "nan.obj, line 3: vertex coordinate: 'nan' is not finite"},
    {"obj_inf.json", 4, "inf.obj, line 3"},
    {"obj_huge_coord.json", 4, "huge_coord.obj, line 2"},
    {"obj_empty.json", 4, "empty.obj, line 1: file is empty"},
    {"obj_directory.json", 4, "a_directory: is a directory"},
    {"obj_truncated.json", 4, "truncated.obj, line 4: a face needs at least 3 vertices"},
    {"obj_bad_mtl.json", 4, "bad.mtl, line 3: Ns"},
    {"obj_missing_mtl.json", 4, "missing.mtl: no such file"},
    {"obj_undefined_material.json", 4, "undefined_material.obj, line 5: usemtl nosuch"},
    {"obj_index_zero.json", 4, "index_zero.obj, line 4: vertex index 0"},
    {"obj_negative_index.json", 4, "negative_index.obj, line 4: vertex index -4 out of range"},
    {"obj_garbage.json", 4, "garbage.obj"},
};

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("fixshade_test_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace

TEST_CASE("bad input: every sample is rejected with its file, line and what is wrong") {
  for (const Case& c : kCases) {
    const std::string path = (kBad / c.file).string();
    CAPTURE(path);
    SceneD s;
    std::string err;
    const bool ok = load_scene(path, &s, &err);
    CAPTURE(err);
    CHECK_FALSE(ok);
    CHECK(err.find(c.file) != std::string::npos);
    if (c.line > 0)
      CHECK(err.find(std::string(c.file) + ", line " + std::to_string(c.line) + ":") != std::string::npos);
    CHECK(err.find(c.detail) != std::string::npos);
  }
}

TEST_CASE("bad input: a missing scene file and a directory are named as such") {
  SceneD s;
  std::string err;
  CHECK_FALSE(load_scene((kBad / "no_such_scene.json").string(), &s, &err));
  CHECK(err.find("no_such_scene.json: no such file") != std::string::npos);
  CHECK_FALSE(load_scene((kBad / "a_directory").string(), &s, &err));
  CHECK(err.find("a_directory: is a directory") != std::string::npos);
}

TEST_CASE("bad input: an OBJ with more than 65535 distinct vertices is refused (uint16 indices)") {
  std::string obj;
  const int tris = 21846;  // 65538 vertices
  for (int i = 0; i < tris * 3; ++i)
    obj += "v " + std::to_string(i % 100) + " " + std::to_string(i / 100 % 100) + " " + std::to_string(i % 7) + "\n";
  for (int t = 0; t < tris; ++t)
    obj += "f " + std::to_string(3 * t + 1) + " " + std::to_string(3 * t + 2) + " " + std::to_string(3 * t + 3) + "\n";
  const std::string p = write_temp("many_vertices.obj", obj);
  std::vector<MeshD> m;
  std::string err;
  CHECK_FALSE(load_obj(p, &m, &err));
  CAPTURE(err);
  CHECK(err.find("more than 65535 vertices") != std::string::npos);
  CHECK(m.empty());
  fs::remove(p);
}

TEST_CASE("bad input: faces of more than 255 vertices and bad face syntax name their line") {
  std::string obj;
  for (int i = 0; i < 300; ++i) obj += "v " + std::to_string(i) + " 0 1\n";
  obj += "f";
  for (int i = 1; i <= 300; ++i) obj += " " + std::to_string(i);
  obj += "\nf 1/2/3/4 2 3\n";
  const std::string p = write_temp("big_face.obj", obj);
  std::vector<MeshD> m;
  std::string err;
  CHECK_FALSE(load_obj(p, &m, &err));
  CHECK(err.find("big_face.obj, line 301: a face of 300 vertices (at most 255)") != std::string::npos);
  fs::remove(p);
  const std::string q = write_temp("bad_ref.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n");
  CHECK_FALSE(load_obj(q, &m, &err));
  CHECK(err.find("bad_ref.obj, line 4: bad face vertex") != std::string::npos);
  fs::remove(q);
}

TEST_CASE("bad input: every prefix of every bundled scene either loads or fails naming the file") {
  int tried = 0;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t n = 0; n < text.size(); n += 5) {
      SceneD s;
      std::string err;
      if (!load_scene_text(text.substr(0, n), e.path().string(), &s, &err)) {
        ++tried;
        REQUIRE(err.find(e.path().string()) == 0);
      }
    }
  }
  CHECK(tried > 500);
}

TEST_CASE("bad input: random byte changes to a scene and an OBJ never crash the loaders") {
  std::mt19937 rng(12345);
  const fs::path scene = kScenes / "obj_vase.json";
  std::ifstream in(scene, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const char alphabet[] = "{}[]:,\"0123456789.-+eE \n\tabcxyz/\\";
  for (int i = 0; i < 2000; ++i) {
    std::string t = text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) t[rng() % t.size()] = alphabet[rng() % (sizeof alphabet - 1)];
    SceneD s;
    std::string err;
    if (!load_scene_text(t, scene.string(), &s, &err)) REQUIRE(!err.empty());
  }
  std::ifstream oin(kScenes / "mushroom.obj", std::ios::binary);
  const std::string obj((std::istreambuf_iterator<char>(oin)), std::istreambuf_iterator<char>());
  const std::string p = (fs::temp_directory_path() / "fixshade_test_mutated.obj").string();
  fs::copy_file(kScenes / "mushroom.mtl", fs::temp_directory_path() / "mushroom.mtl",
                fs::copy_options::overwrite_existing);
  const char oalpha[] = "0123456789-./ fvn#\ne";
  for (int i = 0; i < 300; ++i) {
    std::string t = obj;
    for (int k = 0; k < 3; ++k) t[rng() % t.size()] = oalpha[rng() % (sizeof oalpha - 1)];
    std::ofstream(p, std::ios::binary) << t;
    std::vector<MeshD> m;
    std::string err;
    if (!load_obj(p, &m, &err)) {
      REQUIRE(err.find("fixshade_test_mutated.obj") != std::string::npos);
    } else {
      for (const MeshD& mesh : m)
        for (uint32_t ix : mesh.indices) REQUIRE(ix < mesh.positions.size());
    }
  }
  fs::remove(p);
  fs::remove(fs::temp_directory_path() / "mushroom.mtl");
}

TEST_CASE("bad input: an OBJ normal that carriage returns split into a zero vector is refused") {
  // Found by fuzz_obj: the line check read "vn 0 \r…\r0 1" as (0, 0, 1) while tinyobjloader
  // ends the line at the carriage return and parses (0, 0, 0).
  std::vector<fixshade::host::MeshD> meshes;
  std::string error;
  CHECK_FALSE(fixshade::host::load_obj((kBad / "cr_normal.obj").string(), &meshes, &error));
  CHECK(error.find("cr_normal.obj") != std::string::npos);
  CHECK(error.find("zero-length") != std::string::npos);
}
