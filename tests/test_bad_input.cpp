// SPDX-License-Identifier: MIT
// Malformed and hostile scene, OBJ and MTL files: each is rejected with a message naming
// the file and, where one applies, the line and key — never a crash, an abort or a hang.
#include <doctest/doctest.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "obj_load.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"
// The parser itself, as the reference reading (obj_load.cpp compiles its implementation).
#define TINYOBJLOADER_USE_DOUBLE
#include <tiny_obj_loader.h>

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
    {"bad_enum.json", 4, "'smooth' is not one of"},
    {"spot_cutoff.json", 5, "lights[0].cutoff_deg"},
    {"garbage.json", 1, "JSON"},
    {"missing_obj.json", 4, "nope.obj: no such file"},
    {"obj_index_out_of_range.json", 4, "index_out_of_range.obj, line 6: vertex index 7 out of range"},
    // tinyobjloader reads 0e999 as NaN (0·∞) and 1e999 as ∞; a word such as nan reads as 0.
    {"obj_nan.json", 4, "nan.obj, line 3: vertex coordinate reads as nan: not finite"},
    {"obj_inf.json", 4, "inf.obj, line 3: vertex coordinate reads as inf: not finite"},
    {"obj_huge_coord.json", 4, "huge_coord.obj, line 2"},
    {"obj_empty.json", 4, "empty.obj, line 1: file is empty"},
    {"obj_directory.json", 4, "a_directory: is a directory"},
    {"obj_truncated.json", 4, "truncated.obj, line 4: a face needs at least 3 vertices"},
    {"obj_bad_mtl.json", 4, "bad.mtl, line 3: Ns"},
    {"obj_missing_mtl.json", 4, "missing.mtl: no such file"},
    {"obj_undefined_material.json", 4, "undefined_material.obj, line 5: usemtl 'nosuch'"},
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
  CAPTURE(err);
  CHECK(err.find("bad_ref.obj, line 4: texture coordinate index 1 out of range") != std::string::npos);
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

// ---- Hostile input, round two ----------------------------------------------------------
//
// Each case below is a class of input the loaders used to get wrong. The allocation
// counter (replacing the global operator new of this test program) measures peak memory
// and injects allocation failures.

namespace {

struct AllocStats {
  bool counting = false;
  int64_t live = 0, peak = 0;
  int64_t fail_at = -1;     // the allocation number that throws (counted from arm())
  bool fail_after = false;  // true: every allocation from fail_at on throws
  int64_t allocations = 0;  // since arm()
};
AllocStats g_alloc;

void* counted_new(size_t n) {
  if (g_alloc.fail_at >= 0) {
    ++g_alloc.allocations;
    if (g_alloc.allocations == g_alloc.fail_at || (g_alloc.fail_after && g_alloc.allocations > g_alloc.fail_at)) {
      // As the standard operator new does when it finds no memory: the new-handler, if any.
      if (const std::new_handler h = std::get_new_handler()) h();
      throw std::bad_alloc();
    }
  }
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  if (g_alloc.counting) {
    g_alloc.live += static_cast<int64_t>(malloc_usable_size(p));
    g_alloc.peak = std::max(g_alloc.peak, g_alloc.live);
  }
  return p;
}
void counted_delete(void* p) noexcept {
  if (p == nullptr) return;
  if (g_alloc.counting) g_alloc.live -= static_cast<int64_t>(malloc_usable_size(p));
  std::free(p);
}

// Peak bytes allocated (above what was live when it started) while f runs.
template <typename F>
int64_t peak_bytes(F&& f) {
  g_alloc.live = g_alloc.peak = 0;
  g_alloc.counting = true;
  f();
  g_alloc.counting = false;
  return g_alloc.peak;
}

const fs::path& hostile_dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / "fixshade_test_hostile";
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string put(const std::string& name, const std::string& text) {
  const fs::path p = hostile_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

const std::string kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// load_obj must refuse the text, naming "<name>, line <line>:" and detail.
void expect_obj_error(const std::string& name, const std::string& text, int line, const std::string& detail) {
  const std::string p = put(name, text);
  std::vector<MeshD> m;
  std::string err;
  CAPTURE(name);
  CHECK_FALSE(load_obj(p, &m, &err));
  CAPTURE(err);
  CHECK(err.find(name + ", line " + std::to_string(line) + ":") != std::string::npos);
  CHECK(err.find(detail) != std::string::npos);
  CHECK(m.empty());
}

// load_scene_text must refuse the text, naming "mem.json, line <line>:" and detail.
void expect_scene_error(const std::string& text, int line, const std::string& detail) {
  SceneD s;
  std::string err;
  CAPTURE(text.substr(0, 200));
  CHECK_FALSE(load_scene_text(text, (hostile_dir() / "mem.json").string(), &s, &err));
  CAPTURE(err);
  CHECK(err.find("mem.json, line " + std::to_string(line) + ":") != std::string::npos);
  CHECK(err.find(detail) != std::string::npos);
}

const char* kCube = R"("meshes": [{"primitive": "cube"}])";

}  // namespace

void* operator new(size_t n) {
  return counted_new(n);
}
void* operator new[](size_t n) {
  return counted_new(n);
}
void operator delete(void* p) noexcept {
  counted_delete(p);
}
void operator delete[](void* p) noexcept {
  counted_delete(p);
}
void operator delete(void* p, size_t) noexcept {
  counted_delete(p);
}
void operator delete[](void* p, size_t) noexcept {
  counted_delete(p);
}

TEST_CASE("obj: a lone carriage return ends a line for every check, as it does for the parser") {
  // A statement after "# comment\r" is a statement of its own (tinyobjloader ends lines at
  // \n, \r\n and a lone \r): its values, its mtllib, its usemtl and its faces are checked
  // and located like any other.
  expect_obj_error("cr_vertex.obj", kTri + "# c\rv 1e30 0 0\nf 1 2 3\n", 5, "vertex");
  expect_obj_error("cr_mtllib.obj", kTri + "# c\rmtllib nosuch.mtl\nf 1 2 3\n", 5, "nosuch.mtl: no such file");
  put("cr_ok.mtl", "newmtl red\nKd 1 0 0\n");
  expect_obj_error("cr_usemtl.obj", "mtllib cr_ok.mtl\n" + kTri + "# c\rusemtl nosuch\nf 1 2 3\n", 6, "usemtl");
  std::string many = kTri + "f 1 2 3\n# c\r";
  for (int i = 0; i < 65535; ++i) many += "f 1 2 3\r";
  // Face k ≥ 2 is on line 4 + k: the 65536th is on line 65540.
  expect_obj_error("cr_triangles.obj", many, 65540, "more than 65535 triangles");
}

TEST_CASE("obj: every number spelling gets the verdict of the value tinyobjloader reads from it") {
  // One reading: the check sees the value the mesh gets. A spelling the parser's decimal
  // grammar does not know (hex floats, nan, inf) reads as 0 and loads as 0; one it reads as
  // too large or non-finite is refused.
  const char* spellings[] = {
      "0x1p3", "0x1p20", "1e30",        "nan",          "inf",          "-inf",          "1.5abc",       "+.5",
      "-0",    "1e-400", "32767.99999", "32768",        "-32768",       "0e999",         "1e999",        "1e",
      "--1",   "1,5",    "0.000001",    "1e2147483648", "0e2147483648", "1e-2147483649", "1e99999999999"};
  for (const char* s : spellings) {
    const std::string text = std::string("v ") + s + " 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
    tinyobj::ObjReader ref;
    tinyobj::ObjReaderConfig cfg;
    cfg.triangulate = false;
    REQUIRE(ref.ParseFromString(text, "", cfg));
    const double x = ref.GetAttrib().vertices[0];
    const bool fits = std::isfinite(x) && std::fabs(x) < 32768;
    const std::string p = put("spelling.obj", text);
    std::vector<MeshD> m;
    std::string err;
    CAPTURE(s);
    CAPTURE(x);
    CAPTURE(err);
    const bool ok = load_obj(p, &m, &err);
    CHECK(ok == fits);
    if (ok) {
      REQUIRE(m.size() == 1);
      CHECK(m[0].positions[0].x == x);
    } else {
      CHECK(err.find("spelling.obj, line 1:") != std::string::npos);
    }
  }
}

TEST_CASE("obj: an exponent beyond the int range, in an OBJ or an MTL, is read without undefined behaviour") {
  // Found by fuzz_obj: tinyobjloader adds the exponent's digits into an int, which overflowed
  // (UBSan) for "0e2147483648". Its implementation is compiled with -fwrapv, so the sum wraps:
  // a defined reading, which the checks then judge like any other value.
  put("exp.mtl", "newmtl m\nKd 0.5 0.5 0.5\nNs 0e2147483648\n");
  const std::string p = put("exp.obj", "mtllib exp.mtl\nv 1e2147483648 0 0\nv 0 1 0\nv 0 0 1\nusemtl m\nf 1 2 3\n");
  std::vector<MeshD> m;
  std::string err;
  const bool ok = load_obj(p, &m, &err);
  CAPTURE(err);
  CHECK((ok || err.find("exp.obj") != std::string::npos));
}

TEST_CASE("obj: a face index of -2^63 is a located error, not undefined behaviour") {
  expect_obj_error("min_index.obj", kTri + "f -9223372036854775808 1 2\n", 4, "vertex index 0");
}

TEST_CASE("obj: a comment after a face's vertices gets a message saying so") {
  expect_obj_error("face_comment.obj", kTri + "f 1 2 3 # the only face\n", 4, "comment");
}

TEST_CASE("obj: a UTF-8 byte-order mark at the start is skipped") {
  const std::string p = put("bom.obj", "\xEF\xBB\xBF" + kTri + "f 1 2 3\n");
  std::vector<MeshD> m;
  std::string err;
  INFO(err);
  REQUIRE(load_obj(p, &m, &err));
  REQUIRE(m.size() == 1);
  CHECK(m[0].positions.size() == 3);
  CHECK(m[0].indices.size() == 3);
}

TEST_CASE("scene: a key written with an escape is the same key, so giving it twice is an error") {
  expect_scene_error(
      std::string("{\"camera\": {},\n\"shading\": \"flat\",\n\"shad\\u0069ng\": \"phong\",\n") + kCube + "}", 3,
      "shading: key given twice");
}

TEST_CASE("scene: a NUL byte after the document is an error naming its line") {
  expect_scene_error(std::string("{\"camera\": {},\n") + kCube + "}\n" + std::string(1, '\0') + "garbage", 3, "NUL");
}

TEST_CASE("scene: a comment array must hold strings only") {
  expect_scene_error(std::string("{\"camera\": {},\n\"comment\": [\"fine\", 3],\n") + kCube + "}", 2, "comment");
}

TEST_CASE("scene: lone carriage returns end lines in messages") {
  expect_scene_error(std::string("{\r\"camera\": {},\r") + kCube + ",\r\"bogus\": 1\r}", 4, "unknown key 'bogus'");
}

TEST_CASE("files: a symbolic link loop is reported as a loop, not as a missing file") {
  const fs::path a = hostile_dir() / "loop_a.json", b = hostile_dir() / "loop_b.json";
  fs::remove(a);
  fs::remove(b);
  fs::create_symlink(b, a);
  fs::create_symlink(a, b);
  SceneD s;
  std::string err;
  CHECK_FALSE(load_scene(a.string(), &s, &err));
  CAPTURE(err);
  CHECK(err.find("loop_a.json") != std::string::npos);
  CHECK(err.find("no such file") == std::string::npos);
  CHECK(err.find("symbolic link") != std::string::npos);
  fs::remove(a);
  fs::remove(b);
}

TEST_CASE("scene: messages quote a bounded piece of the input (a 1 MB key, a 1 MB value)") {
  const std::string big(1 << 20, 'k');
  for (const std::string& text :
       {std::string("{\"camera\": {}, \"") + big + "\": 1, " + kCube + "}",
        std::string("{\"camera\": {}, \"shading\": \"") + big + "\", " + kCube + "}",
        std::string("{\"camera\": {}, \"meshes\": [{\"primitive\": \"cube\", \"name\": 1}], \"") + big + "\": [}"}) {
    SceneD s;
    std::string err;
    CHECK_FALSE(load_scene_text(text, "mem.json", &s, &err));
    CHECK(err.find("mem.json") == 0);
    CHECK(err.size() < 1000);
  }
  const std::string p = put("long_usemtl.obj", "mtllib cr_ok.mtl\n" + kTri + "usemtl " + big + "\nf 1 2 3\n");
  put("cr_ok.mtl", "newmtl red\nKd 1 0 0\n");
  std::vector<MeshD> m;
  std::string err;
  CHECK_FALSE(load_obj(p, &m, &err));
  CHECK(err.size() < 1000);
}

TEST_CASE("scene: a long key over a large array needs memory bounded by the file size") {
  // Every element of the array once had its own copy of the path "<16 KiB key>[i]".
  const std::string key(16 << 10, 'k');
  std::string text = "{\"camera\": {}, " + std::string(kCube) + ", \"" + key + "\": [0";
  for (int i = 0; i < 20000; ++i) text += ",0";
  text += "]}";
  SceneD s;
  std::string err;
  const int64_t peak = peak_bytes([&] { CHECK_FALSE(load_scene_text(text, "mem.json", &s, &err)); });
  CAPTURE(err.substr(0, 200));
  CAPTURE(peak);
  CHECK(err.find("unknown key") != std::string::npos);
  CHECK(peak < 64 * static_cast<int64_t>(text.size()));
}

TEST_CASE("scene: running out of memory anywhere while loading is an error message, never an abort") {
  put("oom.mtl", "newmtl a\nKd 0.5 0.5 0.5\nNs 10\n");
  put("oom.obj", "mtllib oom.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl a\nf 1 2 3 4\n");
  const std::string scene = put("oom.json", R"({"camera": {"eye": [0.5, 0.5, 3]}, "lights": [{"type": "point",
    "position": [1, 2, 3]}], "meshes": [{"obj": "oom.obj"}, {"primitive": "sphere", "slices": 6, "stacks": 4}]})");
  int64_t failures = 0;
  for (const bool persistent : {false, true}) {
    for (int64_t n = 1;; ++n) {
      SceneD s;
      std::string err;
      bool ok = false, threw = false;
      g_alloc.allocations = 0;
      g_alloc.fail_after = persistent;
      g_alloc.fail_at = n;
      try {
        ok = load_scene(scene, &s, &err);
      } catch (...) {
        threw = true;
      }
      const int64_t made = g_alloc.allocations;
      g_alloc.fail_at = -1;
      CAPTURE(n);
      CAPTURE(persistent);
      CAPTURE(err);
      REQUIRE_FALSE(threw);
      if (made < n) {  // no allocation failed: the scene loads
        REQUIRE(ok);
        break;
      }
      ++failures;
      REQUIRE_FALSE(ok);
      REQUIRE(err.find("out of memory") != std::string::npos);
      if (!persistent) REQUIRE(err.find("oom.json") != std::string::npos);
    }
  }
  CHECK(failures > 100);
}

TEST_CASE("scene: values the fixed formats cannot hold are refused at load, naming file, line and key") {
  // Each is inside the range the scene format states in double, and was refused only later
  // (quantisation or the library) without a location.
  const std::string tail = std::string(",\n") + kCube + "}";
  expect_scene_error("{\"camera\": {\n\"fov_x_deg\": 179.999}" + tail, 2, "camera.fov_x_deg");
  expect_scene_error("{\"camera\": {\n\"fov_x_deg\": 0.001}" + tail, 2, "camera.fov_x_deg");
  expect_scene_error("{\"camera\": {\n\"ortho_half_width\": 0.000001}" + tail, 2, "camera.ortho_half_width");
  expect_scene_error("{\"camera\": {\"near\": 1,\n\"far\": 1.00001}" + tail, 2, "camera.far");
  expect_scene_error("{\"camera\": {\"eye\": [0, 0, 3],\n\"up\": [0.0000025, 0, 0.01]}" + tail, 2, "camera.up");
  expect_scene_error("{\"camera\": {\"eye\": [0, 0, 0.000001], \"near\": 0.001,\n\"target\": [0, 0, 0]}" + tail, 2,
                     "camera.target");
  expect_scene_error(
      "{\"camera\": {},\n\"lights\": [{\"type\": \"point\", \"position\": [0, 0, 5],\n\"kc\": 0.000001}]" + tail, 3,
      "lights[0].kc");
}

TEST_CASE("scene: the 1024-draw limit counts an OBJ's materials, not the scene's mesh entries") {
  put("three.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\nnewmtl c\nKd 0 0 1\n");
  put("three.obj", "mtllib three.mtl\n" + kTri + "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\nusemtl c\nf 2 1 3\n");
  std::string text = "{\"camera\": {},\n\"meshes\": [\n";
  for (int i = 0; i < 342; ++i) text += std::string(i ? ",\n" : "") + "{\"obj\": \"three.obj\"}";
  text += "]}";
  // Entry 341 (line 344) brings the draws from 1023 to 1026.
  SceneD s;
  std::string err;
  CHECK_FALSE(load_scene_text(text, (hostile_dir() / "draws.json").string(), &s, &err));
  CAPTURE(err);
  CHECK(err.find("draws.json, line 344: meshes[341]") != std::string::npos);
  CHECK(err.find("1024 draws") != std::string::npos);
}

TEST_CASE("render: coverage memory does not grow with the number of draws") {
  // Both renderers once kept a width × height coverage array per draw for the whole run.
  auto scene_of = [](int cubes) {
    std::string t = R"({"size": [512, 512], "camera": {"eye": [0, 0, 10], "ortho_half_width": 8}, "meshes": [)";
    for (int i = 0; i < cubes; ++i)
      t += std::string(i ? "," : "") + R"({"primitive": "cube", "transform": {"scale": 0.2, "translate": [)" +
           std::to_string(i % 8 * 2 - 7) + ", " + std::to_string(i / 8 * 2 - 7) + ", 0]}}";
    return t + "]}";
  };
  int64_t peak[2] = {0, 0};
  const int cubes[2] = {4, 40};
  for (int k = 0; k < 2; ++k) {
    SceneD s;
    std::string err;
    REQUIRE(load_scene_text(scene_of(cubes[k]), "mem.json", &s, &err));
    fixshade::host::SceneRun run;
    peak[k] = peak_bytes([&] { REQUIRE(fixshade::host::run_scene(s, {}, &run, &err)); });
    CHECK(run.coverage_mismatches == 0);
    CHECK(run.fixed.overdraw_total == 0);
  }
  CAPTURE(peak[0]);
  CAPTURE(peak[1]);
  // 36 more draws at 512 × 512: one coverage array per draw and renderer would be 18 MiB.
  CHECK(peak[1] - peak[0] < (2 << 20));
}

TEST_CASE("render: the coverage digest tells every single draw's count apart") {
  // Two renderers' digests differ at a pixel where one draw's count differs only if the terms
  // of different counts of one draw differ and no count but 0 gives 0: check both exhaustively
  // for the first 4096 draws.
  std::vector<uint64_t> terms;
  terms.reserve(4096 * 255);
  for (size_t d = 0; d < 4096; ++d) {
    REQUIRE(fixshade::host::coverage_digest_term(d, 0) == 0);
    for (int c = 1; c <= 255; ++c) terms.push_back(fixshade::host::coverage_digest_term(d, static_cast<uint8_t>(c)));
  }
  std::sort(terms.begin(), terms.end());
  CHECK(terms.front() != 0);
  CHECK(std::adjacent_find(terms.begin(), terms.end()) == terms.end());
}

TEST_CASE("scene: bad textures are refused naming file, line and key") {
  struct T {
    const char* texture;  // the mesh's "texture" value, on line 6
    const char* detail;
  };
  const std::string vase = (fs::path(__FILE__).parent_path().parent_path() / "scenes" / "vase.obj").string();
  const T cases[] = {
      {R"({"file": "x.png", "checker": {"size": 8}})", "meshes[0].texture: a texture has one of 'file' and 'checker'"},
      {R"({"checker": {"size": 8}, "filter": "trilinear"})", "meshes[0].texture.filter"},
      {R"({"file": "no_such_texture.png"})", "no_such_texture.png"},
      {R"({"checker": {"size": 8, "squares": 9}})", "meshes[0].texture.checker.squares: must be at most size"},
      {R"({"checker": {"size": 8}, "wrap": ["repeat", "mirror"]})", "meshes[0].texture.wrap[1]"},
      {R"({"checker": {"size": 8}, "repeat": 5000})", "meshes[0].texture.repeat"},
      {R"({"checker": {"size": 5000}})", "meshes[0].texture.checker.size"},
      {R"({"checker": {"size": 8}, "colors": [[1, 1, 1]]})", "meshes[0].texture"},
  };
  int n = 0;
  for (const T& t : cases) {
    const std::string text =
        std::string("{\n  \"size\": [64, 48],\n  \"camera\": {\"eye\": [0, 2, 3], \"target\": [0, 0, 0]},\n") +
        "  \"meshes\": [\n    {\"name\": \"floor\", \"primitive\": \"plane\", \"size\": 2,\n" +
        "     \"texture\": " + t.texture + "}\n  ]\n}\n";
    const std::string path = write_temp("bad_texture_" + std::to_string(n++) + ".json", text);
    SceneD s;
    std::string err;
    CAPTURE(text);
    CHECK_FALSE(load_scene(path, &s, &err));
    CAPTURE(err);
    CHECK(err.find(", line 6:") != std::string::npos);
    CHECK(err.find(t.detail) != std::string::npos);
  }
  // An OBJ without texture coordinates cannot take a texture.
  const std::string text =
      "{\n  \"size\": [64, 48],\n  \"camera\": {\"eye\": [0, 2, 3], \"target\": [0, 0, 0]},\n"
      "  \"meshes\": [\n    {\"name\": \"vase\", \"obj\": \"" +
      vase +
      "\",\n"
      "     \"texture\": {\"checker\": {\"size\": 8}}}\n  ]\n}\n";
  SceneD s;
  std::string err;
  CHECK_FALSE(load_scene(write_temp("bad_texture_obj.json", text), &s, &err));
  CAPTURE(err);
  CHECK(err.find(", line 6:") != std::string::npos);
  CHECK(err.find("has no texture coordinates") != std::string::npos);
}
