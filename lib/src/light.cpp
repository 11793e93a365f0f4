// SPDX-License-Identifier: MIT
// Lights: validation and the move to eye space.
#include "fixshade/light.hpp"

#include "fixshade/features.hpp"
#include "fixshade/internal/math.hpp"
#include "fixshade/shadow.hpp"

namespace fixshade {

namespace {

// The channels' raw values or-ed: negative iff some channel is (the sign bit survives an or), so
// one test covers several colours.
int32_t sign_bits(Rgb c) {
  return c.r.raw() | c.g.raw() | c.b.raw();
}

// |v| within 2^-12 (4 LSB of Q2.14) of 1: |v|_raw in [16380, 16388], compared squared.
// Each square ≤ 2^30, so their sum (< 2^32) is exact in uint32. Armv6-M: one out-of-line copy
// for its three uses (the parts with the least flash; per draw).
FIXSHADE_V6M_OUTLINE bool unit(Vec3u v) {
  const auto sq = [](Q2_14 c) { return static_cast<uint32_t>(c.raw() * c.raw()); };
  const uint32_t s = sq(v.x) + sq(v.y) + sq(v.z);
  return s >= 16380u * 16380u && s <= 16388u * 16388u;
}

// Every component of c + Σ ±e_k inside Q16.16 (strictly below 2^31 raw in magnitude).
bool corners_fit(Vec3q c, const int64_t extent[3]) {
  const int64_t v[3] = {c.x.raw(), c.y.raw(), c.z.raw()};
  for (int i = 0; i < 3; ++i)
    if ((v[i] < 0 ? -v[i] : v[i]) + extent[i] > INT32_MAX) return false;
  return true;
}
int64_t abs64(int32_t v) {
  return v < 0 ? -int64_t{v} : int64_t{v};
}

FIXSHADE_V6M_COLD Status validate_area(const Light& l) {
  if (l.area_diffuse != AreaDiffuse::kExact && l.area_diffuse != AreaDiffuse::kSampled) return Status::kBadLight;
  if (l.area_specular != AreaSpecular::kRepresentative && l.area_specular != AreaSpecular::kSampled)
    return Status::kBadLight;
  if (l.area_samples < 1 || l.area_samples > kMaxAreaSamples) return Status::kBadLight;
  int64_t ext[3];  // the corners' largest offset from the centre per axis
  if (l.type == LightType::kRectangle) {
    const Vec3q& u = l.edge_u;
    const Vec3q& v = l.edge_v;
    const int32_t u3[3] = {u.x.raw(), u.y.raw(), u.z.raw()}, v3[3] = {v.x.raw(), v.y.raw(), v.z.raw()};
    // u × v = 0: zero area. The library's one cross product, exact, so a component is 0 iff its
    // two products are equal.
    int64_t c[3];
    detail::cross_exact(u3, v3, c);
    for (int i = 0; i < 3; ++i) ext[i] = abs64(u3[i]) + abs64(v3[i]);
    if ((c[0] | c[1] | c[2]) == 0) return Status::kBadLight;
  } else {
    if (l.radius.raw() <= 0 || !unit(l.spot_direction)) return Status::kBadLight;
    // The equal-area polygon reaches 1.05·radius (lighting.hpp); 1.25 keeps a margin.
    const int64_t r = int64_t{l.radius.raw()} * 5 / 4;
    for (int64_t& e : ext) e = r;
  }
  return corners_fit(l.position, ext) ? Status::kOk : Status::kBadLight;
}

FIXSHADE_V6M_COLD Status validate_light(const Light& l) {
  if (l.type != LightType::kDirectional && l.type != LightType::kPoint && l.type != LightType::kSpot &&
      l.type != LightType::kRectangle && l.type != LightType::kDisc)
    return Status::kBadLight;
  if ((sign_bits(l.ambient) | sign_bits(l.diffuse) | sign_bits(l.specular)) < 0) return Status::kBadLight;
  // Without the shadow feature a light's shadow map, without the area_light feature an area
  // light, without the point_light feature a point or spot light and without the spot_light
  // feature a spot's cone, is checked no further: prepare() refuses the draw with
  // kFeatureNotCompiled, and the checks are not linked.
  if (compiled(feature::kShadow) && l.shadow != nullptr &&
      (l.type == LightType::kPoint || !shadow_map_valid(*l.shadow)))
    return Status::kBadLight;
  if (l.type == LightType::kRectangle || l.type == LightType::kDisc)
    return compiled(feature::kAreaLight) ? validate_area(l) : Status::kOk;
  if (l.type == LightType::kDirectional) return unit(l.direction) ? Status::kOk : Status::kBadLight;
  if constexpr (!compiled(feature::kPointLight)) return Status::kOk;
  if (l.kc.raw() < 0 || l.kl.raw() < 0 || l.kq.raw() < 0) return Status::kBadLight;
  if (l.kc.raw() == 0 && l.kl.raw() == 0 && l.kq.raw() == 0) return Status::kBadLight;
  if (compiled(feature::kSpotLight) && l.type == LightType::kSpot) {
    if (!unit(l.spot_direction)) return Status::kBadLight;
    if (l.cos_cutoff.raw() < 0 || l.cos_cutoff.raw() > 16384) return Status::kBadLight;
    if (l.spot_exponent > kMaxSpotExponent) return Status::kBadLight;
  }
  return Status::kOk;
}

// transform_dir, one copy for the three uses below. Armv6-M (the parts with the least flash):
// transform_point's copy on view with its translation zeroed, whose x, y, z are the same exact
// sums, rounded half up by 2^16 and saturated the same way.
[[gnu::noinline]] Vec3q move_vector(const Mat4& view, Vec3q v) {
  if constexpr (kCompactCode) {
    Mat4 linear = view;
    for (int i = 0; i < 3; ++i) linear.m[i][3] = Q16_16::zero();
    const Vec4q q = transform_point(linear, v);
    return {q.x, q.y, q.z};
  } else {
    return transform_dir(view, v);
  }
}

// A Q2.14 direction through the upper 3×3 of view (in Q16.16), renormalised.
bool move_direction(const Mat4& view, Vec3u d, Vec3u* out) {
  const Vec3q v{Q16_16::from_raw(d.x.raw() * 4), Q16_16::from_raw(d.y.raw() * 4), Q16_16::from_raw(d.z.raw() * 4)};
  return normalize(move_vector(view, v), out);
}

bool saturated(Q16_16 v) {
  return v == Q16_16::max() || v == Q16_16::min();
}

// The point through view; false when a component saturated (left Q16.16).
bool move_position(const Mat4& view, Vec3q p, Vec3q* out) {
  const Vec4q q = transform_point(view, p);
  if (saturated(q.x) || saturated(q.y) || saturated(q.z)) return false;
  *out = {q.x, q.y, q.z};
  return true;
}

}  // namespace

FIXSHADE_V6M_COLD Status validate(const LightingParams& params) {
  if (params.light_count > kMaxLights) return Status::kTooManyLights;
  if (params.light_count > 0 && params.lights == nullptr) return Status::kBadLight;
  if (sign_bits(params.global_ambient) < 0) return Status::kBadLight;
  if (params.specular != SpecularModel::kPhong && params.specular != SpecularModel::kBlinnPhong)
    return Status::kBadLight;
  if (params.viewer != Viewer::kInfinite && params.viewer != Viewer::kLocal) return Status::kBadLight;
  for (int i = 0; i < params.light_count; ++i)
    if (const Status s = validate_light(params.lights[i]); s != Status::kOk) return s;
  return Status::kOk;
}

Status validate(const Material& m) {
  if ((sign_bits(m.emission) | sign_bits(m.ambient) | sign_bits(m.diffuse) | sign_bits(m.specular)) < 0)
    return Status::kBadMaterial;
  if (m.shininess > kMaxShininess) return Status::kBadMaterial;
  return Status::kOk;
}

FIXSHADE_V6M_COLD Status to_eye_space(const Light& world, const Mat4& view, Light* eye) {
  if (const Status s = validate_light(world); s != Status::kOk) return s;
  Light e = world;
  if (world.type == LightType::kDirectional) {
    if (!move_direction(view, world.direction, &e.direction)) return Status::kBadLight;
  } else if (world.type == LightType::kRectangle || world.type == LightType::kDisc) {
    if constexpr (!compiled(feature::kAreaLight)) return Status::kFeatureNotCompiled;
    if (!move_position(view, world.position, &e.position)) return Status::kOutOfRange;
    if (world.type == LightType::kRectangle) {
      e.edge_u = move_vector(view, world.edge_u);
      e.edge_v = move_vector(view, world.edge_v);
    } else if (!move_direction(view, world.spot_direction, &e.spot_direction)) {
      return Status::kBadLight;
    }
    if (validate_area(e) != Status::kOk) return Status::kOutOfRange;  // a corner left Q16.16
  } else {
    if (!move_position(view, world.position, &e.position)) return Status::kOutOfRange;
    if (world.type == LightType::kSpot && !move_direction(view, world.spot_direction, &e.spot_direction))
      return Status::kBadLight;
  }
  *eye = e;
  return Status::kOk;
}

}  // namespace fixshade
