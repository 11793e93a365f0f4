// SPDX-License-Identifier: MIT
// host_sim/scene_load.cpp — see scene_load.hpp and docs/scene-format.md.
#include "scene_load.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "fixshade/shadow.hpp"
#include "host_math.hpp"
#include "obj_load.hpp"
#include "primitives.hpp"

namespace fixshade::host {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr size_t kMaxSceneBytes = size_t{4} << 20;
constexpr int kMaxDepth = 64;
constexpr double kQ16Limit = 32768.0;  // |v| < 2^15 for Q16.16
constexpr double kColourMax = 256.0;
constexpr size_t kMaxMeshes = 1024;
constexpr uint64_t kMaxCount = 65535;

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string child(const std::string& p, const std::string& k) {
  return p.empty() ? k : p + "." + k;
}
std::string elem(const std::string& p, size_t i) {
  return p + "[" + std::to_string(i) + "]";
}

// The line on which each JSON path's key (or, for array elements, value) starts. Runs on
// text nlohmann has accepted and whose nesting depth was checked, so recursion is bounded;
// it still never reads past the end.
class LineIndex {
 public:
  // Returns false on a duplicate key (nlohmann would silently keep the last one).
  bool build(const std::string& s, std::string* dup) {
    s_ = &s;
    pos_ = 0;
    line_ = 1;
    dup_ = dup;
    ok_ = true;
    value("");
    return ok_;
  }
  int line_of(std::string path) const {
    for (;;) {
      const auto it = at_.find(path);
      if (it != at_.end()) return it->second;
      if (path.empty()) return 0;
      const size_t cut = path.find_last_of(".[");
      path = cut == std::string::npos ? std::string() : path.substr(0, cut);
    }
  }

 private:
  bool more() const { return pos_ < s_->size(); }
  char cur() const { return (*s_)[pos_]; }
  void ws() {
    while (more() && (cur() == ' ' || cur() == '\t' || cur() == '\r' || cur() == '\n')) {
      if (cur() == '\n') ++line_;
      ++pos_;
    }
  }
  std::string str() {
    std::string r;
    if (!more() || cur() != '"') return r;
    ++pos_;
    while (more() && cur() != '"') {
      if (cur() == '\\') {
        r += cur();
        ++pos_;
        if (!more()) break;
      }
      r += cur();
      ++pos_;
    }
    if (more()) ++pos_;
    return r;
  }
  void value(const std::string& path) {
    ws();
    if (!more()) return;
    at_.emplace(path, line_);
    const char c = cur();
    if (c == '{') {
      ++pos_;
      for (;;) {
        ws();
        if (!more()) return;
        if (cur() == '}') {
          ++pos_;
          return;
        }
        if (cur() == ',') {
          ++pos_;
          continue;
        }
        const std::string k = child(path, str());
        if (!at_.emplace(k, line_).second && ok_) {
          ok_ = false;
          *dup_ = k;
          dup_line_ = line_;
        }
        ws();
        if (more() && cur() == ':') ++pos_;
        value(k);
      }
    } else if (c == '[') {
      ++pos_;
      size_t i = 0;
      for (;;) {
        ws();
        if (!more()) return;
        if (cur() == ']') {
          ++pos_;
          return;
        }
        if (cur() == ',') {
          ++pos_;
          continue;
        }
        value(elem(path, i++));
      }
    } else if (c == '"') {
      str();
    } else {
      while (more() && cur() != ',' && cur() != ']' && cur() != '}' && cur() != ' ' && cur() != '\t' && cur() != '\r' &&
             cur() != '\n')
        ++pos_;
    }
  }

  const std::string* s_ = nullptr;
  size_t pos_ = 0;
  int line_ = 1;
  std::string* dup_ = nullptr;
  bool ok_ = true;

 public:
  int dup_line_ = 0;

 private:
  std::map<std::string, int> at_;
};

struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  bool has(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string text() const {
    return std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
  }
};

const Range kAnyCoord{-kQ16Limit, kQ16Limit, true, true};
const Range kColour{0, kColourMax};

class Ctx {
 public:
  std::string file;
  LineIndex lines;
  std::string* error = nullptr;

  bool fail(const std::string& path, const std::string& msg) const {
    const int ln = lines.line_of(path);
    *error = file + (ln > 0 ? ", line " + std::to_string(ln) : std::string()) + ": " +
             (path.empty() ? std::string() : path + ": ") + msg;
    return false;
  }

  // o must be an object whose keys are all in allowed (or "comment").
  bool keys(const json& o, const std::string& p, std::initializer_list<const char*> allowed) const {
    if (!o.is_object()) return fail(p, "must be an object");
    for (auto it = o.begin(); it != o.end(); ++it) {
      const std::string& k = it.key();
      bool known = k == "comment";
      for (const char* a : allowed) known = known || k == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        return fail(child(p, k), "unknown key '" + k + "' (allowed here: " + list + ", comment)");
      }
      if (k == "comment" && !it.value().is_string() && !it.value().is_array())
        return fail(child(p, k), "a comment must be a string or an array of strings");
    }
    return true;
  }

  bool number_value(const json& v, const std::string& p, const Range& r, double* out) const {
    if (!v.is_number()) return fail(p, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) return fail(p, "must be finite");
    if (!r.has(d)) return fail(p, "must be in " + r.text() + " (got " + fmt(d) + ")");
    *out = d;
    return true;
  }

  // Optional number (required = true: it must be there).
  bool number(const json& o, const std::string& p, const char* k, const Range& r, double* out,
              bool required = false) const {
    if (!o.contains(k)) return required ? fail(p, std::string("missing key '") + k + "'") : true;
    return number_value(o[k], child(p, k), r, out);
  }

  bool integer(const json& o, const std::string& p, const char* k, int lo, int hi, int* out) const {
    if (!o.contains(k)) return true;
    double d = 0;
    if (!number_value(o[k], child(p, k), Range{double(lo), double(hi)}, &d)) return false;
    if (d != std::floor(d)) return fail(child(p, k), "must be an integer (got " + fmt(d) + ")");
    *out = static_cast<int>(d);
    return true;
  }

  bool vec3_value(const json& v, const std::string& p, const Range& r, V3* out) const {
    if (!v.is_array() || v.size() != 3) return fail(p, "must be an array of three numbers [x, y, z]");
    double c[3];
    for (size_t i = 0; i < 3; ++i)
      if (!number_value(v[i], elem(p, i), r, &c[i])) return false;
    *out = {c[0], c[1], c[2]};
    return true;
  }

  bool vec3(const json& o, const std::string& p, const char* k, const Range& r, V3* out, bool required = false) const {
    if (!o.contains(k)) return required ? fail(p, std::string("missing key '") + k + "'") : true;
    return vec3_value(o[k], child(p, k), r, out);
  }

  // A direction: non-zero, normalised.
  bool direction(const json& o, const std::string& p, const char* k, V3* out, bool required) const {
    if (!o.contains(k)) return required ? fail(p, std::string("missing key '") + k + "'") : true;
    V3 v{};
    if (!vec3_value(o[k], child(p, k), kAnyCoord, &v)) return false;
    if (!(length(v) > 1e-9)) return fail(child(p, k), "must not be the zero vector");
    *out = normalize(v);
    return true;
  }

  // A colour: [r, g, b] or one number for grey, each in r.
  bool colour(const json& o, const std::string& p, const char* k, V3* out, const Range& r = kColour) const {
    if (!o.contains(k)) return true;
    const json& v = o[k];
    if (v.is_number()) {
      double g = 0;
      if (!number_value(v, child(p, k), r, &g)) return false;
      *out = {g, g, g};
      return true;
    }
    if (!v.is_array() || v.size() != 3) return fail(child(p, k), "must be [r, g, b] or a single number");
    return vec3_value(v, child(p, k), r, out);
  }

  bool boolean(const json& o, const std::string& p, const char* k, bool* out) const {
    if (!o.contains(k)) return true;
    if (!o[k].is_boolean()) return fail(child(p, k), "must be true or false");
    *out = o[k].get<bool>();
    return true;
  }

  bool string(const json& o, const std::string& p, const char* k, std::string* out, bool required = false) const {
    if (!o.contains(k)) return required ? fail(p, std::string("missing key '") + k + "'") : true;
    if (!o[k].is_string()) return fail(child(p, k), "must be a string");
    *out = o[k].get<std::string>();
    return true;
  }

  // One of the given words; *out is its position in the list.
  bool choice(const json& o, const std::string& p, const char* k, std::initializer_list<const char*> words, int* out,
              bool required = false) const {
    std::string s;
    if (!o.contains(k)) return required ? fail(p, std::string("missing key '") + k + "'") : true;
    if (!string(o, p, k, &s)) return false;
    int i = 0;
    std::string list;
    for (const char* w : words) {
      if (s == w) {
        *out = i;
        return true;
      }
      list += (list.empty() ? "\"" : ", \"") + std::string(w) + "\"";
      ++i;
    }
    return fail(child(p, k), "\"" + s + "\" is not one of " + list);
  }
};

bool check_depth(const std::string& s, const std::string& file, std::string* error) {
  int depth = 0, line = 1;
  bool in_str = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') ++line;
    if (in_str) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_str = false;
    } else if (c == '"') {
      in_str = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        *error =
            file + ", line " + std::to_string(line) + ": nested deeper than " + std::to_string(kMaxDepth) + " levels";
        return false;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

bool parse_camera(const Ctx& c, const json& o, CameraD* cam) {
  const std::string p = "camera";
  if (!c.keys(o, p, {"eye", "target", "up", "fov_x_deg", "ortho_half_width", "near", "far"})) return false;
  if (!c.vec3(o, p, "eye", kAnyCoord, &cam->eye) || !c.vec3(o, p, "target", kAnyCoord, &cam->target) ||
      !c.vec3(o, p, "up", kAnyCoord, &cam->up))
    return false;
  if (o.contains("fov_x_deg") && o.contains("ortho_half_width"))
    return c.fail(child(p, "ortho_half_width"), "give either fov_x_deg (perspective) or ortho_half_width, not both");
  if (!c.number(o, p, "fov_x_deg", Range{0, 180, true, true}, &cam->fov_x_deg)) return false;
  if (o.contains("ortho_half_width")) {
    cam->orthographic = true;
    if (!c.number(o, p, "ortho_half_width", Range{0, kQ16Limit, true, true}, &cam->ortho_half_width)) return false;
  }
  if (!c.number(o, p, "near", Range{1.0 / 1024, kQ16Limit, false, true}, &cam->near) ||
      !c.number(o, p, "far", Range{1.0 / 1024, kQ16Limit, false, true}, &cam->far))
    return false;
  if (!(cam->far > cam->near))
    return c.fail(child(p, "far"), "far (" + fmt(cam->far) + ") must be greater than near (" + fmt(cam->near) + ")");
  M4 v;
  if (!m4_look_at(cam->eye, cam->target, cam->up, &v))
    return c.fail(p, "degenerate camera: eye equals target, or up is parallel to the view direction");
  return true;
}

// A light's shadow map: {"size": texels (square, 1..1024) or [width, height], "bias": scene units,
// "slope_bias": texel widths per unit of tanθ, "filter": PCF radius 0..3} (shadow.hpp).
bool parse_shadow(const Ctx& c, const json& o, const std::string& p, ShadowD* s) {
  if (!o.is_object()) return c.fail(p, "shadow must be an object");
  if (!c.keys(o, p, {"size", "bias", "slope_bias", "filter"})) return false;
  s->enabled = true;
  if (o.contains("size")) {
    const json& v = o["size"];
    if (v.is_array()) {
      if (v.size() != 2) return c.fail(child(p, "size"), "size must be a number or [width, height]");
      double w = 0, h = 0;
      if (!c.number_value(v[0], child(p, "size"), Range{1, 1024}, &w) ||
          !c.number_value(v[1], child(p, "size"), Range{1, 1024}, &h))
        return false;
      if (w != std::floor(w) || h != std::floor(h)) return c.fail(child(p, "size"), "sizes must be whole texels");
      s->width = static_cast<int>(w), s->height = static_cast<int>(h);
    } else {
      if (!c.integer(o, p, "size", 1, 1024, &s->width)) return false;
      s->height = s->width;
    }
  }
  return c.number(o, p, "bias", Range{0, 1}, &s->bias_constant) &&
         c.number(o, p, "slope_bias", Range{0, 16}, &s->bias_slope) &&
         c.integer(o, p, "filter", 0, fixshade::kMaxShadowFilter, &s->filter);
}

bool parse_light(const Ctx& c, const json& o, const std::string& p, LightD* L) {
  if (!o.is_object()) return c.fail(p, "a light must be an object");
  int type = -1;
  if (!c.choice(o, p, "type", {"directional", "point", "spot", "rectangle", "disc"}, &type, true)) return false;
  L->kind = static_cast<LightKind>(type);
  bool ok = false;
  switch (L->kind) {
    case LightKind::kDirectional:
      ok = c.keys(o, p, {"type", "space", "direction", "ambient", "diffuse", "specular", "shadow"});
      break;
    case LightKind::kPoint:
      ok = c.keys(o, p, {"type", "space", "position", "ambient", "diffuse", "specular", "kc", "kl", "kq"});
      break;
    case LightKind::kSpot:
      ok = c.keys(o, p,
                  {"type", "space", "position", "spot_direction", "cutoff_deg", "exponent", "ambient", "diffuse",
                   "specular", "kc", "kl", "kq", "shadow"});
      break;
    case LightKind::kRectangle:
      ok = c.keys(o, p,
                  {"type", "space", "position", "edge_u", "edge_v", "ambient", "diffuse", "specular",
                   "diffuse_estimate", "specular_estimate", "samples", "shadow"});
      break;
    case LightKind::kDisc:
      ok = c.keys(o, p,
                  {"type", "space", "position", "normal", "radius", "ambient", "diffuse", "specular",
                   "diffuse_estimate", "specular_estimate", "samples", "shadow"});
      break;
  }
  if (!ok) return false;
  int space = 0;
  if (!c.choice(o, p, "space", {"world", "view"}, &space)) return false;
  L->view_space = space == 1;
  if (!c.colour(o, p, "ambient", &L->ambient) || !c.colour(o, p, "diffuse", &L->diffuse) ||
      !c.colour(o, p, "specular", &L->specular))
    return false;
  if (o.contains("shadow") && !parse_shadow(c, o["shadow"], child(p, "shadow"), &L->shadow)) return false;
  if (L->kind == LightKind::kDirectional) return c.direction(o, p, "direction", &L->direction, true);
  if (!c.vec3(o, p, "position", kAnyCoord, &L->position, true)) return false;
  if (L->kind == LightKind::kRectangle || L->kind == LightKind::kDisc) {
    int dif = 0, spe = 0;
    if (!c.choice(o, p, "diffuse_estimate", {"exact", "sampled"}, &dif) ||
        !c.choice(o, p, "specular_estimate", {"representative", "sampled"}, &spe) ||
        !c.integer(o, p, "samples", 1, fixshade::kMaxAreaSamples, &L->area_samples))
      return false;
    L->area_exact = dif == 0;
    L->area_spec_sampled = spe == 1;
    if (L->kind == LightKind::kRectangle) {
      if (!c.vec3(o, p, "edge_u", kAnyCoord, &L->edge_u, true) || !c.vec3(o, p, "edge_v", kAnyCoord, &L->edge_v, true))
        return false;
      if (!(length(cross(L->edge_u, L->edge_v)) > 1e-9))
        return c.fail(child(p, "edge_v"), "edge_u and edge_v must span a rectangle (their cross product is zero)");
      return true;
    }
    if (!c.direction(o, p, "normal", &L->spot_direction, true)) return false;
    if (!o.contains("radius")) return c.fail(p, "missing key 'radius'");
    return c.number(o, p, "radius", Range{1.0 / 4096, 16384, false, true}, &L->radius);
  }
  const Range att{0, 32767};
  if (!c.number(o, p, "kc", att, &L->kc) || !c.number(o, p, "kl", att, &L->kl) || !c.number(o, p, "kq", att, &L->kq))
    return false;
  if (L->kc == 0 && L->kl == 0 && L->kq == 0) return c.fail(child(p, "kc"), "kc, kl and kq must not all be 0");
  if (L->kind == LightKind::kSpot) {
    if (!c.direction(o, p, "spot_direction", &L->spot_direction, true)) return false;
    if (!o.contains("cutoff_deg")) return c.fail(p, "missing key 'cutoff_deg'");
    if (!c.number(o, p, "cutoff_deg", Range{0, 180}, &L->spot_cutoff_deg)) return false;
    if (L->spot_cutoff_deg > 90 && L->spot_cutoff_deg != 180)
      return c.fail(child(p, "cutoff_deg"),
                    "must be in [0, 90] or exactly 180 (no cone; got " + fmt(L->spot_cutoff_deg) + ")");
    if (!c.number(o, p, "exponent", Range{0, 128}, &L->spot_exponent)) return false;
    L->spot_exponent = std::round(L->spot_exponent);
  }
  return true;
}

bool parse_material(const Ctx& c, const json& o, const std::string& p, MaterialD* m) {
  if (!c.keys(o, p, {"ambient", "diffuse", "specular", "emission", "shininess"})) return false;
  if (!c.colour(o, p, "ambient", &m->ambient) || !c.colour(o, p, "diffuse", &m->diffuse) ||
      !c.colour(o, p, "specular", &m->specular) || !c.colour(o, p, "emission", &m->emission))
    return false;
  if (!c.number(o, p, "shininess", Range{0, 2048}, &m->shininess)) return false;
  m->shininess = std::round(m->shininess);
  return true;
}

bool parse_rotation(const Ctx& c, const json& o, const std::string& p, M4* r) {
  if (!c.keys(o, p, {"axis", "deg"})) return false;
  V3 axis{};
  double deg = 0;
  if (!c.direction(o, p, "axis", &axis, true)) return false;
  if (!c.number(o, p, "deg", Range{-1e6, 1e6}, &deg, true)) return false;
  *r = m4_rotate(axis, deg);
  return true;
}

// model = T · R_k ⋯ R_1 · S: scale first, then the rotations in the order listed, then translate.
bool parse_transform(const Ctx& c, const json& o, const std::string& p, M4* model) {
  if (!c.keys(o, p, {"translate", "rotate", "scale"})) return false;
  V3 t{}, s{1, 1, 1};
  if (!c.vec3(o, p, "translate", kAnyCoord, &t)) return false;
  if (o.contains("scale")) {
    const Range r{0, kQ16Limit, true, true};
    if (o["scale"].is_number()) {
      double k = 1;
      if (!c.number(o, p, "scale", r, &k)) return false;
      s = {k, k, k};
    } else if (!c.vec3(o, p, "scale", r, &s)) {
      return false;
    }
  }
  M4 rot = m4_identity();
  if (o.contains("rotate")) {
    const json& rj = o["rotate"];
    const std::string rp = child(p, "rotate");
    if (rj.is_array()) {
      for (size_t i = 0; i < rj.size(); ++i) {
        M4 ri;
        if (!parse_rotation(c, rj[i], elem(rp, i), &ri)) return false;
        rot = ri * rot;
      }
    } else if (!parse_rotation(c, rj, rp, &rot)) {
      return false;
    }
  }
  *model = m4_translate(t) * rot * m4_scale(s);
  return true;
}

bool count_ok(const Ctx& c, const std::string& p, const char* what, PrimitiveCounts n) {
  if (n.vertices > kMaxCount || n.triangles > kMaxCount)
    return c.fail(p, std::string(what) + " would have " + std::to_string(n.vertices) + " vertices and " +
                         std::to_string(n.triangles) + " triangles (each at most 65535)");
  return true;
}

bool parse_primitive(const Ctx& c, const json& o, const std::string& p, MeshD* m) {
  int kind = -1;
  if (!c.choice(o, p, "primitive", {"sphere", "torus", "plane", "cube"}, &kind, true)) return false;
  const Range len{0, kQ16Limit, true, true};
  switch (kind) {
    case 0: {
      if (!c.keys(o, p, {"name", "primitive", "material", "transform", "radius", "slices", "stacks"})) return false;
      double r = 1;
      int sl = 32, st = 16;
      if (!c.number(o, p, "radius", len, &r) || !c.integer(o, p, "slices", 3, 4096, &sl) ||
          !c.integer(o, p, "stacks", 2, 4096, &st) || !count_ok(c, p, "this sphere", sphere_counts(sl, st)))
        return false;
      *m = make_sphere(r, sl, st);
      return true;
    }
    case 1: {
      if (!c.keys(o, p,
                  {"name", "primitive", "material", "transform", "major_radius", "minor_radius", "segments", "sides"}))
        return false;
      double R = 1, r = 0.25;
      int seg = 32, sides = 16;
      if (!c.number(o, p, "major_radius", len, &R) || !c.number(o, p, "minor_radius", len, &r) ||
          !c.integer(o, p, "segments", 3, 4096, &seg) || !c.integer(o, p, "sides", 3, 4096, &sides) ||
          !count_ok(c, p, "this torus", torus_counts(seg, sides)))
        return false;
      if (!(r < R)) return c.fail(child(p, "minor_radius"), "must be less than major_radius");
      *m = make_torus(R, r, seg, sides);
      return true;
    }
    case 2:
    case 3: {
      if (!c.keys(o, p, {"name", "primitive", "material", "transform", "size", "subdivisions"})) return false;
      double size = 2;
      int n = 1;
      if (!c.number(o, p, "size", len, &size) || !c.integer(o, p, "subdivisions", 1, 4096, &n)) return false;
      if (kind == 2) {
        if (!count_ok(c, p, "this plane", plane_counts(n))) return false;
        *m = make_plane(size, n);
      } else {
        if (!count_ok(c, p, "this cube", cube_counts(n))) return false;
        *m = make_cube(size, n);
      }
      return true;
    }
    default:
      return false;
  }
}

bool parse_mesh(const Ctx& c, const json& o, const std::string& p, const fs::path& dir, std::vector<MeshD>* out) {
  if (!o.is_object()) return c.fail(p, "a mesh must be an object");
  const bool is_obj = o.contains("obj"), is_prim = o.contains("primitive");
  if (is_obj == is_prim) return c.fail(p, "a mesh needs exactly one of 'obj' and 'primitive'");
  std::vector<MeshD> made;
  if (is_obj) {
    if (!c.keys(o, p, {"name", "obj", "material", "transform"})) return false;
    std::string rel;
    if (!c.string(o, p, "obj", &rel)) return false;
    if (rel.empty()) return c.fail(child(p, "obj"), "empty path");
    std::string e;
    if (!load_obj((dir / rel).string(), &made, &e)) return c.fail(child(p, "obj"), e);
  } else {
    MeshD m;
    if (!parse_primitive(c, o, p, &m)) return false;
    made.push_back(std::move(m));
  }
  std::string name;
  if (!c.string(o, p, "name", &name)) return false;
  M4 model = m4_identity();
  if (o.contains("transform") && !parse_transform(c, o["transform"], child(p, "transform"), &model)) return false;
  for (MeshD& m : made) {
    if (o.contains("material") && !parse_material(c, o["material"], child(p, "material"), &m.material)) return false;
    m.model = model;
    if (!name.empty()) m.name = made.size() == 1 ? name : name + "/" + m.name;
    out->push_back(std::move(m));
  }
  return true;
}

bool inside_q16(V3 v) {
  return std::fabs(v.x) < kQ16Limit && std::fabs(v.y) < kQ16Limit && std::fabs(v.z) < kQ16Limit;
}
std::string v3s(V3 v) {
  return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ")";
}

// Every coordinate the library will hold in Q16.16: model, world and eye space.
bool check_ranges(const Ctx& c, const SceneD& s, const std::vector<size_t>& mesh_src) {
  M4 view;
  m4_look_at(s.camera.eye, s.camera.target, s.camera.up, &view);
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    const MeshD& m = s.meshes[i];
    const std::string p = elem("meshes", mesh_src[i]);
    for (const auto& row : m.model)
      for (double e : row)
        if (!(std::fabs(e) < kQ16Limit)) return c.fail(child(p, "transform"), "a matrix entry is outside Q16.16");
    for (size_t v = 0; v < m.positions.size(); ++v) {
      const V3 w = transform_point(m.model, m.positions[v]);
      const V3 e = transform_point(view, w);
      const char* sp = !inside_q16(m.positions[v]) ? "model"
                       : !inside_q16(w)            ? "world"
                       : !inside_q16(e)            ? "eye"
                                                   : nullptr;
      if (sp != nullptr)
        return c.fail(p, "mesh '" + m.name + "' vertex " + std::to_string(v) + " at world " + v3s(w) +
                             " is outside the Q16.16 range in " + sp + " space (|coordinate| must be < 32768)");
    }
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const LightD& L = s.lights[i];
    if (L.kind == LightKind::kDirectional || L.view_space) continue;
    if (!inside_q16(transform_point(view, L.position)))
      return c.fail(child(elem("lights", i), "position"), "outside the Q16.16 range in eye space");
  }
  return true;
}

bool load_impl(const std::string& text, const std::string& path, SceneD* out, std::string* error) {
  Ctx c;
  c.file = path;
  c.error = error;
  if (text.empty()) {
    *error = path + ", line 1: file is empty";
    return false;
  }
  if (!check_depth(text, path, error)) return false;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    size_t line = 1;
    const size_t end = std::min(text.size(), e.byte > 0 ? e.byte - 1 : 0);
    for (size_t i = 0; i < end; ++i) line += text[i] == '\n';
    std::string what = e.what();
    const size_t cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    *error = path + ", line " + std::to_string(line) + ": JSON " + what;
    return false;
  } catch (const json::exception& e) {
    // Thrown while parsing without a position, e.g. out_of_range.406 "number overflow
    // parsing '1e999'": find the quoted token in the text for the line.
    std::string what = e.what();
    const size_t cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    std::string where;
    const size_t q0 = what.find('\''), q1 = q0 == std::string::npos ? q0 : what.find('\'', q0 + 1);
    if (q1 != std::string::npos && q1 > q0 + 1) {
      const size_t at = text.find(what.substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string::npos)
        where = ", line " + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    }
    *error = path + where + ": JSON " + what;
    return false;
  }
  std::string dup;
  if (!c.lines.build(text, &dup)) {
    *error = path + ", line " + std::to_string(c.lines.dup_line_) + ": " + dup + ": key given twice";
    return false;
  }
  if (!root.is_object()) return c.fail("", "the scene must be a JSON object { ... }");
  if (!c.keys(root, "",
              {"name", "size", "camera", "ambient", "background", "shading", "specular", "viewer", "cull", "dither",
               "lights", "meshes"}))
    return false;
  SceneD s;
  s.source_path = path;
  s.name = fs::path(path).stem().string();
  if (!c.string(root, "", "name", &s.name)) return false;
  if (root.contains("size")) {
    const json& z = root["size"];
    if (!z.is_array() || z.size() != 2) return c.fail("size", "must be [width, height]");
    int wh[2];
    for (size_t i = 0; i < 2; ++i) {
      double d = 0;
      if (!c.number_value(z[i], elem("size", i), Range{1, 4096}, &d)) return false;
      if (d != std::floor(d)) return c.fail(elem("size", i), "must be an integer");
      wh[i] = static_cast<int>(d);
    }
    s.width = wh[0];
    s.height = wh[1];
  }
  if (!root.contains("camera")) return c.fail("", "missing key 'camera'");
  if (!parse_camera(c, root["camera"], &s.camera)) return false;
  if (!c.colour(root, "", "ambient", &s.global_ambient)) return false;
  V3 bg{};
  if (!c.colour(root, "", "background", &bg, Range{0, 1})) return false;
  s.clear_color = rgb565_of(bg.x, bg.y, bg.z);
  int shading = 1, spec = 0, viewer = 0, cull = 0;
  if (!c.choice(root, "", "shading", {"flat", "gouraud", "phong"}, &shading) ||
      !c.choice(root, "", "specular", {"blinn", "phong"}, &spec) ||
      !c.choice(root, "", "viewer", {"infinite", "local"}, &viewer) ||
      !c.choice(root, "", "cull", {"back", "none"}, &cull) || !c.boolean(root, "", "dither", &s.dither))
    return false;
  s.shading = static_cast<Shading>(shading);
  s.blinn = spec == 0;
  s.local_viewer = viewer == 1;
  s.cull_back = cull == 0;

  if (root.contains("lights")) {
    const json& ls = root["lights"];
    if (!ls.is_array()) return c.fail("lights", "must be an array of lights");
    if (ls.size() > 8) return c.fail("lights", std::to_string(ls.size()) + " lights, at most 8");
    for (size_t i = 0; i < ls.size(); ++i) {
      LightD L;
      if (!parse_light(c, ls[i], elem("lights", i), &L)) return false;
      s.lights.push_back(L);
    }
    const auto special = std::count_if(s.lights.begin(), s.lights.end(), [](const LightD& l) {
      return l.shadow.enabled || l.kind == LightKind::kRectangle || l.kind == LightKind::kDisc;
    });
    if (special > fixshade::kMaxAreaLights)
      return c.fail("lights", std::to_string(special) + " area or shadowed lights, at most " +
                                  std::to_string(fixshade::kMaxAreaLights));
  }
  if (!root.contains("meshes")) return c.fail("", "missing key 'meshes'");
  const json& ms = root["meshes"];
  if (!ms.is_array() || ms.empty()) return c.fail("meshes", "must be a non-empty array of meshes");
  if (ms.size() > kMaxMeshes) return c.fail("meshes", "more than 1024 meshes");
  const fs::path dir = fs::path(path).parent_path();
  std::vector<size_t> src;
  for (size_t i = 0; i < ms.size(); ++i) {
    const size_t before = s.meshes.size();
    if (!parse_mesh(c, ms[i], elem("meshes", i), dir, &s.meshes)) return false;
    src.resize(s.meshes.size(), i);
    (void)before;
  }
  if (!check_ranges(c, s, src)) return false;
  *out = std::move(s);
  return true;
}

}  // namespace

uint16_t rgb565_of(double r, double g, double b) {
  auto q = [](double v, int max) {
    const double c = v < 0 ? 0 : v > 1 ? 1 : v;
    return static_cast<uint16_t>(std::lround(c * max));
  };
  return static_cast<uint16_t>((q(r, 31) << 11) | (q(g, 63) << 5) | q(b, 31));
}

bool load_scene_text(const std::string& text, const std::string& path, SceneD* out, std::string* error) {
  bool ok = false;
  try {
    ok = load_impl(text, path, out, error);
  } catch (const std::exception& e) {
    *error = path + ": internal error while loading: " + e.what();
  }
  // Messages quote input; keep control bytes and broken UTF-8 out of the terminal.
  if (!ok)
    for (char& ch : *error)
      if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f) ch = '?';
  return ok;
}

bool load_scene(const std::string& path, SceneD* out, std::string* error) {
  std::string text;
  if (!read_text_file(path, kMaxSceneBytes, &text, error)) return false;
  return load_scene_text(text, path, out, error);
}

}  // namespace fixshade::host
