// SPDX-License-Identifier: MIT
// host_sim/fixed_scene.cpp — see fixed_scene.hpp.
#include "fixed_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "fixshade/shadow.hpp"
#include "host_math.hpp"

namespace fixshade::host {

namespace {

using fixshade::Q16_16;
using fixshade::Q2_14;

bool q3(V3 v, fixshade::Vec3q* out) {
  return to_q16(v.x, &out->x) && to_q16(v.y, &out->y) && to_q16(v.z, &out->z);
}
bool u3(V3 v, fixshade::Vec3u* out) {
  return to_q14(v.x, &out->x) && to_q14(v.y, &out->y) && to_q14(v.z, &out->z);
}
V3 d3(fixshade::Vec3q v) {
  return {to_double(v.x), to_double(v.y), to_double(v.z)};
}
V3 d3(fixshade::Vec3u v) {
  return {to_double(v.x), to_double(v.y), to_double(v.z)};
}
bool rgb(V3 v, fixshade::Rgb* out) {
  return to_q16(v.x, &out->r) && to_q16(v.y, &out->g) && to_q16(v.z, &out->b);
}
V3 d3(fixshade::Rgb c) {
  return {to_double(c.r), to_double(c.g), to_double(c.b)};
}

// A unit vector: renormalised in double, then quantised.
bool unit(V3 v, fixshade::Vec3u* out) {
  const V3 n = normalize(v);
  if (!(length(n) > 0.5)) return false;
  return u3(n, out);
}

}  // namespace

namespace {

// The world-space light the library fits its shadow map to, quantised (a view-space light is moved
// back to world space by the inverse of the double view matrix).
bool world_light(const LightD& L, const M4& view, fixshade::Light* q) {
  M4 inv{};  // rigid view: [Rᵀ | −Rᵀt]
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = 0; j < 3; ++j) inv[i][j] = view[j][i];
    inv[i][3] = -(view[0][i] * view[0][3] + view[1][i] * view[1][3] + view[2][i] * view[2][3]);
  }
  inv[3] = {0, 0, 0, 1};
  const auto pt = [&](V3 v) { return L.view_space ? transform_point(inv, v) : v; };
  const auto dir = [&](V3 v) { return L.view_space ? transform_dir(inv, v) : v; };
  *q = fixshade::Light{};
  q->diffuse = q->specular = {Q16_16::one(), Q16_16::one(), Q16_16::one()};
  switch (L.kind) {
    case LightKind::kDirectional:
      q->type = fixshade::LightType::kDirectional;
      return unit(dir(L.direction), &q->direction);
    case LightKind::kSpot:
    case LightKind::kPoint:
      q->type = L.kind == LightKind::kSpot && L.spot_cutoff_deg <= 90 ? fixshade::LightType::kSpot
                                                                      : fixshade::LightType::kPoint;
      return q3(pt(L.position), &q->position) && unit(dir(L.spot_direction), &q->spot_direction) &&
             to_q14(std::cos(std::min(L.spot_cutoff_deg, 90.0) * kPi / 180.0), &q->cos_cutoff);
    case LightKind::kRectangle:
      q->type = fixshade::LightType::kRectangle;
      return q3(pt(L.position), &q->position) && q3(dir(L.edge_u), &q->edge_u) && q3(dir(L.edge_v), &q->edge_v);
    case LightKind::kDisc:
      q->type = fixshade::LightType::kDisc;
      return q3(pt(L.position), &q->position) && to_q16(L.radius, &q->radius) &&
             unit(dir(L.spot_direction), &q->spot_direction);
  }
  return false;
}

}  // namespace

bool make_shadow_maps(const SceneD& scene, const M4& view, FixedScene* out, std::string* error, SceneField* where) {
  const auto fail = [&](size_t i, const std::string& what) {
    SceneField fld{SceneField::Part::kLight, i, "shadow", what};
    *error = "fixed scene: lights[" + std::to_string(i) + "].shadow: " + what;
    if (where != nullptr) *where = std::move(fld);
    return false;
  };
  FixedScene& f = *out;
  f.shadow_maps.clear();
  f.shadow_texels.clear();
  f.shadow_lookups.clear();
  f.shadow_maps.reserve(scene.lights.size());
  f.shadow_texels.reserve(scene.lights.size());
  f.shadow_lookups.reserve(scene.lights.size());
  // The bounding sphere of every mesh in world space (double), quantised.
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const MeshD& m : f.snapped.meshes)
    for (const V3& p : m.positions) {
      const V3 w = transform_point(m.model, p);
      lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
      hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
  const V3 centre = 0.5 * (lo + hi);
  const double radius = 0.5 * length(hi - lo) * 1.02 + 1e-3;
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const LightD& L = scene.lights[i];
    if (!L.shadow.enabled) continue;
    fixshade::Light wl{};
    fixshade::Vec3q cq;
    Q16_16 rq;
    if (!world_light(L, view, &wl) || !q3(centre, &cq) || !to_q16(radius, &rq))
      return fail(i, "the light or the scene's bounding sphere does not fit the fixed formats");
    f.shadow_texels.emplace_back(static_cast<size_t>(L.shadow.width) * static_cast<size_t>(L.shadow.height), 0);
    f.shadow_maps.emplace_back();
    fixshade::ShadowMap& m = f.shadow_maps.back();
    m.depth = {f.shadow_texels.back().data(), L.shadow.width, L.shadow.height, L.shadow.width};
    if (!to_q16(L.shadow.bias_constant, &m.bias_constant) || !to_q16(L.shadow.bias_slope, &m.bias_slope) ||
        L.shadow.filter < 0 || L.shadow.filter > fixshade::kMaxShadowFilter)
      return fail(i, "bias or filter outside the fixed ranges");
    m.filter = static_cast<uint8_t>(L.shadow.filter);
    fixshade::Status st = fixshade::fit_shadow_map(wl, cq, rq, &m);
    if (st == fixshade::Status::kOk) {
      fixshade::clear_shadow_map(m);
      for (size_t k = 0; k < f.draws.size() && st == fixshade::Status::kOk; ++k)
        st = fixshade::render_shadow_map(m, *f.draws[k].mesh, f.draws[k].model);
    }
    if (st == fixshade::Status::kOk) st = fixshade::bind_shadow_camera(&m, f.camera.view);
    if (st != fixshade::Status::kOk) return fail(i, std::string("the library refuses it: ") + fixshade::to_string(st));
    f.lights[i].shadow = &m;
    ShadowLookupD d;
    d.width = m.depth.width;
    d.height = m.depth.height;
    d.texels = f.shadow_texels.back();
    d.eye_to_light = to_m4(m.eye_to_light);
    d.projection = to_m4(m.projection);
    d.perspective = m.perspective;
    d.near = to_double(m.near);
    d.far = to_double(m.far);
    d.light_size = to_double(m.light_size);
    d.bias_constant = to_double(m.bias_constant);
    d.bias_slope = to_double(m.bias_slope);
    d.filter = m.filter;
    f.shadow_lookups.push_back(std::move(d));
    f.snapped.lights[i].shadow_lookup = &f.shadow_lookups.back();
  }
  return true;
}

bool to_q16(double v, Q16_16* out) {
  if (!std::isfinite(v)) return false;
  const double r = std::round(v * 65536.0);  // std::round: ties away from zero
  if (r < -2147483648.0 || r > 2147483647.0) return false;
  *out = Q16_16::from_raw(static_cast<int32_t>(r));
  return true;
}

bool to_q14(double v, Q2_14* out) {
  if (!std::isfinite(v)) return false;
  const double r = std::round(v * 16384.0);
  if (r < -32768.0 || r > 32767.0) return false;
  *out = Q2_14::from_raw(static_cast<int16_t>(r));
  return true;
}

M4 to_m4(const fixshade::Mat4& m) {
  M4 r{};
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j) r[i][j] = to_double(m.m[i][j]);
  return r;
}

namespace {

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string field_name(const SceneField& f) {
  std::string p = f.part == SceneField::Part::kCamera  ? "camera"
                  : f.part == SceneField::Part::kLight ? "lights[" + std::to_string(f.index) + "]"
                  : f.part == SceneField::Part::kMesh  ? "meshes (draw " + std::to_string(f.index) + ")"
                                                       : std::string();
  if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
  return p;
}

}  // namespace

bool make_fixed_scene(const SceneD& scene, FixedScene* out, std::string* error, SceneField* where) {
  using Part = SceneField::Part;
  auto fail = [&](Part part, size_t index, const char* key, const std::string& what) {
    SceneField f{part, index, key, what};
    *error = "fixed scene: " + field_name(f) + ": " + what;
    if (where != nullptr) *where = std::move(f);
    return false;
  };
  FixedScene& f = *out;
  f.draws.clear();
  f.meshes.clear();
  f.textures.clear();
  f.lights.clear();
  f.snapped = scene;
  SceneD& sn = f.snapped;
  f.width = scene.width;
  f.height = scene.height;
  f.clear_color = scene.clear_color;

  // Camera.
  const CameraD& cam = scene.camera;
  fixshade::Vec3q eye, target, up;
  Q16_16 nearq, farq;
  if (!q3(cam.eye, &eye)) return fail(Part::kCamera, 0, "eye", "outside Q16.16");
  if (!q3(cam.target, &target)) return fail(Part::kCamera, 0, "target", "outside Q16.16");
  if (!q3(cam.up, &up)) return fail(Part::kCamera, 0, "up", "outside Q16.16");
  if (!to_q16(cam.near, &nearq)) return fail(Part::kCamera, 0, "near", "outside Q16.16");
  if (!to_q16(cam.far, &farq)) return fail(Part::kCamera, 0, "far", "outside Q16.16");
  sn.camera.eye = d3(eye);
  sn.camera.target = d3(target);
  sn.camera.up = d3(up);
  sn.camera.near = to_double(nearq);
  sn.camera.far = to_double(farq);
  fixshade::Status st = fixshade::look_at(eye, target, up, &f.camera.view);
  if (st != fixshade::Status::kOk) {
    if (eye.x == target.x && eye.y == target.y && eye.z == target.z)
      return fail(Part::kCamera, 0, "target",
                  "equal to eye after rounding to Q16.16 (eye and target must differ by 2^-16 or more)");
    if (st == fixshade::Status::kOutOfRange)
      return fail(Part::kCamera, 0, "eye", "the view matrix's translation is outside Q16.16");
    return fail(Part::kCamera, 0, "up",
                "parallel to target - eye after rounding to Q16.16 (the library needs |f x up| >= 2^-12 |f| |up| "
                "for the rounded vectors)");
  }
  f.camera.orthographic = cam.orthographic;
  const char* depth_key = "far";
  if (cam.orthographic) {
    Q16_16 hw, hh;
    const double hh_d = cam.ortho_half_width * scene.height / scene.width;
    if (!to_q16(cam.ortho_half_width, &hw) || !to_q16(hh_d, &hh))
      return fail(Part::kCamera, 0, "ortho_half_width", "outside Q16.16");
    sn.camera.ortho_half_width = to_double(hw);
    st = fixshade::orthographic(hw, hh, nearq, farq, &f.camera.projection);
    if (st != fixshade::Status::kOk) {
      fixshade::Mat4 probe;
      if (fixshade::orthographic(Q16_16::one(), Q16_16::one(), nearq, farq, &probe) == fixshade::Status::kOk)
        return fail(Part::kCamera, 0, "ortho_half_width",
                    "half width " + fmt(cam.ortho_half_width) + " and half height " + fmt(hh_d) +
                        " must each be at least 3·2^-16 (about 4.6e-5) after rounding: the projection holds "
                        "1/half in Q16.16");
      return fail(Part::kCamera, 0, depth_key,
                  "far - near = " + fmt(to_double(farq) - to_double(nearq)) +
                      " after rounding: the orthographic projection holds 2/(far - near) and (far + near)/(far - "
                      "near) in Q16.16, so both must be below 32768");
    }
  } else {
    const long units = std::lround(cam.fov_x_deg * 65536.0 / 360.0);
    if (units <= 0 || units >= 32768)
      return fail(Part::kCamera, 0, "fov_x_deg",
                  fmt(cam.fov_x_deg) + " rounds to " + std::to_string(units) +
                      " binary-angle units (65536 per turn); the library needs 1 to 32767, so fov_x_deg must "
                      "be in [0.00275, 179.99725]");
    f.fov_x = fixshade::Angle{static_cast<uint16_t>(units)};
    sn.camera.fov_x_deg = static_cast<double>(units) * 360.0 / 65536.0;
    st = fixshade::perspective(f.fov_x, scene.width, scene.height, nearq, farq, &f.camera.projection);
    if (st != fixshade::Status::kOk) {
      fixshade::Mat4 probe;
      if (fixshade::perspective(fixshade::Angle{16384}, scene.width, scene.height, nearq, farq, &probe) ==
          fixshade::Status::kOk)
        return fail(Part::kCamera, 0, "fov_x_deg",
                    fmt(cam.fov_x_deg) + " is too narrow for a " + std::to_string(scene.width) + " x " +
                        std::to_string(scene.height) +
                        " frame: the projection holds cot(fov_x/2)·max(1, width/height) in Q16.16, below 32768");
      return fail(Part::kCamera, 0, depth_key,
                  "near " + fmt(to_double(nearq)) + " and far " + fmt(to_double(farq)) +
                      " after rounding: the perspective projection holds (far + near)/(far - near) and "
                      "2·far·near/(far - near) in Q16.16, so both must be below 32768");
    }
  }
  f.view_d = to_m4(f.camera.view);
  f.projection_d = to_m4(f.camera.projection);

  M4 view;
  if (!m4_look_at(sn.camera.eye, sn.camera.target, sn.camera.up, &view))
    return fail(Part::kCamera, 0, "up", "degenerate camera after rounding to Q16.16");

  if (!rgb(scene.global_ambient, &f.global_ambient)) return fail(Part::kScene, 0, "ambient", "outside Q16.16");
  sn.global_ambient = d3(f.global_ambient);

  // Lights, into eye space.
  if (scene.lights.size() > static_cast<size_t>(fixshade::kMaxLights))
    return fail(Part::kScene, 0, "lights", "more than 8 lights");
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const LightD& L = scene.lights[i];
    LightD& S = sn.lights[i];
    fixshade::Light q{};
    if (!rgb(L.ambient, &q.ambient)) return fail(Part::kLight, i, "ambient", "outside Q16.16");
    if (!rgb(L.diffuse, &q.diffuse)) return fail(Part::kLight, i, "diffuse", "outside Q16.16");
    if (!rgb(L.specular, &q.specular)) return fail(Part::kLight, i, "specular", "outside Q16.16");
    if (!to_q16(L.kc, &q.kc) || !to_q16(L.kl, &q.kl) || !to_q16(L.kq, &q.kq))
      return fail(Part::kLight, i, "kc", "attenuation outside Q16.16");
    switch (L.kind) {
      case LightKind::kDirectional:
        q.type = fixshade::LightType::kDirectional;
        if (!unit(L.view_space ? L.direction : transform_dir(view, L.direction), &q.direction))
          return fail(Part::kLight, i, "direction", "not a direction after moving to eye space");
        break;
      case LightKind::kRectangle:
      case LightKind::kDisc:
        q.type = L.kind == LightKind::kRectangle ? fixshade::LightType::kRectangle : fixshade::LightType::kDisc;
        if (!q3(L.view_space ? L.position : transform_point(view, L.position), &q.position))
          return fail(Part::kLight, i, "position", "outside Q16.16 in eye space");
        if (L.kind == LightKind::kRectangle) {
          if (!q3(L.view_space ? L.edge_u : transform_dir(view, L.edge_u), &q.edge_u))
            return fail(Part::kLight, i, "edge_u", "outside Q16.16 in eye space");
          if (!q3(L.view_space ? L.edge_v : transform_dir(view, L.edge_v), &q.edge_v))
            return fail(Part::kLight, i, "edge_v", "outside Q16.16 in eye space");
        } else {
          if (!to_q16(L.radius, &q.radius)) return fail(Part::kLight, i, "radius", "outside Q16.16");
          if (!unit(L.view_space ? L.spot_direction : transform_dir(view, L.spot_direction), &q.spot_direction))
            return fail(Part::kLight, i, "normal", "not a direction after moving to eye space");
        }
        q.area_diffuse = L.area_exact ? fixshade::AreaDiffuse::kExact : fixshade::AreaDiffuse::kSampled;
        q.area_specular =
            L.area_spec_sampled ? fixshade::AreaSpecular::kSampled : fixshade::AreaSpecular::kRepresentative;
        if (L.area_samples < 1 || L.area_samples > fixshade::kMaxAreaSamples)
          return fail(Part::kLight, i, "samples", "outside [1, 8]");
        q.area_samples = static_cast<uint8_t>(L.area_samples);
        break;
      case LightKind::kPoint:
      case LightKind::kSpot:
        q.type = L.kind == LightKind::kSpot && L.spot_cutoff_deg <= 90 ? fixshade::LightType::kSpot
                                                                       : fixshade::LightType::kPoint;
        if (!q3(L.view_space ? L.position : transform_point(view, L.position), &q.position))
          return fail(Part::kLight, i, "position", "outside Q16.16 in eye space");
        if (q.type == fixshade::LightType::kSpot) {
          if (!unit(L.view_space ? L.spot_direction : transform_dir(view, L.spot_direction), &q.spot_direction))
            return fail(Part::kLight, i, "spot_direction", "not a direction after moving to eye space");
          if (!to_q14(std::cos(L.spot_cutoff_deg * kPi / 180.0), &q.cos_cutoff) || !(L.spot_exponent >= 0) ||
              !(L.spot_exponent <= fixshade::kMaxSpotExponent))
            return fail(Part::kLight, i, "cutoff_deg", "cutoff or exponent outside the fixed ranges");
          q.spot_exponent = static_cast<uint8_t>(std::lround(L.spot_exponent));
        }
        break;
    }
    fixshade::LightingParams one{};
    one.lights = &q;
    one.light_count = 1;
    if (const fixshade::Status ls = fixshade::validate(one); ls != fixshade::Status::kOk) {
      if (q.type != fixshade::LightType::kDirectional && q.kc.raw() == 0 && q.kl.raw() == 0 && q.kq.raw() == 0)
        return fail(Part::kLight, i, "kc",
                    "kc " + fmt(L.kc) + ", kl " + fmt(L.kl) + " and kq " + fmt(L.kq) +
                        " all round to 0 in Q16.16 (steps of 2^-16, about 1.5e-5): the attenuation "
                        "1/(kc + kl·d + kq·d²) needs one of them at least 2^-17");
      return fail(Part::kLight, i, "", std::string("the library refuses it: ") + fixshade::to_string(ls));
    }
    f.lights.push_back(q);
    S.view_space = true;
    S.ambient = d3(q.ambient);
    S.diffuse = d3(q.diffuse);
    S.specular = d3(q.specular);
    S.kc = to_double(q.kc);
    S.kl = to_double(q.kl);
    S.kq = to_double(q.kq);
    S.position = d3(q.position);
    S.direction = d3(q.direction);
    S.spot_direction = d3(q.spot_direction);
    S.edge_u = d3(q.edge_u);
    S.edge_v = d3(q.edge_v);
    S.radius = to_double(q.radius);
    if (q.type == fixshade::LightType::kSpot) {
      const double c = to_double(q.cos_cutoff);
      S.spot_cutoff_deg = std::acos(c < -1 ? -1 : c > 1 ? 1 : c) * 180.0 / kPi;
      S.spot_exponent = q.spot_exponent;
    } else if (L.kind == LightKind::kSpot) {
      S.kind = LightKind::kPoint;
      S.spot_cutoff_deg = 180;
    }
  }

  // Textures: the library's view of each (it points into sn.textures, which outlives it).
  f.textures.resize(sn.textures.size());
  for (size_t t = 0; t < sn.textures.size(); ++t) to_library(sn.textures[t], &f.textures[t]);

  // Meshes.
  f.meshes.resize(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const MeshD& m = scene.meshes[i];
    MeshD& sm = sn.meshes[i];
    FixedMesh& fm = f.meshes[i];
    fm.name = m.name;
    if (m.positions.empty() || m.positions.size() > fixshade::kMaxVertices || m.indices.empty() ||
        m.indices.size() % 3 != 0 || m.indices.size() / 3 > 65535 || m.normals.size() != m.positions.size())
      return fail(Part::kMesh, i, "", "needs 1..65535 vertices, each with a normal, and 1..65535 triangles");
    fm.positions.resize(m.positions.size());
    fm.normals.resize(m.normals.size());
    for (size_t v = 0; v < m.positions.size(); ++v) {
      if (!q3(m.positions[v], &fm.positions[v]) || !unit(m.normals[v], &fm.normals[v]))
        return fail(Part::kMesh, i, "", "vertex " + std::to_string(v) + " outside Q16.16 or its normal is zero");
      sm.positions[v] = d3(fm.positions[v]);
      sm.normals[v] = d3(fm.normals[v]);
    }
    fm.indices.resize(m.indices.size());
    for (size_t k = 0; k < m.indices.size(); ++k) {
      if (m.indices[k] >= m.positions.size()) return fail(Part::kMesh, i, "", "index out of range");
      fm.indices[k] = static_cast<uint16_t>(m.indices[k]);
    }
    fixshade::Material mat{};
    if (!rgb(m.material.emission, &mat.emission) || !rgb(m.material.ambient, &mat.ambient) ||
        !rgb(m.material.diffuse, &mat.diffuse) || !rgb(m.material.specular, &mat.specular) ||
        !(m.material.shininess >= 0 && m.material.shininess <= fixshade::kMaxShininess))
      return fail(Part::kMesh, i, "material", "outside the fixed ranges");
    mat.shininess = static_cast<uint16_t>(std::lround(m.material.shininess));
    if (const fixshade::Status ms = fixshade::validate(mat); ms != fixshade::Status::kOk)
      return fail(Part::kMesh, i, "material", std::string("the library refuses it: ") + fixshade::to_string(ms));
    sm.material = {d3(mat.emission), d3(mat.ambient), d3(mat.diffuse), d3(mat.specular), double(mat.shininess)};
    fm.mesh.positions = fm.positions.data();
    fm.mesh.normals = fm.normals.data();
    fm.mesh.indices = fm.indices.data();
    fm.mesh.vertex_count = static_cast<uint16_t>(fm.positions.size());
    fm.mesh.triangle_count = static_cast<uint16_t>(fm.indices.size() / 3);
    fm.mesh.material = mat;
    if (m.texture >= 0) {
      if (static_cast<size_t>(m.texture) >= f.textures.size() || m.texcoords.size() != m.positions.size())
        return fail(Part::kMesh, i, "texture", "needs a texture and one texture coordinate per vertex");
      const fixshade::Texture& tex = f.textures[static_cast<size_t>(m.texture)].texture;
      if (const fixshade::Status ts = tex.validate(); ts != fixshade::Status::kOk)
        return fail(Part::kMesh, i, "texture", std::string("the library refuses it: ") + fixshade::to_string(ts));
      fm.texcoords.resize(m.texcoords.size());
      for (size_t v = 0; v < m.texcoords.size(); ++v) {
        if (!to_q16(m.texcoords[v][0], &fm.texcoords[v].s) || !to_q16(m.texcoords[v][1], &fm.texcoords[v].t))
          return fail(Part::kMesh, i, "texture",
                      "texture coordinate of vertex " + std::to_string(v) + " outside Q16.16 (|s|, |t| < 32768)");
        sm.texcoords[v] = {to_double(fm.texcoords[v].s), to_double(fm.texcoords[v].t)};
      }
      fm.mesh.texcoords = fm.texcoords.data();
    }
    if (const fixshade::Status ms = fm.mesh.validate(); ms != fixshade::Status::kOk)
      return fail(Part::kMesh, i, "", std::string("the library refuses it: ") + fixshade::to_string(ms));

    fixshade::DrawCall dc{};
    dc.mesh = &fm.mesh;
    for (size_t r = 0; r < 4; ++r)
      for (size_t c = 0; c < 4; ++c) {
        if (!to_q16(m.model[r][c], &dc.model.m[r][c]))
          return fail(Part::kMesh, i, "transform", "model matrix entry outside Q16.16");
        sm.model[r][c] = to_double(dc.model.m[r][c]);
      }
    dc.camera = &f.camera;
    dc.lighting.global_ambient = f.global_ambient;
    dc.lighting.light_count = static_cast<uint8_t>(f.lights.size());
    dc.lighting.specular = scene.blinn ? fixshade::SpecularModel::kBlinnPhong : fixshade::SpecularModel::kPhong;
    dc.lighting.viewer = scene.local_viewer ? fixshade::Viewer::kLocal : fixshade::Viewer::kInfinite;
    dc.options.shading = scene.shading == Shading::kFlat      ? fixshade::ShadingMode::kFlat
                         : scene.shading == Shading::kGouraud ? fixshade::ShadingMode::kGouraud
                                                              : fixshade::ShadingMode::kPhong;
    dc.options.cull_back = scene.cull_back;
    dc.options.depth_test = true;
    dc.options.dither = scene.dither;
    if (m.texture >= 0) {
      dc.texture.texture = &f.textures[static_cast<size_t>(m.texture)].texture;
      dc.texture.function = m.texture_function;
    }
    f.draws.push_back(dc);
  }
  if (!make_shadow_maps(scene, view, &f, error, where)) return false;
  const auto is_area = [](const fixshade::Light& l) {
    return l.type == fixshade::LightType::kRectangle || l.type == fixshade::LightType::kDisc;
  };
  f.area_states.assign(static_cast<size_t>(std::count_if(f.lights.begin(), f.lights.end(), is_area)), {});
  size_t next_state = 0;
  for (fixshade::Light& l : f.lights)
    if (is_area(l)) l.area_state = &f.area_states[next_state++];
  for (fixshade::DrawCall& dc : f.draws) dc.lighting.lights = f.lights.empty() ? nullptr : f.lights.data();
  return true;
}

}  // namespace fixshade::host
