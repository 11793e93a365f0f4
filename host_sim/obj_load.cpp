// SPDX-License-Identifier: MIT
// host_sim/obj_load.cpp — see obj_load.hpp.
#define TINYOBJLOADER_IMPLEMENTATION
#define TINYOBJLOADER_USE_DOUBLE
#include "obj_load.hpp"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "host_math.hpp"
#include "primitives.hpp"

namespace fixshade::host {

namespace fs = std::filesystem;

bool read_text_file(const std::string& path, size_t max_bytes, std::string* text, std::string* error) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    *error = path + ": no such file";
    return false;
  }
  if (fs::is_directory(st)) {
    *error = path + ": is a directory, not a file";
    return false;
  }
  if (!fs::is_regular_file(st)) {
    *error = path + ": not a regular file";
    return false;
  }
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    *error = path + ": cannot read its size: " + ec.message();
    return false;
  }
  if (size > max_bytes) {
    *error = path + ": file too large (" + std::to_string(size) + " bytes, at most " + std::to_string(max_bytes) + ")";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    *error = path + ": read error";
    return false;
  }
  *text = ss.str();
  return true;
}

namespace {

constexpr size_t kMaxObjBytes = size_t{64} << 20;
constexpr size_t kMaxMtlBytes = size_t{4} << 20;
constexpr double kCoordLimit = 32768.0;  // Q16.16: |v| < 2^15
constexpr double kColourLimit = 256.0;
constexpr uint64_t kMaxCount = 65535;

std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> t;
  size_t i = 0;
  const size_t end = line.find('#');
  const size_t n = end == std::string::npos ? line.size() : end;
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\v' || line[i] == '\f')) ++i;
    const size_t s = i;
    while (i < n && !(line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\v' || line[i] == '\f')) ++i;
    if (i > s) t.push_back(line.substr(s, i - s));
  }
  return t;
}

bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  *out = v;
  return true;
}

bool parse_long(const std::string& s, long long* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  *out = v;
  return true;
}

struct Where {
  const std::string& file;
  size_t line;
  std::string* error;
  bool fail(const std::string& what) const {
    *error = file + ", line " + std::to_string(line) + ": " + what;
    return false;
  }
};

// A number token that must be finite; name for the message.
bool number(const Where& w, const std::string& tok, const char* name, double* out) {
  if (!parse_double(tok, out)) return w.fail(std::string(name) + ": '" + tok + "' is not a number");
  if (!std::isfinite(*out)) return w.fail(std::string(name) + ": '" + tok + "' is not finite");
  return true;
}

// Validates the MTL file and collects its material names.
bool check_mtl(const std::string& path, std::set<std::string>* names, std::string* error) {
  std::string text;
  if (!read_text_file(path, kMaxMtlBytes, &text, error)) return false;
  std::istringstream in(text);
  std::string line;
  size_t ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const Where w{path, ln, error};
    const std::vector<std::string> t = tokens_of(line);
    if (t.empty()) continue;
    const std::string& k = t[0];
    if (k == "newmtl") {
      if (t.size() != 2) return w.fail("newmtl needs exactly one name");
      names->insert(t[1]);
    } else if (k == "Ka" || k == "Kd" || k == "Ks" || k == "Ke") {
      if (t.size() != 4) return w.fail(k + " needs exactly three numbers r g b");
      for (size_t i = 1; i < 4; ++i) {
        double v = 0;
        if (!number(w, t[i], k.c_str(), &v)) return false;
        if (v < 0 || v > kColourLimit) return w.fail(k + ": " + t[i] + " outside [0, 256]");
      }
    } else if (k == "Ns") {
      if (t.size() != 2) return w.fail("Ns needs exactly one number");
      double v = 0;
      if (!number(w, t[1], "Ns", &v)) return false;
      if (v < 0 || v > 2048) return w.fail("Ns: " + t[1] + " outside [0, 2048] (n_shiny)");
    }
  }
  return true;
}

// The line-by-line check described in obj_load.hpp.
bool check_obj(const std::string& path, const std::string& text, std::string* error) {
  const fs::path dir = fs::path(path).parent_path();
  std::istringstream in(text);
  std::string line;
  size_t ln = 0;
  long long nv = 0, nt = 0, nn = 0;
  uint64_t triangles = 0;
  bool have_mtllib = false;
  std::set<std::string> materials;
  while (std::getline(in, line)) {
    ++ln;
    const Where w{path, ln, error};
    const std::vector<std::string> t = tokens_of(line);
    if (t.empty()) continue;
    const std::string& k = t[0];
    if (k == "v") {
      if (t.size() != 4 && t.size() != 5 && t.size() != 7) return w.fail("v needs x y z (optionally w, or r g b)");
      for (size_t i = 1; i < t.size(); ++i) {
        double v = 0;
        if (!number(w, t[i], "vertex coordinate", &v)) return false;
        if (i <= 3 && !(std::fabs(v) < kCoordLimit))
          return w.fail("vertex coordinate " + t[i] + " not representable in Q16.16 (|v| must be < 32768)");
      }
      if (t.size() == 5) {
        double wv = 0;
        parse_double(t[4], &wv);
        if (wv != 1.0) return w.fail("v with w != 1 is not supported");
      }
      ++nv;
    } else if (k == "vn") {
      if (t.size() != 4) return w.fail("vn needs exactly three numbers");
      V3 n{};
      if (!number(w, t[1], "normal", &n.x) || !number(w, t[2], "normal", &n.y) || !number(w, t[3], "normal", &n.z))
        return false;
      const double l = length(n);
      if (!(l > 1e-12) || !std::isfinite(l)) return w.fail("zero-length or overflowing normal");
      ++nn;
    } else if (k == "vt") {
      if (t.size() < 2 || t.size() > 4) return w.fail("vt needs one to three numbers");
      for (size_t i = 1; i < t.size(); ++i) {
        double v = 0;
        if (!number(w, t[i], "texture coordinate", &v)) return false;
      }
      ++nt;
    } else if (k == "f") {
      const size_t refs = t.size() - 1;
      if (refs < 3) return w.fail("a face needs at least 3 vertices");
      if (refs > 255) return w.fail("a face of " + std::to_string(refs) + " vertices (at most 255)");
      for (size_t i = 1; i < t.size(); ++i) {
        std::vector<std::string> parts;
        size_t s = 0;
        for (;;) {
          const size_t e = t[i].find('/', s);
          parts.push_back(t[i].substr(s, e == std::string::npos ? std::string::npos : e - s));
          if (e == std::string::npos) break;
          s = e + 1;
        }
        if (parts.size() > 3 || parts[0].empty() || (parts.size() == 3 && parts[2].empty()))
          return w.fail("bad face vertex '" + t[i] + "' (v, v/t, v//n or v/t/n)");
        const char* what[3] = {"vertex", "texture coordinate", "normal"};
        const long long have[3] = {nv, nt, nn};
        for (size_t p = 0; p < parts.size(); ++p) {
          if (parts[p].empty()) continue;
          long long idx = 0;
          if (!parse_long(parts[p], &idx)) return w.fail("bad index '" + parts[p] + "' in '" + t[i] + "'");
          if (idx == 0) return w.fail(std::string(what[p]) + " index 0 (OBJ indices start at 1)");
          if (idx > have[p] || -idx > have[p])
            return w.fail(std::string(what[p]) + " index " + parts[p] + " out of range (" + std::to_string(have[p]) +
                          " defined so far)");
        }
      }
      triangles += refs - 2;
      if (triangles > kMaxCount) return w.fail("more than 65535 triangles (uint16 triangle count)");
    } else if (k == "mtllib") {
      if (t.size() < 2) return w.fail("mtllib needs a file name");
      for (size_t i = 1; i < t.size(); ++i) {
        const std::string mtl = (dir / t[i]).string();
        std::string e;
        if (!check_mtl(mtl, &materials, &e)) return w.fail("mtllib: " + e);
      }
      have_mtllib = true;
    } else if (k == "usemtl") {
      if (t.size() != 2) return w.fail("usemtl needs exactly one name");
      if (!have_mtllib) return w.fail("usemtl " + t[1] + " before any mtllib");
      if (materials.count(t[1]) == 0) return w.fail("usemtl " + t[1] + ": no such material in the mtllib files");
    }
    // Other statements (o, g, s, l, p, ...) do not affect triangle meshes and are ignored.
  }
  if (nv == 0) {
    *error = path + ", line " + std::to_string(ln == 0 ? 1 : ln) + ": " +
             (text.empty() ? "file is empty" : "no vertices (v)");
    return false;
  }
  if (triangles == 0) {
    *error = path + ", line " + std::to_string(ln) + ": no faces (f)";
    return false;
  }
  return true;
}

V3 v3_at(const std::vector<double>& a, int i) {
  const size_t k = static_cast<size_t>(i) * 3;
  return {a[k], a[k + 1], a[k + 2]};
}

V3 rgb(const double c[3]) {
  return {c[0], c[1], c[2]};
}

}  // namespace

namespace {
bool load_obj_impl(const std::string& path, std::vector<MeshD>* out, std::string* error);
}

bool load_obj(const std::string& path, std::vector<MeshD>* out, std::string* error) {
  bool ok = false;
  try {
    ok = load_obj_impl(path, out, error);
  } catch (const std::exception& e) {
    *error = path + ": internal error while loading: " + e.what();
  }
  if (!ok)
    for (char& ch : *error)
      if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f) ch = '?';
  return ok;
}

namespace {

bool load_obj_impl(const std::string& path, std::vector<MeshD>* out, std::string* error) {
  std::string text;
  if (!read_text_file(path, kMaxObjBytes, &text, error)) return false;
  if (!check_obj(path, text, error)) return false;

  tinyobj::ObjReaderConfig cfg;
  cfg.triangulate = true;
  cfg.triangulation_method = "simple";
  cfg.vertex_color = false;
  cfg.mtl_search_path = fs::path(path).parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, cfg)) {
    *error = path + ": " + (reader.Error().empty() ? std::string("tinyobjloader failed") : reader.Error());
    while (!error->empty() && error->back() == '\n') error->pop_back();
    return false;
  }
  const tinyobj::attrib_t& at = reader.GetAttrib();
  const std::vector<tinyobj::material_t>& mats = reader.GetMaterials();
  const int nv = static_cast<int>(at.vertices.size() / 3), nn = static_cast<int>(at.normals.size() / 3);

  bool all_normals = true;
  for (const tinyobj::shape_t& sh : reader.GetShapes())
    for (const tinyobj::index_t& ix : sh.mesh.indices) {
      // The line check has bounded every index; this guards against any disagreement.
      if (ix.vertex_index < 0 || ix.vertex_index >= nv || ix.normal_index >= nn) {
        *error = path + ": index out of range after parsing";
        return false;
      }
      if (ix.normal_index < 0) all_normals = false;
      // The line check rejects zero normals, but tinyobjloader splits lines differently (a lone
      // carriage return ends a line for it): check again what it actually parsed.
      if (ix.normal_index >= 0) {
        const V3 n = v3_at(at.normals, ix.normal_index);
        const double l2 = n.x * n.x + n.y * n.y + n.z * n.z;
        if (!(l2 > 1e-24) || !std::isfinite(l2)) {
          *error = path + ": normal " + std::to_string(ix.normal_index + 1) +
                   " is zero-length or not finite as parsed (check for stray carriage returns)";
          return false;
        }
      }
    }

  struct Group {
    MeshD mesh;
    std::map<std::pair<int, int>, uint32_t> remap;
  };
  std::map<int, Group> groups;  // by material id, −1 = none
  const std::string stem = fs::path(path).filename().string();
  for (const tinyobj::shape_t& sh : reader.GetShapes()) {
    const tinyobj::mesh_t& m = sh.mesh;
    size_t base = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
      const size_t fv = m.num_face_vertices[f];
      if (fv != 3 || base + 3 > m.indices.size()) {
        *error = path + ": face not triangulated";
        return false;
      }
      int mid = f < m.material_ids.size() ? m.material_ids[f] : -1;
      if (mid >= static_cast<int>(mats.size())) mid = -1;
      Group& g = groups[mid];
      if (g.mesh.name.empty()) {
        g.mesh.name = mid >= 0 ? stem + ":" + mats[static_cast<size_t>(mid)].name : stem;
        if (mid >= 0) {
          const tinyobj::material_t& mt = mats[static_cast<size_t>(mid)];
          g.mesh.material.ambient = rgb(mt.ambient);
          g.mesh.material.diffuse = rgb(mt.diffuse);
          g.mesh.material.specular = rgb(mt.specular);
          g.mesh.material.emission = rgb(mt.emission);
          g.mesh.material.shininess = std::round(mt.shininess);
        }
      }
      for (size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t ix = m.indices[base + k];
        const std::pair<int, int> key{ix.vertex_index, all_normals ? ix.normal_index : -1};
        auto it = g.remap.find(key);
        if (it == g.remap.end()) {
          if (g.mesh.positions.size() >= kMaxCount) {
            *error = path + ": more than 65535 vertices in mesh " + g.mesh.name + " (uint16 indices)";
            return false;
          }
          it = g.remap.emplace(key, static_cast<uint32_t>(g.mesh.positions.size())).first;
          g.mesh.positions.push_back(v3_at(at.vertices, ix.vertex_index));
          if (all_normals) g.mesh.normals.push_back(normalize(v3_at(at.normals, ix.normal_index)));
        }
        g.mesh.indices.push_back(it->second);
      }
      base += fv;
    }
  }
  std::vector<MeshD> made;
  for (auto& [mid, g] : groups) {
    (void)mid;
    if (!all_normals) estimate_normals_area(&g.mesh);
    made.push_back(std::move(g.mesh));
  }
  for (MeshD& m : made) out->push_back(std::move(m));
  return true;
}

}  // namespace

}  // namespace fixshade::host
