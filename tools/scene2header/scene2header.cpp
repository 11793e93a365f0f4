// SPDX-License-Identifier: MIT
// tools/scene2header — a host_sim scene (JSON) or a plain OBJ file into a C++ header of
// const data that a firmware build keeps in flash: per mesh the Q16.16 positions, Q2.14
// normals (estimated by the host loader where the OBJ had none), uint16 indices and the
// Material; the eye-space lights, global ambient, the camera's view and projection
// matrices (raw Q16.16 entries, exactly what fixshade::look_at/perspective/orthographic
// computed on the host), frame size, shading mode, options and clear colour, and one
// fixshade::DrawCall per mesh. Every value is the one host_sim's make_fixed_scene gives
// the library, so a firmware render of the header equals the host library's frame of the
// scene bit for bit. --frame also writes that host frame (render_fixed), for the check.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "obj_load.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

namespace {

using namespace fixshade::host;
namespace fsys = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitInput = 2;
constexpr int kExitOutput = 3;

const char* kHelp = R"(usage: scene2header [options] INPUT [OUTPUT.hpp]

Converts INPUT into a C++17 header of constexpr data for fixshade firmware (it lands in
.rodata, i.e. flash). INPUT is either
  a scene file (*.json, docs/scene-format.md), loaded and quantised exactly as
      fixshade_sim does (host_sim load_scene + make_fixed_scene), or
  a Wavefront OBJ file (*.obj, with its MTL if it names one): normals estimated where the
      file has none, one mesh per material; a default scene around it (see below).

The header defines, in namespace NAME (--namespace):
  kName, kWidth, kHeight, kClearColor (RGB565), kShading (the scene's fixshade::ShadingMode),
  kGlobalAmbient, kLights[kLightCount] (eye space), kCamera (view and projection as raw
  Q16.16 entries), per mesh i kPositions<i>[] (Vec3q via fixshade::raw3),
  kNormals<i>[] (Vec3u via fixshade::raw3u), kIndices<i>[] (uint16, 3 per triangle),
  kMesh<i> (with its Material), kDraws[kDrawCount] (one fixshade::DrawCall per mesh, in
  scene order, with the scene's lighting options, culling, depth test and dither),
  kMaxVertices (the largest mesh: the PreparedVertex scratch a renderer needs) and
  kTriangles (the sum). Render it: clear colour to kClearColor and depth to
  fixshade::kDepthClear, then fixshade::draw() every kDraws[i] in order.

Options:
  --namespace NAME   namespace of the data (default: scene_<INPUT's stem>, made an identifier)
  --shading MODE     flat, gouraud or phong: override the scene's shading mode
  --frame FILE       also render the scene with the library on the host (host_sim
                     render_fixed) and write the frame to FILE: kWidth x kHeight RGB565,
                     little-endian, rows top to bottom (what the firmware writes); the
                     scene as the header carries it: a light's shadow map is not carried,
                     so the frame is rendered with every light unshadowed
  --size WxH         OBJ input: frame size (default 320x240)
  -h, --help         this text

OBJ input, the default scene: the mesh's bounding box centred in view, seen from +z
(eye on the box's centre line, far enough that the box's bounding sphere fills 90% of the
narrower field of view, up +y), 60 deg horizontal field of view, near/far around the box; one directional light from the upper left
(-1, 1, 1) in view space (diffuse and specular 1), global ambient 0.2; Gouraud,
Blinn-Phong, infinite viewer, back faces culled, black background. Materials from the MTL
(or host_sim's default material).

Either OUTPUT or --frame must be given. Exit status: 0 ok, 1 usage, 2 input rejected
(the loader's message names the file and line), 3 output not writable.
)";

std::string identifier(const std::string& s) {
  std::string r;
  for (char c : s) r += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (r.empty() || std::isdigit(static_cast<unsigned char>(r[0]))) r = "_" + r;
  return r;
}

bool ends_with(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  std::string t = s.substr(s.size() - tail.size());
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return t == tail;
}

// A scene around a bare OBJ (documented in kHelp).
bool obj_scene(const std::string& path, int width, int height, SceneD* out, std::string* error) {
  SceneD s;
  s.name = fsys::path(path).stem().string();
  s.source_path = path;
  s.width = width;
  s.height = height;
  if (!load_obj(path, &s.meshes, error)) return false;
  if (s.meshes.empty()) {
    *error = path + ": no faces";
    return false;
  }
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (MeshD& m : s.meshes) {
    m.model = M4{};
    for (size_t i = 0; i < 4; ++i) m.model[i][i] = 1;
    for (const V3& p : m.positions) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const V3 c{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
  const double dx = hi.x - lo.x, dy = hi.y - lo.y, dz = hi.z - lo.z;
  double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(diag > 0)) diag = 1;
  // The bounding sphere (radius diag/2) fits the narrower field of view with 10% to spare.
  const double half_fov =
      std::atan(std::tan(30.0 * 3.14159265358979323846 / 180.0) * std::min(1.0, static_cast<double>(height) / width));
  const double dist = 1.1 * (diag / 2) / std::sin(half_fov);
  s.camera.eye = {c.x, c.y, c.z + dist};
  s.camera.target = c;
  s.camera.up = {0, 1, 0};
  s.camera.fov_x_deg = 60;
  s.camera.near = std::max(dist - diag, dist / 100);
  s.camera.far = dist + diag;
  s.global_ambient = {0.2, 0.2, 0.2};
  LightD l;
  l.kind = LightKind::kDirectional;
  l.view_space = true;
  const double k = 1 / std::sqrt(3.0);
  l.direction = {-k, k, k};
  l.diffuse = {1, 1, 1};
  l.specular = {1, 1, 1};
  s.lights.push_back(l);
  *out = std::move(s);
  return true;
}

const char* mode_name(fixshade::ShadingMode m) {
  switch (m) {
    case fixshade::ShadingMode::kFlat:
      return "kFlat";
    case fixshade::ShadingMode::kGouraud:
      return "kGouraud";
    case fixshade::ShadingMode::kPhong:
      return "kPhong";
  }
  return "kGouraud";
}

std::string q(fixshade::Q16_16 v) {
  return "q(" + std::to_string(v.raw()) + ")";
}
std::string u(fixshade::Q2_14 v) {
  return "u(" + std::to_string(v.raw()) + ")";
}
std::string rgb(const fixshade::Rgb& c) {
  return "{" + q(c.r) + ", " + q(c.g) + ", " + q(c.b) + "}";
}
std::string v3q(const fixshade::Vec3q& v) {
  return "fixshade::raw3(" + std::to_string(v.x.raw()) + ", " + std::to_string(v.y.raw()) + ", " +
         std::to_string(v.z.raw()) + ")";
}
std::string v3u(const fixshade::Vec3u& v) {
  return "fixshade::raw3u(" + std::to_string(v.x.raw()) + ", " + std::to_string(v.y.raw()) + ", " +
         std::to_string(v.z.raw()) + ")";
}
std::string mat4(const fixshade::Mat4& m, const std::string& indent) {
  std::string s = "{{";
  for (int r = 0; r < 4; ++r) {
    s += r ? ",\n" + indent + "  {" : "{";
    for (int c = 0; c < 4; ++c) s += (c ? ", " : "") + q(m.m[r][c]);
    s += "}";
  }
  return s + "}}";
}
std::string cstring(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    r += c;
  }
  return r + "\"";
}
std::string comment_safe(std::string s) {
  for (size_t p; (p = s.find("*/")) != std::string::npos;) s.replace(p, 2, "* /");
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

// The draw's texture stage as statements (nothing for an untextured draw).
std::string texture_stage(const FixedScene& f, const fixshade::DrawCall& d) {
  if (d.texture.texture == nullptr) return "";
  size_t t = 0;
  while (t < f.textures.size() && &f.textures[t].texture != d.texture.texture) ++t;
  return "      d.texture.texture = &kTexture" + std::to_string(t) + ";\n" +
         "      d.texture.function = fixshade::TextureFunction::" +
         (d.texture.function == fixshade::TextureFunction::kModulate ? "kModulate" : "kReplace") + ";\n";
}

std::string header(const FixedScene& f, const SceneD& scene, const std::string& ns, const std::string& input,
                   fixshade::ShadingMode shading) {
  std::ostringstream o;
  size_t triangles = 0, max_vertices = 0;
  for (const FixedMesh& m : f.meshes) {
    triangles += m.mesh.triangle_count;
    max_vertices = std::max<size_t>(max_vertices, m.mesh.vertex_count);
  }
  o << "// Generated by tools/scene2header from " << comment_safe(fsys::path(input).filename().string())
    << "; do not edit.\n"
    << "// Scene '" << comment_safe(scene.name) << "': " << f.width << "x" << f.height << ", " << f.meshes.size()
    << " mesh(es), " << triangles << " triangles, " << f.lights.size() << " light(s), shading " << mode_name(shading)
    << ".\n"
    << "// Values are host_sim's make_fixed_scene quantisation (raw Q16.16 / Q2.14); all constexpr, so a\n"
    << "// firmware build keeps them in flash (.rodata). Render: clear colour to kClearColor and depth\n"
    << "// to fixshade::kDepthClear, then fixshade::draw() each kDraws[i] in order.\n"
    << "#pragma once\n\n#include <cstdint>\n\n"
    << "#include \"fixshade/camera.hpp\"\n#include \"fixshade/light.hpp\"\n#include \"fixshade/mesh.hpp\"\n"
    << "#include \"fixshade/render.hpp\"\n\n"
    << "namespace " << ns << " {\n\n"
    << "namespace detail {\n"
    << "constexpr fixshade::Q16_16 q(int32_t raw) { return fixshade::Q16_16::from_raw(raw); }\n"
    << "constexpr fixshade::Q2_14 u(int16_t raw) { return fixshade::Q2_14::from_raw(raw); }\n"
    << "}  // namespace detail\n"
    << "using detail::q;\nusing detail::u;\n\n"
    << "inline constexpr char kName[] = " << cstring(scene.name) << ";\n"
    << "inline constexpr int32_t kWidth = " << f.width << ";\n"
    << "inline constexpr int32_t kHeight = " << f.height << ";\n"
    << "inline constexpr uint16_t kClearColor = " << f.clear_color << ";  // RGB565\n"
    << "inline constexpr fixshade::ShadingMode kShading = fixshade::ShadingMode::" << mode_name(shading) << ";\n"
    << "inline constexpr uint32_t kDrawCount = " << f.draws.size() << ";\n"
    << "inline constexpr uint32_t kMaxVertices = " << max_vertices << ";\n"
    << "inline constexpr uint32_t kTriangles = " << triangles << ";\n\n"
    << "inline constexpr fixshade::Rgb kGlobalAmbient = " << rgb(f.global_ambient) << ";\n"
    << "inline constexpr uint8_t kLightCount = " << f.lights.size() << ";\n";
  if (!f.lights.empty()) {
    const auto is_area = [](const fixshade::Light& l) {
      return l.type == fixshade::LightType::kRectangle || l.type == fixshade::LightType::kDisc;
    };
    const auto area_count = std::count_if(f.lights.begin(), f.lights.end(), is_area);
    if (area_count > 0)
      o << "// RAM: each area light's state, which prepare() fills (fixshade::AreaLightState).\n"
        << "inline fixshade::AreaLightState kAreaStates[" << area_count << "];\n";
    int next_state = 0;
    o << "// Eye space.\ninline constexpr fixshade::Light kLights[] = {\n";
    for (const fixshade::Light& l : f.lights) {
      const char* type = l.type == fixshade::LightType::kDirectional ? "kDirectional"
                         : l.type == fixshade::LightType::kPoint     ? "kPoint"
                         : l.type == fixshade::LightType::kSpot      ? "kSpot"
                         : l.type == fixshade::LightType::kRectangle ? "kRectangle"
                                                                     : "kDisc";
      if (l.shadow != nullptr)
        o << "    // This light has a shadow map in the scene file: a header carries no map (render one at run\n"
          << "    // time, shadow.hpp, and set l.shadow), so here it is unshadowed.\n";
      o << "    [] {\n"
        << "      fixshade::Light l{};\n"
        << "      l.type = fixshade::LightType::" << type << ";\n"
        << "      l.position = " << v3q(l.position) << ";\n"
        << "      l.direction = " << v3u(l.direction) << ";\n"
        << "      l.spot_direction = " << v3u(l.spot_direction) << ";\n"
        << "      l.ambient = " << rgb(l.ambient) << ";\n"
        << "      l.diffuse = " << rgb(l.diffuse) << ";\n"
        << "      l.specular = " << rgb(l.specular) << ";\n"
        << "      l.kc = " << q(l.kc) << ";\n"
        << "      l.kl = " << q(l.kl) << ";\n"
        << "      l.kq = " << q(l.kq) << ";\n"
        << "      l.cos_cutoff = " << u(l.cos_cutoff) << ";\n"
        << "      l.spot_exponent = " << int{l.spot_exponent} << ";\n"
        << "      l.edge_u = " << v3q(l.edge_u) << ";\n"
        << "      l.edge_v = " << v3q(l.edge_v) << ";\n"
        << "      l.radius = " << q(l.radius) << ";\n"
        << "      l.area_diffuse = fixshade::AreaDiffuse::"
        << (l.area_diffuse == fixshade::AreaDiffuse::kExact ? "kExact" : "kSampled") << ";\n"
        << "      l.area_specular = fixshade::AreaSpecular::"
        << (l.area_specular == fixshade::AreaSpecular::kSampled ? "kSampled" : "kRepresentative") << ";\n"
        << "      l.area_samples = " << int{l.area_samples} << ";\n"
        << (is_area(l) ? "      l.area_state = &kAreaStates[" + std::to_string(next_state++) + "];\n" : std::string())
        << "      return l;\n"
        << "    }(),\n";
    }
    o << "};\n";
  }
  o << "\ninline constexpr fixshade::Camera kCamera = [] {\n"
    << "  fixshade::Camera c{};\n"
    << "  c.view = " << mat4(f.camera.view, "          ") << ";\n"
    << "  c.projection = " << mat4(f.camera.projection, "                ") << ";\n"
    << "  c.orthographic = " << (f.camera.orthographic ? "true" : "false") << ";\n"
    << "  return c;\n"
    << "}();\n";

  // Textures: every level's texels and the palette as const arrays (flash).
  for (size_t t = 0; t < f.snapped.textures.size(); ++t) {
    const TextureD& td = f.snapped.textures[t];
    o << "\n// Texture " << t << ": " << comment_safe(td.source) << ", " << td.levels.size() << " level(s).\n";
    for (size_t k = 0; k < td.levels.size(); ++k) {
      const TextureD::Level& lv = td.levels[k];
      const bool words = td.format == fixshade::TexelFormat::kRgb565;
      o << "inline constexpr " << (words ? "uint16_t" : "uint8_t") << " kTexels" << t << "_" << k << "[] = {";
      const size_t n = words ? lv.rgb565.size() : lv.bytes.size();
      for (size_t e = 0; e < n; ++e)
        o << (e % 16 == 0 ? "\n    " : " ") << (words ? unsigned{lv.rgb565[e]} : unsigned{lv.bytes[e]}) << ",";
      o << "\n};\n";
    }
    if (!td.palette.empty()) {
      o << "inline constexpr uint16_t kPalette" << t << "[] = {";
      for (size_t e = 0; e < td.palette.size(); ++e) o << (e % 16 == 0 ? "\n    " : " ") << td.palette[e] << ",";
      o << "\n};\n";
    }
    o << "inline constexpr fixshade::TextureLevel kTextureLevels" << t << "[] = {\n";
    for (size_t k = 0; k < td.levels.size(); ++k)
      o << "    {kTexels" << t << "_" << k << ", " << td.levels[k].width << ", " << td.levels[k].height << "},\n";
    o << "};\n";
    static const char* kFormat[] = {"kRgb565", "kIndexed8", "kGrey4"};
    o << "inline constexpr fixshade::Texture kTexture" << t << " = [] {\n"
      << "  fixshade::Texture x{};\n"
      << "  x.format = fixshade::TexelFormat::" << kFormat[static_cast<int>(td.format)] << ";\n"
      << "  x.levels = kTextureLevels" << t << ";\n"
      << "  x.level_count = " << td.levels.size() << ";\n"
      << "  x.palette = " << (td.palette.empty() ? std::string("nullptr") : "kPalette" + std::to_string(t)) << ";\n"
      << "  x.wrap_s = fixshade::Wrap::" << (td.wrap_s == fixshade::Wrap::kRepeat ? "kRepeat" : "kClamp") << ";\n"
      << "  x.wrap_t = fixshade::Wrap::" << (td.wrap_t == fixshade::Wrap::kRepeat ? "kRepeat" : "kClamp") << ";\n"
      << "  x.filter = fixshade::TextureFilter::"
      << (td.filter == fixshade::TextureFilter::kBilinear ? "kBilinear" : "kNearest") << ";\n"
      << "  return x;\n"
      << "}();\n";
  }

  for (size_t i = 0; i < f.meshes.size(); ++i) {
    const FixedMesh& m = f.meshes[i];
    const fixshade::Material& mt = m.mesh.material;
    o << "\n// Mesh " << i << ": '" << comment_safe(m.name) << "', " << m.mesh.vertex_count << " vertices, "
      << m.mesh.triangle_count << " triangles" << (scene.meshes[i].normals_estimated ? ", normals estimated" : "")
      << ".\n";
    o << "inline constexpr fixshade::Vec3q kPositions" << i << "[] = {\n";
    for (const auto& p : m.positions) o << "    " << v3q(p) << ",\n";
    o << "};\n";
    o << "inline constexpr fixshade::Vec3u kNormals" << i << "[] = {\n";
    for (const auto& n : m.normals) o << "    " << v3u(n) << ",\n";
    o << "};\n";
    o << "inline constexpr uint16_t kIndices" << i << "[] = {\n";
    for (size_t k = 0; k < m.indices.size(); k += 3)
      o << "    " << m.indices[k] << ", " << m.indices[k + 1] << ", " << m.indices[k + 2] << ",\n";
    o << "};\n";
    if (!m.texcoords.empty()) {
      o << "inline constexpr fixshade::TexCoord kTexCoords" << i << "[] = {\n";
      for (const fixshade::TexCoord& t : m.texcoords) o << "    {" << q(t.s) << ", " << q(t.t) << "},\n";
      o << "};\n";
    }
    o << "inline constexpr fixshade::Mesh kMesh" << i << " = [] {\n"
      << "  fixshade::Mesh m{};\n"
      << "  m.positions = kPositions" << i << ";\n"
      << "  m.normals = kNormals" << i << ";\n"
      << "  m.indices = kIndices" << i << ";\n"
      << "  m.vertex_count = " << m.mesh.vertex_count << ";\n"
      << "  m.triangle_count = " << m.mesh.triangle_count << ";\n"
      << (m.texcoords.empty() ? std::string() : "  m.texcoords = kTexCoords" + std::to_string(i) + ";\n")
      << "  m.material.emission = " << rgb(mt.emission) << ";\n"
      << "  m.material.ambient = " << rgb(mt.ambient) << ";\n"
      << "  m.material.diffuse = " << rgb(mt.diffuse) << ";\n"
      << "  m.material.specular = " << rgb(mt.specular) << ";\n"
      << "  m.material.shininess = " << mt.shininess << ";\n"
      << "  return m;\n"
      << "}();\n";
  }
  o << "\ninline constexpr fixshade::DrawCall kDraws[] = {\n";
  for (size_t i = 0; i < f.draws.size(); ++i) {
    const fixshade::DrawCall& d = f.draws[i];
    o << "    [] {\n"
      << "      fixshade::DrawCall d{};\n"
      << "      d.mesh = &kMesh" << i << ";\n"
      << "      d.model = " << mat4(d.model, "                ") << ";\n"
      << "      d.camera = &kCamera;\n"
      << "      d.lighting.global_ambient = kGlobalAmbient;\n"
      << "      d.lighting.lights = " << (f.lights.empty() ? "nullptr" : "kLights") << ";\n"
      << "      d.lighting.light_count = kLightCount;\n"
      << "      d.lighting.specular = fixshade::SpecularModel::"
      << (d.lighting.specular == fixshade::SpecularModel::kBlinnPhong ? "kBlinnPhong" : "kPhong") << ";\n"
      << "      d.lighting.viewer = fixshade::Viewer::"
      << (d.lighting.viewer == fixshade::Viewer::kLocal ? "kLocal" : "kInfinite") << ";\n"
      << "      d.options.shading = kShading;\n"
      << "      d.options.cull_back = " << (d.options.cull_back ? "true" : "false") << ";\n"
      << "      d.options.depth_test = " << (d.options.depth_test ? "true" : "false") << ";\n"
      << "      d.options.dither = " << (d.options.dither ? "true" : "false") << ";\n"
      << texture_stage(f, d) << "      return d;\n"
      << "    }(),\n";
  }
  o << "};\n\n}  // namespace " << ns << "\n";
  return o.str();
}

bool write_file(const std::string& path, const std::string& data, std::string* error) {
  // Write to a temporary file and rename, so a build never sees half a header.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f || !f.write(data.data(), static_cast<std::streamsize>(data.size())) || !f.flush()) {
      *error = "cannot write " + path;
      return false;
    }
  }
  std::error_code ec;
  fsys::rename(tmp, path, ec);
  if (ec) {
    *error = "cannot write " + path + ": " + ec.message();
    return false;
  }
  return true;
}

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "scene2header: %s\n(scene2header --help for usage)\n", msg.c_str());
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, output, ns, frame_path;
  bool has_shading = false;
  Shading shading = Shading::kGouraud;
  int width = 320, height = 240;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "--namespace") {
      if (!value(&ns)) return usage_error("--namespace needs a name");
      if (ns.empty() || identifier(ns) != ns) return usage_error("--namespace: '" + ns + "' is not a C++ identifier");
    } else if (a == "--shading") {
      if (!value(&v)) return usage_error("--shading needs flat, gouraud or phong");
      has_shading = true;
      if (v == "flat")
        shading = Shading::kFlat;
      else if (v == "gouraud")
        shading = Shading::kGouraud;
      else if (v == "phong")
        shading = Shading::kPhong;
      else
        return usage_error("--shading: '" + v + "' is not flat, gouraud or phong");
    } else if (a == "--frame") {
      if (!value(&frame_path)) return usage_error("--frame needs a file name");
    } else if (a == "--size") {
      if (!value(&v)) return usage_error("--size needs WxH");
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 || h < 1 || w > 4096 ||
          h > 4096)
        return usage_error("--size: '" + v + "' is not WxH with 1 <= W, H <= 4096");
      width = w;
      height = h;
    } else if (a.size() > 1 && a[0] == '-') {
      return usage_error("unknown option '" + a + "'");
    } else {
      positional.push_back(a);
    }
  }
  if (positional.empty() || positional.size() > 2) return usage_error("expected INPUT [OUTPUT.hpp]");
  input = positional[0];
  if (positional.size() == 2) output = positional[1];
  if (output.empty() && frame_path.empty()) return usage_error("nothing to write: give OUTPUT.hpp or --frame FILE");
  if (ns.empty()) ns = identifier("scene_" + fsys::path(input).stem().string());

  SceneD scene;
  std::string error;
  bool ok;
  if (ends_with(input, ".obj"))
    ok = obj_scene(input, width, height, &scene, &error);
  else if (ends_with(input, ".json"))
    ok = load_scene(input, &scene, &error);
  else
    return usage_error("INPUT must be a scene file (.json) or an OBJ file (.obj): " + input);
  if (!ok) {
    std::fprintf(stderr, "scene2header: %s\n", error.c_str());
    return kExitInput;
  }
  if (has_shading) scene.shading = shading;
  FixedScene fixed;
  if (!make_fixed_scene(scene, &fixed, &error)) {
    std::fprintf(stderr, "scene2header: %s: %s\n", input.c_str(), error.c_str());
    return kExitInput;
  }
  for (const FixedMesh& m : fixed.meshes)
    if (m.mesh.validate() != fixshade::Status::kOk) {
      std::fprintf(stderr, "scene2header: %s: mesh '%s' rejected by the library: %s\n", input.c_str(), m.name.c_str(),
                   fixshade::to_string(m.mesh.validate()));
      return kExitInput;
    }
  const fixshade::ShadingMode mode =
      fixed.draws.empty() ? fixshade::ShadingMode::kGouraud : fixed.draws[0].options.shading;

  if (!output.empty() && !write_file(output, header(fixed, scene, ns, input, mode), &error)) {
    std::fprintf(stderr, "scene2header: %s\n", error.c_str());
    return kExitOutput;
  }
  if (!frame_path.empty()) {
    // The header's scene: its lights carry no shadow map (draws[i].lighting.lights points here).
    for (fixshade::Light& l : fixed.lights) l.shadow = nullptr;
    FixedFrame frame;
    HostRenderOptions ho;
    ho.trace = false;
    ho.coverage = false;
    if (!render_fixed(fixed, ho, &frame, &error)) {
      std::fprintf(stderr, "scene2header: %s: %s\n", input.c_str(), error.c_str());
      return kExitInput;
    }
    std::string bytes;
    bytes.reserve(frame.color.size() * 2);
    for (uint16_t p : frame.color) {
      bytes += static_cast<char>(p & 0xFF);
      bytes += static_cast<char>(p >> 8);
    }
    if (!write_file(frame_path, bytes, &error)) {
      std::fprintf(stderr, "scene2header: %s\n", error.c_str());
      return kExitOutput;
    }
  }
  return kExitOk;
}
