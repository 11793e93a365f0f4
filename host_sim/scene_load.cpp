// SPDX-License-Identifier: MIT
// host_sim/scene_load.cpp — see scene_load.hpp and docs/scene-format.md.
#include "scene_load.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <map>
#include <memory>
#include <new>
#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/shadow.hpp"
#include "host_math.hpp"
#include "obj_load.hpp"
#include "primitives.hpp"
#include "text.hpp"
#include "texture_host.hpp"

namespace fixshade::host {

namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxSceneBytes = size_t{4} << 20;
constexpr size_t kMaxDepth = 64;
constexpr size_t kMaxKeys = 64;        // no scene object has more than 16 keys
constexpr double kQ16Limit = 32768.0;  // |v| < 2^15 for Q16.16
constexpr double kColourMax = 256.0;
constexpr size_t kMaxDraws = 1024;
constexpr uint64_t kMaxCount = 65535;

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// A key as a path component: bounded, so paths and messages stay short.
std::string shown(const std::string& k) {
  return k.size() <= 48 ? k : k.substr(0, 48) + "...";
}
std::string child(const std::string& p, const std::string& k) {
  return p.empty() ? shown(k) : p + "." + shown(k);
}
std::string elem(const std::string& p, size_t i) {
  return p + "[" + std::to_string(i) + "]";
}

// ---- The document, with the line of every value -----------------------------------------

// A JSON value as the loader keeps it: its own small tree rather than nlohmann's DOM, whose
// destructor allocates (it flattens containers onto a heap stack) and so cannot be run safely
// once memory has run out. 24 bytes per number, bool or null; strings and containers add one
// block for their contents. Destruction never allocates; depth is at most 64.
class Value {
 public:
  enum class Kind : uint8_t { kNull, kBool, kNumber, kString, kArray, kObject };

  Value() = default;
  Value(Kind k, size_t line) : kind_(k), line_(static_cast<uint32_t>(line)) {
    if (k == Kind::kString || k == Kind::kArray || k == Kind::kObject) more_ = std::make_unique<More>();
  }
  static Value number(double v, size_t line) {
    Value r(Kind::kNumber, line);
    r.number_ = v;
    return r;
  }
  static Value boolean(bool b, size_t line) {
    Value r(Kind::kBool, line);
    r.number_ = b ? 1 : 0;
    return r;
  }
  static Value string(std::string s, size_t line) {
    Value r(Kind::kString, line);
    r.more_->text = std::move(s);
    return r;
  }

  bool is_object() const { return kind_ == Kind::kObject; }
  bool is_array() const { return kind_ == Kind::kArray; }
  bool is_string() const { return kind_ == Kind::kString; }
  bool is_number() const { return kind_ == Kind::kNumber; }
  bool is_boolean() const { return kind_ == Kind::kBool; }
  double number() const { return number_; }
  bool boolean() const { return number_ != 0; }
  const std::string& text() const { return more_->text; }
  // Arrays and objects: the elements or member values, in file order.
  size_t size() const { return more_ ? more_->items.size() : 0; }
  bool empty() const { return size() == 0; }
  const Value& operator[](size_t i) const { return more_->items[i]; }
  const std::string& key(size_t i) const { return more_->keys[i]; }  // objects
  const Value* find(std::string_view k) const {
    if (!is_object()) return nullptr;
    for (size_t i = 0; i < more_->keys.size(); ++i)
      if (more_->keys[i] == k) return &more_->items[i];
    return nullptr;
  }
  bool contains(std::string_view k) const { return find(k) != nullptr; }
  const Value& operator[](std::string_view k) const { return *find(k); }  // precondition: contains(k)
  // The line of the value; for an object member, the line of its key.
  size_t line() const { return line_; }

 private:
  friend class Builder;
  struct More {
    std::string text;               // strings
    std::vector<Value> items;       // arrays, objects
    std::vector<std::string> keys;  // objects: keys[i] names items[i]
  };
  Kind kind_ = Kind::kNull;
  uint32_t line_ = 0;
  double number_ = 0;
  std::unique_ptr<More> more_;
};

// A character iterator that publishes how far the parser has read.
class CountingIter {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  CountingIter() = default;
  CountingIter(const char* base, const char* p, size_t* reached) : base_(base), p_(p), reached_(reached) {}
  reference operator*() const { return *p_; }
  CountingIter& operator++() {
    ++p_;
    *reached_ = static_cast<size_t>(p_ - base_);
    return *this;
  }
  CountingIter operator++(int) {
    CountingIter t = *this;
    ++*this;
    return t;
  }
  bool operator==(const CountingIter& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIter& o) const { return p_ != o.p_; }

 private:
  const char* base_ = nullptr;
  const char* p_ = nullptr;
  size_t* reached_ = nullptr;
};

// nlohmann's SAX interface into a Value tree, each value with its line (where it starts; for
// scalars the line of its closing quote or last digit, the same line), and refusing what
// nlohmann would accept silently: a key given twice (compared decoded, so "shad\u0069ng" is
// "shading"), nesting deeper than 64, more than 64 keys in one object.
class Builder {
 public:
  using json = nlohmann::json;
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  Builder(std::string_view text, const size_t* reached, Value* root, const std::string& file, std::string* error)
      : text_(text), lines_(text), reached_(reached), root_(root), file_(file), error_(error) {}

  bool null() { return put(Value(Value::Kind::kNull, line())); }
  bool boolean(bool b) { return put(Value::boolean(b, line())); }
  bool number_integer(number_integer_t v) { return put(Value::number(static_cast<double>(v), line())); }
  bool number_unsigned(number_unsigned_t v) { return put(Value::number(static_cast<double>(v), line())); }
  bool number_float(number_float_t v, const string_t&) { return put(Value::number(v, line())); }
  bool string(string_t& s) { return put(Value::string(std::move(s), line())); }
  bool binary(binary_t&) { return fail(line(), "", "binary values are not JSON text"); }
  bool start_object(std::size_t) { return open(Value::Kind::kObject); }
  bool start_array(std::size_t) { return open(Value::Kind::kArray); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& k) {
    Frame& f = frames_.back();
    const size_t ln = line();
    if (f.node->contains(k)) return fail(ln, child(f.path, k), "key given twice");
    if (f.node->more_->keys.size() >= kMaxKeys) return fail(ln, f.path, "more than 64 keys in one object");
    f.key_line = ln;
    f.key = std::move(k);
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const json::exception& ex) {
    // nlohmann's text without its "[json.exception.…] parse error at line L, column C: "
    // (its lines count \n only), and the token it quotes bounded.
    std::string what = ex.what();
    if (const size_t cut = what.find("] "); cut != std::string::npos) what = what.substr(cut + 2);
    if (what.compare(0, 15, "parse error at ") == 0)
      if (const size_t colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    const std::string mark = "last read: '";
    if (const size_t a = what.find(mark), b = what.rfind('\''); a != std::string::npos && b > a + mark.size()) {
      const size_t s = a + mark.size();
      what = what.substr(0, a) + "last read: " + quote(what.substr(s, b - s)) + what.substr(b + 1);
    }
    const size_t at = *reached_ > 0 ? *reached_ - 1 : 0;
    if (at < text_.size() && text_[at] == '\0') what += " (a NUL byte: JSON text cannot contain one)";
    return fail(line(), "", "JSON " + what);
  }

 private:
  struct Frame {
    Value* node;
    std::string path;
    std::string key;  // objects: the key whose value comes next
    size_t key_line = 0;
  };

  size_t line() {
    const size_t r = *reached_;
    return lines_.line_of(r > 0 ? r - 1 : 0);
  }
  bool fail(size_t ln, const std::string& path, const std::string& what) {
    *error_ = file_ + ", line " + std::to_string(ln) + ": " + (path.empty() ? "" : path + ": ") + what;
    return false;
  }
  // Places v (a value just read) and returns where it now is; *path (if given) names it.
  Value* place(Value&& v, std::string* path) {
    if (frames_.empty()) {
      *root_ = std::move(v);
      if (path != nullptr) path->clear();
      return root_;
    }
    Frame& f = frames_.back();
    Value::More& m = *f.node->more_;
    if (f.node->is_object()) {
      v.line_ = static_cast<uint32_t>(f.key_line);  // a member is found at its key
      if (path != nullptr) *path = child(f.path, f.key);
      m.keys.push_back(std::move(f.key));
    } else if (path != nullptr) {
      *path = elem(f.path, m.items.size());
    }
    m.items.push_back(std::move(v));
    return &m.items.back();
  }
  bool put(Value&& v) { return place(std::move(v), nullptr) != nullptr; }
  bool open(Value::Kind k) {
    if (frames_.size() >= kMaxDepth) return fail(line(), "", "nested deeper than 64 levels");
    std::string path;
    Value* at = place(Value(k, line()), &path);
    frames_.push_back({at, std::move(path), {}, 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string_view text_;
  LineCursor lines_;
  const size_t* reached_;
  Value* root_;
  const std::string& file_;
  std::string* error_;
  std::vector<Frame> frames_;
};

// Parses text into *root; false with *error ("<file>, line N: ...") on anything that is not
// one JSON document.
bool parse_document(std::string_view text, const std::string& file, Value* root, std::string* error) {
  size_t reached = 0;
  const CountingIter first(text.data(), text.data(), &reached), last(text.data(), text.data() + text.size(), &reached);
  Builder b(text, &reached, root, file, error);
  if (!nlohmann::json::sax_parse(first, last, &b)) return false;
  // nlohmann ends the input at a NUL byte; whatever follows is not JSON either.
  if (reached < text.size() || (reached > 0 && text[reached - 1] == '\0')) {
    *error = file + ", line " + std::to_string(line_at(text, reached > 0 ? reached - 1 : 0)) +
             ": a NUL byte after the JSON document (JSON text cannot contain one)";
    return false;
  }
  return true;
}

// ---- Checking the document ---------------------------------------------------------------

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
  std::string* error = nullptr;

  // An error at node (its key's line for an object member), path naming it in the message.
  bool fail(const Value& node, const std::string& path, const std::string& msg) const {
    const size_t ln = node.line();
    *error = file + (ln > 0 ? ", line " + std::to_string(ln) : std::string()) + ": " +
             (path.empty() ? std::string() : path + ": ") + msg;
    return false;
  }

  // o must be an object whose keys are all in allowed (or "comment": a string or an array
  // of strings).
  bool keys(const Value& o, const std::string& p, std::initializer_list<const char*> allowed) const {
    if (!o.is_object()) return fail(o, p, "must be an object");
    for (size_t i = 0; i < o.size(); ++i) {
      const std::string& k = o.key(i);
      bool known = k == "comment";
      for (const char* a : allowed) known = known || k == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        return fail(o[i], child(p, k), "unknown key " + quote(k) + " (allowed here: " + list + ", comment)");
      }
      if (k == "comment") {
        const Value& c = o[i];
        bool ok = c.is_string() || c.is_array();
        for (size_t e = 0; c.is_array() && e < c.size(); ++e) ok = ok && c[e].is_string();
        if (!ok) return fail(c, child(p, k), "a comment must be a string or an array of strings");
      }
    }
    return true;
  }

  bool number_value(const Value& v, const std::string& p, const Range& r, double* out) const {
    if (!v.is_number()) return fail(v, p, "must be a number");
    const double d = v.number();
    if (!std::isfinite(d)) return fail(v, p, "must be finite");
    if (!r.has(d)) return fail(v, p, "must be in " + r.text() + " (got " + fmt(d) + ")");
    *out = d;
    return true;
  }

  // Optional number (required = true: it must be there).
  bool number(const Value& o, const std::string& p, const char* k, const Range& r, double* out,
              bool required = false) const {
    if (!o.contains(k)) return required ? fail(o, p, std::string("missing key '") + k + "'") : true;
    return number_value(o[k], child(p, k), r, out);
  }

  bool integer(const Value& o, const std::string& p, const char* k, int lo, int hi, int* out) const {
    if (!o.contains(k)) return true;
    double d = 0;
    if (!number_value(o[k], child(p, k), Range{double(lo), double(hi)}, &d)) return false;
    if (d != std::floor(d)) return fail(o[k], child(p, k), "must be an integer (got " + fmt(d) + ")");
    *out = static_cast<int>(d);
    return true;
  }

  bool vec3_value(const Value& v, const std::string& p, const Range& r, V3* out) const {
    if (!v.is_array() || v.size() != 3) return fail(v, p, "must be an array of three numbers [x, y, z]");
    double c[3];
    for (size_t i = 0; i < 3; ++i)
      if (!number_value(v[i], elem(p, i), r, &c[i])) return false;
    *out = {c[0], c[1], c[2]};
    return true;
  }

  bool vec3(const Value& o, const std::string& p, const char* k, const Range& r, V3* out, bool required = false) const {
    if (!o.contains(k)) return required ? fail(o, p, std::string("missing key '") + k + "'") : true;
    return vec3_value(o[k], child(p, k), r, out);
  }

  // A direction: non-zero, normalised.
  bool direction(const Value& o, const std::string& p, const char* k, V3* out, bool required) const {
    if (!o.contains(k)) return required ? fail(o, p, std::string("missing key '") + k + "'") : true;
    V3 v{};
    if (!vec3_value(o[k], child(p, k), kAnyCoord, &v)) return false;
    if (!(length(v) > 1e-9)) return fail(o[k], child(p, k), "must not be the zero vector");
    *out = normalize(v);
    return true;
  }

  // A colour: [r, g, b] or one number for grey, each in r.
  bool colour(const Value& o, const std::string& p, const char* k, V3* out, const Range& r = kColour) const {
    if (!o.contains(k)) return true;
    const Value& v = o[k];
    if (v.is_number()) {
      double g = 0;
      if (!number_value(v, child(p, k), r, &g)) return false;
      *out = {g, g, g};
      return true;
    }
    if (!v.is_array() || v.size() != 3) return fail(v, child(p, k), "must be [r, g, b] or a single number");
    return vec3_value(v, child(p, k), r, out);
  }

  bool boolean(const Value& o, const std::string& p, const char* k, bool* out) const {
    if (!o.contains(k)) return true;
    if (!o[k].is_boolean()) return fail(o[k], child(p, k), "must be true or false");
    *out = o[k].boolean();
    return true;
  }

  bool string(const Value& o, const std::string& p, const char* k, std::string* out, bool required = false) const {
    if (!o.contains(k)) return required ? fail(o, p, std::string("missing key '") + k + "'") : true;
    if (!o[k].is_string()) return fail(o[k], child(p, k), "must be a string");
    *out = o[k].text();
    return true;
  }

  // One of the given words; *out is its position in the list.
  bool choice(const Value& o, const std::string& p, const char* k, std::initializer_list<const char*> words, int* out,
              bool required = false) const {
    std::string s;
    if (!o.contains(k)) return required ? fail(o, p, std::string("missing key '") + k + "'") : true;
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
    return fail(o[k], child(p, k), quote(s) + " is not one of " + list);
  }
};

bool parse_camera(const Ctx& c, const Value& o, CameraD* cam) {
  const std::string p = "camera";
  if (!c.keys(o, p, {"eye", "target", "up", "fov_x_deg", "ortho_half_width", "near", "far"})) return false;
  if (!c.vec3(o, p, "eye", kAnyCoord, &cam->eye) || !c.vec3(o, p, "target", kAnyCoord, &cam->target) ||
      !c.vec3(o, p, "up", kAnyCoord, &cam->up))
    return false;
  if (o.contains("fov_x_deg") && o.contains("ortho_half_width"))
    return c.fail(o["ortho_half_width"], child(p, "ortho_half_width"),
                  "give either fov_x_deg (perspective) or ortho_half_width, not both");
  if (!c.number(o, p, "fov_x_deg", Range{0, 180, true, true}, &cam->fov_x_deg)) return false;
  if (o.contains("ortho_half_width")) {
    cam->orthographic = true;
    if (!c.number(o, p, "ortho_half_width", Range{0, kQ16Limit, true, true}, &cam->ortho_half_width)) return false;
  }
  if (!c.number(o, p, "near", Range{1.0 / 1024, kQ16Limit, false, true}, &cam->near) ||
      !c.number(o, p, "far", Range{1.0 / 1024, kQ16Limit, false, true}, &cam->far))
    return false;
  if (!(cam->far > cam->near))
    return c.fail(o.contains("far") ? o["far"] : o, child(p, "far"),
                  "far (" + fmt(cam->far) + ") must be greater than near (" + fmt(cam->near) + ")");
  M4 v;
  if (!m4_look_at(cam->eye, cam->target, cam->up, &v))
    return c.fail(o, p, "degenerate camera: eye equals target, or up is parallel to the view direction");
  return true;
}

// A light's shadow map: {"size": texels (square, 1..1024) or [width, height], "bias": scene units,
// "slope_bias": texel widths per unit of tanθ, "filter": PCF radius 0..3} (shadow.hpp).
bool parse_shadow(const Ctx& c, const Value& o, const std::string& p, ShadowD* s) {
  if (!o.is_object()) return c.fail(o, p, "shadow must be an object");
  if (!c.keys(o, p, {"size", "bias", "slope_bias", "filter"})) return false;
  s->enabled = true;
  if (o.contains("size")) {
    const Value& v = o["size"];
    if (v.is_array()) {
      if (v.size() != 2) return c.fail(v, child(p, "size"), "size must be a number or [width, height]");
      double w = 0, h = 0;
      if (!c.number_value(v[0], child(p, "size"), Range{1, 1024}, &w) ||
          !c.number_value(v[1], child(p, "size"), Range{1, 1024}, &h))
        return false;
      if (w != std::floor(w) || h != std::floor(h)) return c.fail(v, child(p, "size"), "sizes must be whole texels");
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

bool parse_light(const Ctx& c, const Value& o, const std::string& p, LightD* L) {
  if (!o.is_object()) return c.fail(o, p, "a light must be an object");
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
        return c.fail(o["edge_v"], child(p, "edge_v"),
                      "edge_u and edge_v must span a rectangle (their cross product is zero)");
      return true;
    }
    if (!c.direction(o, p, "normal", &L->spot_direction, true)) return false;
    if (!o.contains("radius")) return c.fail(o, p, "missing key 'radius'");
    return c.number(o, p, "radius", Range{1.0 / 4096, 16384, false, true}, &L->radius);
  }
  const Range att{0, 32767};
  if (!c.number(o, p, "kc", att, &L->kc) || !c.number(o, p, "kl", att, &L->kl) || !c.number(o, p, "kq", att, &L->kq))
    return false;
  if (L->kc == 0 && L->kl == 0 && L->kq == 0)
    return c.fail(o.contains("kc") ? o["kc"] : o, child(p, "kc"), "kc, kl and kq must not all be 0");
  if (L->kind == LightKind::kSpot) {
    if (!c.direction(o, p, "spot_direction", &L->spot_direction, true)) return false;
    if (!o.contains("cutoff_deg")) return c.fail(o, p, "missing key 'cutoff_deg'");
    if (!c.number(o, p, "cutoff_deg", Range{0, 180}, &L->spot_cutoff_deg)) return false;
    if (L->spot_cutoff_deg > 90 && L->spot_cutoff_deg != 180)
      return c.fail(o["cutoff_deg"], child(p, "cutoff_deg"),
                    "must be in [0, 90] or exactly 180 (no cone; got " + fmt(L->spot_cutoff_deg) + ")");
    if (!c.number(o, p, "exponent", Range{0, 128}, &L->spot_exponent)) return false;
    L->spot_exponent = std::round(L->spot_exponent);
  }
  return true;
}

bool parse_material(const Ctx& c, const Value& o, const std::string& p, MaterialD* m) {
  if (!c.keys(o, p, {"ambient", "diffuse", "specular", "emission", "shininess"})) return false;
  if (!c.colour(o, p, "ambient", &m->ambient) || !c.colour(o, p, "diffuse", &m->diffuse) ||
      !c.colour(o, p, "specular", &m->specular) || !c.colour(o, p, "emission", &m->emission))
    return false;
  if (!c.number(o, p, "shininess", Range{0, 2048}, &m->shininess)) return false;
  m->shininess = std::round(m->shininess);
  return true;
}

bool parse_rotation(const Ctx& c, const Value& o, const std::string& p, M4* r) {
  if (!c.keys(o, p, {"axis", "deg"})) return false;
  V3 axis{};
  double deg = 0;
  if (!c.direction(o, p, "axis", &axis, true)) return false;
  if (!c.number(o, p, "deg", Range{-1e6, 1e6}, &deg, true)) return false;
  *r = m4_rotate(axis, deg);
  return true;
}

// model = T · R_k ⋯ R_1 · S: scale first, then the rotations in the order listed, then translate.
bool parse_transform(const Ctx& c, const Value& o, const std::string& p, M4* model) {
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
    const Value& rj = o["rotate"];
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

bool count_ok(const Ctx& c, const Value& o, const std::string& p, const char* what, PrimitiveCounts n) {
  if (n.vertices > kMaxCount || n.triangles > kMaxCount)
    return c.fail(o, p,
                  std::string(what) + " would have " + std::to_string(n.vertices) + " vertices and " +
                      std::to_string(n.triangles) + " triangles (each at most 65535)");
  return true;
}

bool parse_primitive(const Ctx& c, const Value& o, const std::string& p, bool textured, MeshD* m) {
  int kind = -1;
  if (!c.choice(o, p, "primitive", {"sphere", "torus", "plane", "cube"}, &kind, true)) return false;
  const Range len{0, kQ16Limit, true, true};
  switch (kind) {
    case 0: {
      if (!c.keys(o, p, {"name", "primitive", "material", "transform", "texture", "radius", "slices", "stacks"}))
        return false;
      double r = 1;
      int sl = 32, st = 16;
      if (!c.number(o, p, "radius", len, &r) || !c.integer(o, p, "slices", 3, 4096, &sl) ||
          !c.integer(o, p, "stacks", 2, 4096, &st) ||
          !count_ok(c, o, p, "this sphere", sphere_counts(sl, st, textured)))
        return false;
      *m = make_sphere(r, sl, st, textured);
      return true;
    }
    case 1: {
      if (!c.keys(o, p,
                  {"name", "primitive", "material", "transform", "texture", "major_radius", "minor_radius", "segments",
                   "sides"}))
        return false;
      double R = 1, r = 0.25;
      int seg = 32, sides = 16;
      if (!c.number(o, p, "major_radius", len, &R) || !c.number(o, p, "minor_radius", len, &r) ||
          !c.integer(o, p, "segments", 3, 4096, &seg) || !c.integer(o, p, "sides", 3, 4096, &sides) ||
          !count_ok(c, o, p, "this torus", torus_counts(seg, sides, textured)))
        return false;
      if (!(r < R))
        return c.fail(o.contains("minor_radius") ? o["minor_radius"] : o, child(p, "minor_radius"),
                      "must be less than major_radius");
      *m = make_torus(R, r, seg, sides, textured);
      return true;
    }
    case 2:
    case 3: {
      if (!c.keys(o, p, {"name", "primitive", "material", "transform", "texture", "size", "subdivisions"}))
        return false;
      double size = 2;
      int n = 1;
      if (!c.number(o, p, "size", len, &size) || !c.integer(o, p, "subdivisions", 1, 4096, &n)) return false;
      if (kind == 2) {
        if (!count_ok(c, o, p, "this plane", plane_counts(n))) return false;
        *m = make_plane(size, n);
      } else {
        if (!count_ok(c, o, p, "this cube", cube_counts(n))) return false;
        *m = make_cube(size, n);
      }
      return true;
    }
    default:
      return false;
  }
}

// A mesh entry's "texture" object (docs/scene-format.md): the image (a file, or a procedural
// checker; an OBJ material's map_Kd when neither is given), the library's texture options, and
// the repeat factors that scale the mesh's texture coordinates.
struct TextureSpec {
  std::string file;  // resolved path, or empty
  bool checker = false;
  int checker_size = 64, checker_squares = 8;
  V3 checker_colors[2] = {{1, 1, 1}, {0, 0, 0}};
  TextureOptions options;
  fixshade::TextureFunction function = fixshade::TextureFunction::kModulate;
  double repeat[2] = {1, 1};
};

bool parse_texture(const Ctx& c, const Value& o, const std::string& p, const fs::path& dir, TextureSpec* t) {
  if (!c.keys(o, p, {"file", "checker", "format", "filter", "wrap", "mipmap", "function", "repeat"})) return false;
  if (o.contains("file") && o.contains("checker"))
    return c.fail(o, p, "a texture has one of 'file' and 'checker', not both");
  std::string rel;
  if (!c.string(o, p, "file", &rel)) return false;
  if (o.contains("file")) {
    if (rel.empty()) return c.fail(o["file"], child(p, "file"), "empty path");
    t->file = (dir / rel).lexically_normal().string();
  }
  if (o.contains("checker")) {
    const Value& k = o["checker"];
    const std::string kp = child(p, "checker");
    if (!c.keys(k, kp, {"size", "squares", "colors"})) return false;
    t->checker = true;
    if (!c.integer(k, kp, "size", 1, fixshade::kMaxTextureDim, &t->checker_size) ||
        !c.integer(k, kp, "squares", 1, fixshade::kMaxTextureDim, &t->checker_squares))
      return false;
    if (t->checker_squares > t->checker_size)
      return c.fail(k.contains("squares") ? k["squares"] : k, child(kp, "squares"), "must be at most size");
    if (k.contains("colors")) {
      const Value& cs = k["colors"];
      if (!cs.is_array() || cs.size() != 2)
        return c.fail(cs, child(kp, "colors"), "must be two colours [[r, g, b], [r, g, b]]");
      for (size_t i = 0; i < 2; ++i)
        if (!c.vec3_value(cs[i], elem(child(kp, "colors"), i), Range{0, 1}, &t->checker_colors[i])) return false;
    }
  }
  int v = 0;
  if (o.contains("format")) {
    if (!c.choice(o, p, "format", {"rgb565", "indexed8", "grey4"}, &v)) return false;
    t->options.format = static_cast<fixshade::TexelFormat>(v);
  }
  if (o.contains("filter")) {
    if (!c.choice(o, p, "filter", {"nearest", "bilinear"}, &v)) return false;
    t->options.filter = static_cast<fixshade::TextureFilter>(v);
  }
  if (o.contains("function")) {
    if (!c.choice(o, p, "function", {"modulate", "replace"}, &v)) return false;
    t->function = static_cast<fixshade::TextureFunction>(v);
  }
  if (!c.boolean(o, p, "mipmap", &t->options.mipmap)) return false;
  if (o.contains("wrap")) {
    const Value& w = o["wrap"];
    const std::string wp = child(p, "wrap");
    const auto word = [&](const Value& x, const std::string& xp, fixshade::Wrap* out) {
      if (!x.is_string() || (x.text() != "repeat" && x.text() != "clamp"))
        return c.fail(x, xp, "must be \"repeat\" or \"clamp\"");
      *out = x.text() == "repeat" ? fixshade::Wrap::kRepeat : fixshade::Wrap::kClamp;
      return true;
    };
    if (w.is_array()) {
      if (w.size() != 2) return c.fail(w, wp, "must be one word or [s, t], two words");
      if (!word(w[0], elem(wp, 0), &t->options.wrap_s) || !word(w[1], elem(wp, 1), &t->options.wrap_t)) return false;
    } else {
      if (!word(w, wp, &t->options.wrap_s)) return false;
      t->options.wrap_t = t->options.wrap_s;
    }
  }
  if (o.contains("repeat")) {
    const Value& r = o["repeat"];
    const std::string rp = child(p, "repeat");
    const Range rr{-4096, 4096};
    if (r.is_number()) {
      if (!c.number_value(r, rp, rr, &t->repeat[0])) return false;
      t->repeat[1] = t->repeat[0];
    } else if (!r.is_array() || r.size() != 2) {
      return c.fail(r, rp, "must be a number or [s, t]");
    } else if (!c.number_value(r[0], elem(rp, 0), rr, &t->repeat[0]) ||
               !c.number_value(r[1], elem(rp, 1), rr, &t->repeat[1])) {
      return false;
    }
  }
  return true;
}

// The textures of a scene, each made once: by its source and options.
using TextureCache = std::map<std::string, int>;

// Makes (or reuses) the texture of spec (file: spec.file, else map_Kd) into s->textures and
// points m at it. Errors are located at node.
bool attach_texture(const Ctx& c, const Value& node, const std::string& p, const TextureSpec& spec,
                    const std::string& map_kd, TextureCache* cache, std::vector<TextureD>* textures, MeshD* m) {
  const std::string file = spec.file.empty() ? map_kd : spec.file;
  if (file.empty() && !spec.checker)
    return c.fail(node, p, "a texture needs 'file' or 'checker' (or an OBJ material with map_Kd)");
  if (m->texcoords.size() != m->positions.size())
    return c.fail(node, p,
                  "mesh " + quote(m->name) + " has no texture coordinates (an OBJ needs vt on every face vertex)");
  const TextureOptions& o = spec.options;
  const auto col = [](V3 v) { return fmt(v.x) + "," + fmt(v.y) + "," + fmt(v.z) + ";"; };
  std::string key = spec.checker
                        ? "checker " + std::to_string(spec.checker_size) + " " + std::to_string(spec.checker_squares) +
                              " " + col(spec.checker_colors[0]) + col(spec.checker_colors[1])
                        : "file " + file;
  key += " " + std::to_string(static_cast<int>(o.format)) + std::to_string(static_cast<int>(o.filter)) +
         std::to_string(static_cast<int>(o.wrap_s)) + std::to_string(static_cast<int>(o.wrap_t)) +
         std::to_string(o.mipmap ? 1 : 0);
  auto it = cache->find(key);
  if (it == cache->end()) {
    TextureD t;
    std::string e;
    bool ok = false;
    if (spec.checker) {
      const auto c8 = [](V3 v, uint8_t* out) {
        out[0] = static_cast<uint8_t>(std::lround(v.x * 255)), out[1] = static_cast<uint8_t>(std::lround(v.y * 255)),
        out[2] = static_cast<uint8_t>(std::lround(v.z * 255));
      };
      uint8_t a[3], b[3];
      c8(spec.checker_colors[0], a);
      c8(spec.checker_colors[1], b);
      ok = checker_texture(spec.checker_size, spec.checker_squares, a, b, o, &t, &e);
    } else {
      ok = load_texture_file(file, o, &t, &e);
    }
    if (!ok) return c.fail(node, p, e);
    textures->push_back(std::move(t));
    it = cache->emplace(key, static_cast<int>(textures->size()) - 1).first;
  }
  m->texture = it->second;
  m->texture_function = spec.function;
  for (auto& st : m->texcoords) st[0] *= spec.repeat[0], st[1] *= spec.repeat[1];
  for (const auto& st : m->texcoords)
    if (!(std::fabs(st[0]) < kQ16Limit && std::fabs(st[1]) < kQ16Limit))
      return c.fail(node, p, "a texture coordinate times 'repeat' is not representable in Q16.16 (|s|, |t| < 32768)");
  return true;
}

// OBJ files already loaded for this scene, by path: a file named by many entries is read once.
using ObjCache = std::map<std::string, std::vector<MeshD>>;

bool parse_mesh(const Ctx& c, const Value& o, const std::string& p, const fs::path& dir, ObjCache* cache,
                TextureCache* tex_cache, std::vector<TextureD>* textures, std::vector<MeshD>* out) {
  if (!o.is_object()) return c.fail(o, p, "a mesh must be an object");
  const bool is_obj = o.contains("obj"), is_prim = o.contains("primitive");
  if (is_obj == is_prim) return c.fail(o, p, "a mesh needs exactly one of 'obj' and 'primitive'");
  TextureSpec spec;
  const bool has_texture = o.contains("texture");
  if (has_texture && !parse_texture(c, o["texture"], child(p, "texture"), dir, &spec)) return false;
  std::vector<MeshD> made;
  if (is_obj) {
    if (!c.keys(o, p, {"name", "obj", "material", "transform", "texture"})) return false;
    std::string rel;
    if (!c.string(o, p, "obj", &rel)) return false;
    if (rel.empty()) return c.fail(o["obj"], child(p, "obj"), "empty path");
    const std::string path = (dir / rel).lexically_normal().string();
    auto it = cache->find(path);
    if (it == cache->end()) {
      std::vector<MeshD> loaded;
      std::string e;
      if (!load_obj(path, &loaded, &e)) return c.fail(o["obj"], child(p, "obj"), e);
      it = cache->emplace(path, std::move(loaded)).first;
    }
    made = it->second;
  } else {
    MeshD m;
    if (!parse_primitive(c, o, p, has_texture, &m)) return false;
    made.push_back(std::move(m));
  }
  std::string name;
  if (!c.string(o, p, "name", &name)) return false;
  M4 model = m4_identity();
  if (o.contains("transform") && !parse_transform(c, o["transform"], child(p, "transform"), &model)) return false;
  for (MeshD& m : made) {
    if (o.contains("material") && !parse_material(c, o["material"], child(p, "material"), &m.material)) return false;
    // A texture: the entry's, or an OBJ material's map_Kd with the entry's options (or defaults).
    if (has_texture || !m.texture_file.empty()) {
      const Value& node = has_texture ? o["texture"] : o["obj"];
      if (!attach_texture(c, node, child(p, has_texture ? "texture" : "obj"), spec, m.texture_file, tex_cache, textures,
                          &m))
        return false;
    } else {
      m.texcoords.clear();  // untextured: primitives' coordinates are not needed
    }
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

// Where each loaded mesh and light came from, for messages about them: the JSON nodes, or
// none (a scene framed from an OBJ file).
struct Sources {
  const Value* root = nullptr;
  std::vector<size_t> mesh_entry;  // per SceneD mesh: its index in "meshes"
};

// The JSON node and path of `key` inside part (the key's node when the file has it, else the
// part's), for an error found after parsing.
std::pair<const Value*, std::string> node_of(const Sources& src, const SceneField& f) {
  const Value& root = *src.root;
  const Value* at = &root;
  std::string path;
  switch (f.part) {
    case SceneField::Part::kScene:
      break;
    case SceneField::Part::kCamera:
      path = "camera";
      if (root.contains("camera")) at = &root["camera"];
      break;
    case SceneField::Part::kLight:
      path = elem("lights", f.index);
      if (root.contains("lights") && root["lights"].is_array() && f.index < root["lights"].size())
        at = &root["lights"][f.index];
      break;
    case SceneField::Part::kMesh: {
      const size_t entry = f.index < src.mesh_entry.size() ? src.mesh_entry[f.index] : 0;
      path = elem("meshes", entry);
      if (root.contains("meshes") && root["meshes"].is_array() && entry < root["meshes"].size())
        at = &root["meshes"][entry];
      break;
    }
  }
  if (!f.key.empty()) {
    path = path.empty() ? f.key : path + "." + f.key;
    if (at->is_object() && at->contains(f.key)) at = &(*at)[f.key];
  }
  return {at, path};
}

bool fail_at(const Ctx& c, const Sources& src, const SceneField& f, const std::string& what) {
  if (src.root == nullptr) {
    *c.error = c.file + ": " + what;
    return false;
  }
  const auto [node, path] = node_of(src, f);
  return c.fail(*node, path, what);
}

// Every coordinate the library will hold in Q16.16: model, world and eye space.
bool check_ranges(const Ctx& c, const SceneD& s, const Sources& src) {
  M4 view;
  m4_look_at(s.camera.eye, s.camera.target, s.camera.up, &view);
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    const MeshD& m = s.meshes[i];
    for (const auto& row : m.model)
      for (double e : row)
        if (!(std::fabs(e) < kQ16Limit))
          return fail_at(c, src, {SceneField::Part::kMesh, i, "transform", ""}, "a matrix entry is outside Q16.16");
    for (size_t v = 0; v < m.positions.size(); ++v) {
      const V3 w = transform_point(m.model, m.positions[v]);
      const V3 e = transform_point(view, w);
      const char* sp = !inside_q16(m.positions[v]) ? "model"
                       : !inside_q16(w)            ? "world"
                       : !inside_q16(e)            ? "eye"
                                                   : nullptr;
      if (sp != nullptr)
        return fail_at(c, src, {SceneField::Part::kMesh, i, "", ""},
                       "mesh " + quote(m.name) + " vertex " + std::to_string(v) + " at world " + v3s(w) +
                           " is outside the Q16.16 range in " + sp + " space (|coordinate| must be < 32768)");
    }
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const LightD& L = s.lights[i];
    if (L.kind == LightKind::kDirectional || L.view_space) continue;
    if (!inside_q16(transform_point(view, L.position)))
      return fail_at(c, src, {SceneField::Part::kLight, i, "position", ""}, "outside the Q16.16 range in eye space");
  }
  return true;
}

// The scene as the library will get it: every value make_fixed_scene (and with it the
// library) refuses is an error here, at its key.
bool check_quantised(const Ctx& c, const SceneD& s, const Sources& src) {
  FixedScene f;
  SceneField where;
  std::string e;
  if (make_fixed_scene(s, &f, &e, &where)) return true;
  return fail_at(c, src, where, where.what);
}

bool load_impl(std::string_view text, const std::string& path, const WorkBudget& budget, SceneD* out,
               std::string* error) {
  if (text.empty()) {
    *error = path + ", line 1: file is empty";
    return false;
  }
  Value root;
  if (!parse_document(text, path, &root, error)) return false;
  Ctx c;
  c.file = path;
  c.error = error;
  if (!root.is_object()) return c.fail(root, "", "the scene must be a JSON object { ... }");
  if (!c.keys(root, "",
              {"name", "size", "camera", "ambient", "background", "shading", "specular", "viewer", "cull", "dither",
               "lights", "meshes"}))
    return false;
  SceneD s;
  s.source_path = path;
  s.name = fs::path(path).stem().string();
  if (!c.string(root, "", "name", &s.name)) return false;
  if (root.contains("size")) {
    const Value& z = root["size"];
    if (!z.is_array() || z.size() != 2) return c.fail(z, "size", "must be [width, height]");
    int wh[2];
    for (size_t i = 0; i < 2; ++i) {
      double d = 0;
      if (!c.number_value(z[i], elem("size", i), Range{1, 4096}, &d)) return false;
      if (d != std::floor(d)) return c.fail(z[i], elem("size", i), "must be an integer");
      wh[i] = static_cast<int>(d);
    }
    s.width = wh[0];
    s.height = wh[1];
  }
  if (!root.contains("camera")) return c.fail(root, "", "missing key 'camera'");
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
    const Value& ls = root["lights"];
    if (!ls.is_array()) return c.fail(ls, "lights", "must be an array of lights");
    if (ls.size() > 8) return c.fail(ls, "lights", std::to_string(ls.size()) + " lights, at most 8");
    for (size_t i = 0; i < ls.size(); ++i) {
      LightD L;
      if (!parse_light(c, ls[i], elem("lights", i), &L)) return false;
      s.lights.push_back(L);
    }
    const auto special = std::count_if(s.lights.begin(), s.lights.end(), [](const LightD& l) {
      return l.shadow.enabled || l.kind == LightKind::kRectangle || l.kind == LightKind::kDisc;
    });
    if (special > fixshade::kMaxAreaLights)
      return c.fail(
          ls, "lights",
          std::to_string(special) + " area or shadowed lights, at most " + std::to_string(fixshade::kMaxAreaLights));
  }
  if (!root.contains("meshes")) return c.fail(root, "", "missing key 'meshes'");
  const Value& ms = root["meshes"];
  if (!ms.is_array() || ms.empty()) return c.fail(ms, "meshes", "must be a non-empty array of meshes");
  const fs::path dir = fs::path(path).parent_path();
  Sources src;
  src.root = &root;
  ObjCache cache;
  TextureCache tex_cache;
  uint64_t triangles = 0;
  for (size_t i = 0; i < ms.size(); ++i) {
    const size_t before = s.meshes.size();
    if (!parse_mesh(c, ms[i], elem("meshes", i), dir, &cache, &tex_cache, &s.textures, &s.meshes)) return false;
    src.mesh_entry.resize(s.meshes.size(), i);
    if (s.meshes.size() > kMaxDraws)
      return c.fail(ms[i], elem("meshes", i),
                    "this entry brings the scene to " + std::to_string(s.meshes.size()) +
                        " draws, at most 1024 draws (one per primitive and per material of an OBJ)");
    for (size_t k = before; k < s.meshes.size(); ++k) triangles += s.meshes[k].indices.size() / 3;
    if (triangles > budget.triangles)
      return c.fail(ms[i], elem("meshes", i),
                    "the meshes so far have " + std::to_string(triangles) + " triangles, over the work budget of " +
                        std::to_string(budget.triangles) + " triangles (fixshade_sim --max-triangles raises it)");
  }
  if (!check_ranges(c, s, src) || !check_quantised(c, s, src)) return false;
  *out = std::move(s);
  return true;
}

// Pixels of a width × height frame that the screen box of clip-space points covers.
uint64_t box_pixels(const double (*clip)[4], int n, int width, int height) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int i = 0; i < n; ++i) {
    if (!(clip[i][3] > 1e-9)) return static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
    const double x = (clip[i][0] / clip[i][3] + 1) * 0.5 * width, y = (1 - clip[i][1] / clip[i][3]) * 0.5 * height;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  const double cx0 = std::max(0.0, std::floor(x0)), cx1 = std::min(double(width), std::ceil(x1));
  const double cy0 = std::max(0.0, std::floor(y0)), cy1 = std::min(double(height), std::ceil(y1));
  if (!(cx1 > cx0) || !(cy1 > cy0)) return 0;
  return static_cast<uint64_t>(cx1 - cx0) * static_cast<uint64_t>(cy1 - cy0);
}

}  // namespace

bool check_work(const SceneD& s, const WorkBudget& budget, WorkEstimate* estimate, std::string* error) {
  WorkEstimate w;
  w.draws = s.meshes.size();
  for (const MeshD& m : s.meshes) w.triangles += m.indices.size() / 3;
  w.pixel_draws = static_cast<uint64_t>(s.width) * static_cast<uint64_t>(s.height) * w.draws;
  auto over = [&](const char* what, uint64_t got, const char* unit, uint64_t limit, const char* option) {
    if (estimate != nullptr) *estimate = w;
    *error = s.source_path + ": the run would " + what + " " + std::to_string(got) + " " + unit +
             ", over the work budget of " + std::to_string(limit) + " (raise it with " + option + " N)";
    return false;
  };
  if (w.triangles > budget.triangles)
    return over("draw", w.triangles, "triangles", budget.triangles, "--max-triangles");
  if (w.pixel_draws > budget.pixel_draws)
    return over("pass over the frame once per draw, width x height x draws =", w.pixel_draws, "pixels",
                budget.pixel_draws, "--max-pixel-draws");
  M4 view;
  if (m4_look_at(s.camera.eye, s.camera.target, s.camera.up, &view)) {
    const CameraD& cam = s.camera;
    const M4 proj = cam.orthographic ? m4_orthographic(cam.ortho_half_width, cam.ortho_half_width * s.height / s.width,
                                                       cam.near, cam.far)
                                     : m4_perspective(cam.fov_x_deg, s.width, s.height, cam.near, cam.far);
    std::vector<std::array<double, 4>> clip;
    for (const MeshD& m : s.meshes) {
      const M4 mvp = proj * view * m.model;
      clip.resize(m.positions.size());
      for (size_t v = 0; v < m.positions.size(); ++v) transform_point4(mvp, m.positions[v], clip[v].data());
      for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const double tri[3][4] = {
            {clip[m.indices[t]][0], clip[m.indices[t]][1], clip[m.indices[t]][2], clip[m.indices[t]][3]},
            {clip[m.indices[t + 1]][0], clip[m.indices[t + 1]][1], clip[m.indices[t + 1]][2],
             clip[m.indices[t + 1]][3]},
            {clip[m.indices[t + 2]][0], clip[m.indices[t + 2]][1], clip[m.indices[t + 2]][2],
             clip[m.indices[t + 2]][3]}};
        w.fragments += box_pixels(tri, 3, s.width, s.height);
      }
    }
  }
  if (estimate != nullptr) *estimate = w;
  if (w.fragments > budget.fragments)
    return over("rasterise up to", w.fragments, "fragments (pixels of its triangles' screen bounding boxes)",
                budget.fragments, "--max-fragments");
  return true;
}

uint16_t rgb565_of(double r, double g, double b) {
  auto q = [](double v, int max) {
    const double c = v < 0 ? 0 : v > 1 ? 1 : v;
    return static_cast<uint16_t>(std::lround(c * max));
  };
  return static_cast<uint16_t>((q(r, 31) << 11) | (q(g, 63) << 5) | q(b, 31));
}

bool load_scene_text(const std::string& text, const std::string& path, SceneD* out, std::string* error,
                     const WorkBudget& budget) {
  return guarded(path, error, [&] { return load_impl(text, path, budget, out, error); });
}

bool load_scene(const std::string& path, SceneD* out, std::string* error, const WorkBudget& budget) {
  return guarded(path, error, [&] {
    std::string text;
    if (!read_text_file(path, kMaxSceneBytes, &text, error)) return false;
    return load_impl(text, path, budget, out, error);
  });
}

bool load_obj_scene(const std::string& path, SceneD* out, std::string* error, const WorkBudget& budget) {
  return guarded(path, error, [&] {
    SceneD s;
    s.source_path = path;
    s.name = fs::path(path).stem().string();
    if (!load_obj(path, &s.meshes, error)) return false;
    uint64_t triangles = 0;
    V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const MeshD& m : s.meshes) {
      triangles += m.indices.size() / 3;
      for (const V3& p : m.positions) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
      }
    }
    if (s.meshes.size() > kMaxDraws) {
      *error = path + ": " + std::to_string(s.meshes.size()) + " materials in use, at most 1024 draws";
      return false;
    }
    if (triangles > budget.triangles) {
      *error = path + ": " + std::to_string(triangles) + " triangles, over the work budget of " +
               std::to_string(budget.triangles) + " triangles (fixshade_sim --max-triangles raises it)";
      return false;
    }
    // Framing: the bounding box's centre to the origin, its half diagonal r scaled by a power
    // of two (exact in Q16.16) into (0.5, 1].
    const V3 centre = 0.5 * (lo + hi);
    const double r = 0.5 * length(hi - lo);
    if (!(r > 0)) {
      *error = path + ": every vertex is at the same point: nothing to frame";
      return false;
    }
    double k = 1;
    while (r * k > 1) k /= 2;
    while (r * k <= 0.5 && k < 16384) k *= 2;
    if (r * k <= 0.5) {
      *error = path + ": the mesh is too small to frame (bounding radius " + fmt(r) + ", below 2^-15)";
      return false;
    }
    const M4 model = m4_translate(-k * centre) * m4_scale({k, k, k});
    for (MeshD& m : s.meshes) m.model = model;
    const double rho = r * k;
    // A 60° horizontal field of view; the sphere of radius rho fits the narrower of the two
    // half angles with 5 % to spare.
    s.camera.fov_x_deg = 60;
    const double half_x = 30 * kPi / 180;
    const double half_y = std::atan(std::tan(half_x) * s.height / s.width);
    const double d = 1.05 * rho / std::sin(std::min(half_x, half_y));
    s.camera.eye = {0, 0, d};
    s.camera.target = {0, 0, 0};
    s.camera.up = {0, 1, 0};
    s.camera.near = d - 1.25 * rho;
    s.camera.far = d + 1.25 * rho;
    LightD headlight;  // directional, in eye space, from the camera: towards +z
    headlight.kind = LightKind::kDirectional;
    headlight.view_space = true;
    headlight.direction = {0, 0, 1};
    s.lights.push_back(headlight);
    Ctx c;
    c.file = path;
    c.error = error;
    Sources none;
    if (!check_ranges(c, s, none) || !check_quantised(c, s, none)) {
      *error = path + ": cannot frame it: " + error->substr(std::min(error->size(), path.size() + 2));
      return false;
    }
    *out = std::move(s);
    return true;
  });
}

}  // namespace fixshade::host
