// SPDX-License-Identifier: MIT
// host_sim/obj_load.cpp — see obj_load.hpp.
#define TINYOBJLOADER_USE_DOUBLE  // as host_sim/tinyobj.cpp, which compiles the implementation
#include "obj_load.hpp"

#include <tiny_obj_loader.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <new>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "host_math.hpp"
#include "primitives.hpp"
#include "text.hpp"

namespace fixshade::host {

namespace fs = std::filesystem;

bool read_text_file(const std::string& path, size_t max_bytes, std::string* text, std::string* error) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory) {
    *error = path + ": cannot be read: " + ec.message();  // e.g. a symbolic link loop
    return false;
  }
  if (!fs::exists(st)) {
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
  std::string t(static_cast<size_t>(size), '\0');  // throws bad_alloc rather than reading less
  in.read(t.data(), static_cast<std::streamsize>(t.size()));
  if (in.bad() || static_cast<uintmax_t>(in.gcount()) != size) {
    *error = path + ": read error";
    return false;
  }
  *text = std::move(t);
  return true;
}

namespace {

constexpr size_t kMaxObjBytes = size_t{64} << 20;
constexpr size_t kMaxMtlBytes = size_t{4} << 20;
constexpr double kCoordLimit = 32768.0;  // Q16.16: |v| < 2^15
constexpr double kColourLimit = 256.0;
constexpr double kMaxNs = 2048.0;
constexpr uint64_t kMaxCount = 65535;              // uint16 triangle counts and indices
constexpr int kMaxFaceVertices = 255;              // keeps ear clipping (O(n²)) cheap
constexpr size_t kMaxElements = size_t{1} << 20;   // v, vn and vt statements, each
constexpr std::string_view kBom = "\xEF\xBB\xBF";  // UTF-8 byte-order mark

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

std::string_view without_bom(std::string_view t) {
  return t.substr(0, kBom.size()) == kBom ? t.substr(kBom.size()) : t;
}

// A read-only stream buffer over text in memory that reports its read position, so the
// callbacks know where the parser is (tinyobjloader reads one line, then calls back).
class ViewBuf final : public std::streambuf {
 public:
  explicit ViewBuf(std::string_view t) {
    char* b = const_cast<char*>(t.data());  // never written: no put area, no putback
    setg(b, b, b + t.size());
  }
  size_t position() const { return static_cast<size_t>(gptr() - eback()); }

 protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    if (off != 0 || dir != std::ios_base::cur) return pos_type(off_type(-1));
    return pos_type(static_cast<off_type>(position()));
  }
};

struct FaceRef {
  uint32_t v;  // 0-based position
  int32_t n;   // 0-based normal, −1: none
  int32_t t;   // 0-based texture coordinate, −1: none
};

struct Face {
  size_t first;  // into ObjParse::refs
  int count;     // vertices
  int material;  // −1: none
  size_t end;    // parser position after the face's line
};

// Everything the callbacks gather, and the first error (with its line).
struct ObjParse {
  std::string_view text;  // what the parser reads (byte-order mark removed)
  std::string path;
  fs::path dir;
  const ReadFile* read_mtl = nullptr;
  const ViewBuf* buf = nullptr;
  std::string error;
  std::vector<V3> v, vn;
  std::vector<std::array<double, 2>> vt;  // texture coordinates (u, v)
  std::vector<FaceRef> refs;
  std::vector<Face> faces;
  uint64_t triangles = 0;
  int material = -1;
  bool have_mtllib = false;
  std::vector<tinyobj::material_t> materials;

  LineCursor lines{std::string_view()};  // over text; the parser's position only grows

  bool failed() const { return !error.empty(); }
  // The line the parser has just read: the one holding the byte before its position.
  size_t line() {
    const size_t p = buf->position();
    return lines.line_of(p > 0 ? p - 1 : 0);
  }
  bool has_comment_mark() const {  // on the line just read (for a better message only)
    size_t e = buf->position();
    while (e > 0 && (text[e - 1] == '\n' || text[e - 1] == '\r')) --e;
    size_t s = e;
    while (s > 0 && text[s - 1] != '\n' && text[s - 1] != '\r') --s;
    return text.substr(s, e - s).find('#') != std::string_view::npos;
  }
  void fail(const std::string& what) {
    if (error.empty()) error = path + ", line " + std::to_string(line()) + ": " + what;
  }
};

ObjParse& parse_of(void* user) {
  return *static_cast<ObjParse*>(user);
}

void on_vertex(void* user, double x, double y, double z, double /*w, or the first vertex colour*/) {
  ObjParse& p = parse_of(user);
  if (p.failed()) return;
  if (p.v.size() >= kMaxElements) return p.fail("more than 1048576 vertices (v)");
  for (const double c : {x, y, z}) {
    if (!std::isfinite(c)) return p.fail("vertex coordinate reads as " + num(c) + ": not finite");
    if (!(std::fabs(c) < kCoordLimit))
      return p.fail("vertex coordinate " + num(c) + " not representable in Q16.16 (|v| must be < 32768)");
  }
  p.v.push_back({x, y, z});
}

void on_normal(void* user, double x, double y, double z) {
  ObjParse& p = parse_of(user);
  if (p.failed()) return;
  if (p.vn.size() >= kMaxElements) return p.fail("more than 1048576 normals (vn)");
  const V3 n{x, y, z};
  const double l = length(n);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return p.fail("normal reads as not finite");
  if (!(l > 1e-12) || !std::isfinite(l)) return p.fail("zero-length or overflowing normal");
  p.vn.push_back(n);
}

void on_texcoord(void* user, double u, double v, double /*w*/) {
  ObjParse& p = parse_of(user);
  if (p.failed()) return;
  if (p.vt.size() >= kMaxElements) return p.fail("more than 1048576 texture coordinates (vt)");
  for (const double c : {u, v}) {
    if (!std::isfinite(c)) return p.fail("texture coordinate reads as " + num(c) + ": not finite");
    if (!(std::fabs(c) < kCoordLimit))
      return p.fail("texture coordinate " + num(c) + " not representable in Q16.16 (|vt| must be < 32768)");
  }
  p.vt.push_back({u, v});
}

// OBJ index `raw` (1-based, or negative: relative to the `count` defined so far) as a
// 0-based index, or −1 when it falls outside [0, count).
int64_t resolve(int raw, size_t count) {
  const int64_t i = raw > 0 ? int64_t{raw} - 1 : static_cast<int64_t>(count) + raw;
  return i >= 0 && i < static_cast<int64_t>(count) ? i : -1;
}

void on_face(void* user, tinyobj::index_t* ix, int n) {
  ObjParse& p = parse_of(user);
  if (p.failed()) return;
  if (n < 3) return p.fail("a face needs at least 3 vertices");
  if (n > kMaxFaceVertices) return p.fail("a face of " + std::to_string(n) + " vertices (at most 255)");
  const size_t first = p.refs.size();
  for (int k = 0; k < n; ++k) {
    const tinyobj::index_t r = ix[k];
    if (r.vertex_index == 0) {
      std::string what = "vertex index 0 in face vertex " + std::to_string(k + 1) + " (OBJ indices start at 1";
      if (p.has_comment_mark())
        what += "; a comment after a face is read as more vertices: put comments on a line of their own";
      else
        what += "; a word that is not a decimal integer reads as 0";
      p.refs.resize(first);
      return p.fail(what + ")");
    }
    const struct {
      int raw;
      size_t count;
      const char* what;
    } parts[3] = {{r.vertex_index, p.v.size(), "vertex"},
                  {r.texcoord_index, p.vt.size(), "texture coordinate"},
                  {r.normal_index, p.vn.size(), "normal"}};
    int64_t got[3] = {-1, -1, -1};
    for (int q = 0; q < 3; ++q) {
      if (parts[q].raw == 0) continue;  // not given (v, v/t, v//n)
      got[q] = resolve(parts[q].raw, parts[q].count);
      if (got[q] < 0) {
        p.refs.resize(first);
        return p.fail(std::string(parts[q].what) + " index " + std::to_string(parts[q].raw) + " out of range (" +
                      std::to_string(parts[q].count) + " defined so far)");
      }
    }
    p.refs.push_back({static_cast<uint32_t>(got[0]), static_cast<int32_t>(got[2]), static_cast<int32_t>(got[1])});
  }
  p.triangles += static_cast<uint64_t>(n - 2);
  if (p.triangles > kMaxCount) return p.fail("more than 65535 triangles (uint16 triangle count)");
  p.faces.push_back({first, n, p.material, p.buf->position()});
}

void on_usemtl(void* user, const char* name, int id) {
  ObjParse& p = parse_of(user);
  if (p.failed()) return;
  if (id < 0)
    return p.fail("usemtl " + quote(name) +
                  (p.have_mtllib ? ": no such material in the mtllib files" : " before any mtllib"));
  p.material = id;
}

// Line of the MTL statement that set material k's value got(m) to `value`: the first prefix of
// the file (in whole lines) whose parse already gives it, found by bisection — the parser
// itself locates it. Called only to report an error.
template <typename Get>
size_t mtl_line(std::string_view text, size_t k, Get got, double value) {
  auto has = [&](size_t lines) {
    const std::string prefix(text.substr(0, end_of_lines(text, lines)));
    std::istringstream in(prefix);
    std::vector<tinyobj::material_t> ms;
    std::map<std::string, int> map;
    std::string warn, err;
    tinyobj::LoadMtl(&map, &ms, &in, &warn, &err);
    return ms.size() > k && same(got(ms[k]), value);
  };
  size_t lo = 0, hi = line_at(text, text.size());  // has(lo) is false, has(hi) true
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    (has(mid) ? hi : lo) = mid;
  }
  return hi;
}

// The MTL reader tinyobjloader calls for each mtllib name: reads the file like every other
// input (bounded, regular files only), parses it with LoadMtl and checks what it parsed.
class MtlReader final : public tinyobj::MaterialReader {
 public:
  explicit MtlReader(ObjParse* p) : p_(p) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* map,
                  std::string* warn, std::string* err) override {
    if (p_->failed()) return false;
    const std::string path = (p_->dir / name).string();
    std::string raw, e;
    if (!(*p_->read_mtl)(path, kMaxMtlBytes, &raw, &e)) {
      p_->fail("mtllib: " + e);
      return false;
    }
    const std::string_view text = without_bom(raw);
    const size_t before = materials->size();
    ViewBuf buf(text);
    std::istream in(&buf);
    tinyobj::LoadMtl(map, materials, &in, warn, err);
    p_->have_mtllib = true;
    for (size_t i = before; i < materials->size(); ++i)
      if (!check(path, text, i - before, (*materials)[i])) return false;
    p_->materials = *materials;
    return true;
  }

 private:
  bool check(const std::string& path, std::string_view text, size_t k, const tinyobj::material_t& m) {
    static const char* const kKeys[4] = {"Ka", "Kd", "Ks", "Ke"};
    const double* rgb[4] = {m.ambient, m.diffuse, m.specular, m.emission};
    for (int c = 0; c < 4; ++c)
      for (int j = 0; j < 3; ++j) {
        const double v = rgb[c][j];
        if (std::isfinite(v) && v >= 0 && v <= kColourLimit) continue;
        auto got = [c, j](const tinyobj::material_t& x) {
          const double* f[4] = {x.ambient, x.diffuse, x.specular, x.emission};
          return f[c][j];
        };
        p_->fail("mtllib: " + path + ", line " + std::to_string(mtl_line(text, k, got, v)) + ": " + kKeys[c] + ": " +
                 num(v) + " outside [0, 256] (material " + quote(m.name) + ")");
        return false;
      }
    if (!(std::isfinite(m.shininess) && m.shininess >= 0 && m.shininess <= kMaxNs)) {
      auto got = [](const tinyobj::material_t& x) { return x.shininess; };
      p_->fail("mtllib: " + path + ", line " + std::to_string(mtl_line(text, k, got, m.shininess)) +
               ": Ns: " + num(m.shininess) + " outside [0, 2048] (n_shiny; material " + quote(m.name) + ")");
      return false;
    }
    return true;
  }

  ObjParse* p_;
};

V3 rgb(const double c[3]) {
  return {c[0], c[1], c[2]};
}

bool load_obj_impl(std::string_view raw, const std::string& path, const ReadFile& read_mtl, std::vector<MeshD>* out,
                   std::string* error) {
  ObjParse p;
  p.text = without_bom(raw);
  p.lines = LineCursor(p.text);
  p.path = path;
  p.dir = fs::path(path).parent_path();
  p.read_mtl = &read_mtl;
  ViewBuf buf(p.text);
  p.buf = &buf;
  std::istream in(&buf);
  tinyobj::callback_t cb;
  cb.vertex_cb = on_vertex;
  cb.normal_cb = on_normal;
  cb.texcoord_cb = on_texcoord;
  cb.index_cb = on_face;
  cb.usemtl_cb = on_usemtl;
  MtlReader mtl(&p);
  std::string warn, err;
  tinyobj::LoadObjWithCallback(in, cb, &p, &mtl, &warn, &err);
  if (p.failed()) {
    *error = p.error;
    return false;
  }
  const size_t last = line_at(p.text, p.text.size());
  if (p.v.empty()) {
    *error = path + ", line " + std::to_string(last) + ": " + (p.text.empty() ? "file is empty" : "no vertices (v)");
    return false;
  }
  if (p.faces.empty()) {
    *error = path + ", line " + std::to_string(last) + ": no faces (f)";
    return false;
  }

  bool all_normals = true, all_texcoords = true;
  for (const FaceRef& r : p.refs) all_normals = all_normals && r.n >= 0, all_texcoords = all_texcoords && r.t >= 0;
  struct Group {
    MeshD mesh;
    std::map<std::array<int64_t, 3>, uint32_t> remap;  // (v, vn, vt) → vertex
  };
  std::map<int, Group> groups;  // by material id, −1 = none
  const std::string stem = fs::path(path).filename().string();
  std::vector<V3> corner;
  std::vector<uint32_t> tris;
  for (const Face& f : p.faces) {
    const int mid = f.material >= 0 && static_cast<size_t>(f.material) < p.materials.size() ? f.material : -1;
    Group& g = groups[mid];
    if (g.mesh.name.empty()) {
      g.mesh.name = mid >= 0 ? stem + ":" + p.materials[static_cast<size_t>(mid)].name : stem;
      if (mid >= 0) {
        const tinyobj::material_t& mt = p.materials[static_cast<size_t>(mid)];
        g.mesh.material.ambient = rgb(mt.ambient);
        g.mesh.material.diffuse = rgb(mt.diffuse);
        g.mesh.material.specular = rgb(mt.specular);
        g.mesh.material.emission = rgb(mt.emission);
        g.mesh.material.shininess = std::round(mt.shininess);
        if (!mt.diffuse_texname.empty()) g.mesh.texture_file = (p.dir / mt.diffuse_texname).lexically_normal().string();
      }
    }
    corner.clear();
    for (int k = 0; k < f.count; ++k) corner.push_back(p.v[p.refs[f.first + static_cast<size_t>(k)].v]);
    tris.clear();
    triangulate_polygon(corner.data(), corner.size(), &tris);
    for (const uint32_t t : tris) {
      const FaceRef r = p.refs[f.first + t];
      const std::array<int64_t, 3> key{r.v, all_normals ? r.n : -1, all_texcoords ? r.t : -1};
      auto it = g.remap.find(key);
      if (it == g.remap.end()) {
        if (g.mesh.positions.size() >= kMaxCount) {
          *error = path + ", line " + std::to_string(line_at(p.text, f.end - 1)) +
                   ": more than 65535 vertices in mesh " + quote(g.mesh.name) + " (uint16 indices)";
          return false;
        }
        it = g.remap.emplace(key, static_cast<uint32_t>(g.mesh.positions.size())).first;
        g.mesh.positions.push_back(p.v[r.v]);
        if (all_normals) g.mesh.normals.push_back(normalize(p.vn[static_cast<size_t>(r.n)]));
        if (all_texcoords) g.mesh.texcoords.push_back(p.vt[static_cast<size_t>(r.t)]);
      }
      g.mesh.indices.push_back(it->second);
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

// guarded for a step that appends meshes to *out: when it fails, also drops what it appended
// (it appends only on success, but can throw halfway through appending, or succeed after an
// allocation failure it swallowed).
template <typename F>
bool guarded_append(const std::string& path, std::vector<MeshD>* out, std::string* error, F&& f) {
  const size_t before = out->size();
  return guarded(path, error, f, [&] {
    while (out->size() > before) out->pop_back();
  });
}

}  // namespace

bool load_obj_text(const std::string& text, const std::string& path, const ReadFile& read_mtl, std::vector<MeshD>* out,
                   std::string* error) {
  return guarded_append(path, out, error, [&] { return load_obj_impl(text, path, read_mtl, out, error); });
}

bool load_obj(const std::string& path, std::vector<MeshD>* out, std::string* error) {
  return guarded_append(path, out, error, [&] {
    std::string text;
    return read_text_file(path, kMaxObjBytes, &text, error) && load_obj_impl(text, path, read_text_file, out, error);
  });
}

}  // namespace fixshade::host
