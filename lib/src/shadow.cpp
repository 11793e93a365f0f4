// SPDX-License-Identifier: MIT
// Shadow maps (shadow.hpp): fitting a light's view, the depth-only rasteriser, the camera binding.
// The rasteriser reuses the pipeline's vertex stage (vertex.hpp), homogeneous clipping (clip.hpp),
// triangle set-up (setup.hpp, scanline.hpp) and the edge walk (RowWalker, raster.hpp); it has its
// own span loop, which writes depth only.
#include "fixshade/shadow.hpp"

#include "fixshade/camera.hpp"
#include "fixshade/internal/area.hpp"
#include "fixshade/internal/clip.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/raster.hpp"

namespace fixshade {

namespace {

using internal::kDepthFrac;

int64_t iabs(int64_t v) {
  return v < 0 ? -v : v;
}

// The binary angle in [0, 32768] whose cosine is c (Q2.30, clamped to [−1, 1]): bisection on
// sincos_binary (setup only). Within one unit (360°/65536).
FIXSHADE_V6M_COLD uint16_t acos_units(int64_t c) {
  uint32_t lo = 0, hi = 32768;  // cos decreasing on [0°, 180°]
  while (hi - lo > 1) {
    const uint32_t mid = (lo + hi) / 2;
    if (internal::sincos_binary(static_cast<uint16_t>(mid)).cos_q30 > c)
      lo = mid;
    else
      hi = mid;
  }
  return static_cast<uint16_t>(hi);
}

// v[i] halved (rounding towards zero) until every |v[i]| is below 2^bits; returns the number of
// halvings k. k halvings are one truncating division by 2^k, and the or of the magnitudes
// compares with a power of two as the largest magnitude does.
FIXSHADE_V6M_COLD int shrink_below(int64_t v[3], int bits) {
  uint64_t m = 0;
  for (int i = 0; i < 3; ++i) m |= math_detail::abs_u64(v[i]);
  const int k = m >> bits == 0 ? 0 : 64 - math_detail::clz64(m) - bits;
  for (int i = 0; i < 3; ++i) {
    if constexpr (kCompactCode) {
      // Armv6-M: the same quotient by one library division instead of inline 64-bit shifts
      // (the parts with the least flash; set-up only). k ≤ 64 − bits ≤ 34, so 2^k fits.
      v[i] /= int64_t{1} << k;
    } else {
      const uint64_t a = math_detail::abs_u64(v[i]) >> k;
      v[i] = v[i] < 0 ? -static_cast<int64_t>(a) : static_cast<int64_t>(a);
    }
  }
  return k;
}

// |v| for a Q16.16 difference vector (raw units, |v[i]| < 2^62), exact floor of the square root
// of the vector shrunk below 2^30 per component, scaled back.
[[gnu::noinline]] int64_t length_raw(int64_t x, int64_t y, int64_t z) {
  int64_t v[3] = {x, y, z};
  const int sh = shrink_below(v, 30);
  uint64_t s = 0;  // < 3·2^60
  for (const int64_t c : v)
    s += static_cast<uint64_t>(internal::mul64_setup(static_cast<int32_t>(c), static_cast<int32_t>(c)));
  return int64_t{internal::isqrt64(s)} << sh;
}

// |v| > INT32_MAX (INT32_MIN included).
bool beyond_int32(int64_t v) {
  return v > INT32_MAX || v < -INT32_MAX;
}

[[gnu::noinline]] Q16_16 q16(int64_t raw) {
  return Q16_16::from_raw(Q16_16::clamp_rep(raw));
}

// The map's texels can be drawn into and its depth range is positive: what rendering into it needs.
// Armv6-M: one out-of-line copy for its two callers (the parts with the least flash).
FIXSHADE_V6M_OUTLINE bool map_depth_valid(const ShadowMap& m) {
  return m.depth.validate() == Status::kOk && m.near.raw() > 0 && m.far > m.near;
}

// A look-at from eye along the unit direction d (Q2.14), with an up vector not parallel to it.
FIXSHADE_V6M_COLD Status look_along(Vec3q eye, Vec3u d, Mat4* view) {
  const Vec3q target = {q16(int64_t{eye.x.raw()} + d.x.raw() * 4), q16(int64_t{eye.y.raw()} + d.y.raw() * 4),
                        q16(int64_t{eye.z.raw()} + d.z.raw() * 4)};
  const bool steep = iabs(d.y.raw()) > 14746;  // |d_y| > 0.9
  const Vec3q up = steep ? raw3(65536, 0, 0) : raw3(0, 65536, 0);
  return look_at(eye, target, up, view);
}

}  // namespace

FIXSHADE_V6M_COLD bool shadow_map_valid(const ShadowMap& m) {
  return map_depth_valid(m) && m.filter <= kMaxShadowFilter && m.bias_constant.raw() >= 0 && m.bias_slope.raw() >= 0 &&
         m.light_size.raw() >= 0 && m.bound;
}

FIXSHADE_V6M_COLD Status fit_shadow_map(const Light& L, Vec3q centre, Q16_16 radius, ShadowMap* map) {
  if (map == nullptr) return Status::kBadArgument;
  if (radius.raw() <= 0) return Status::kOutOfRange;
  Light check = L;
  check.shadow = nullptr;
  LightingParams one{};
  one.lights = &check;
  one.light_count = 1;
  if (validate(one) != Status::kOk || L.type == LightType::kPoint) return Status::kBadLight;
  ShadowMap m = *map;
  const int32_t c3[3] = {centre.x.raw(), centre.y.raw(), centre.z.raw()};
  const int64_t r = radius.raw();
  m.light_size = Q16_16::zero();
  m.bound = false;
  if (L.type == LightType::kDirectional) {
    const Vec3u d = L.direction;
    const int16_t d3[3] = {d.x.raw(), d.y.raw(), d.z.raw()};
    int32_t e3[3];  // centre + 2·radius·direction
    for (int i = 0; i < 3; ++i) {
      const int64_t e = c3[i] + ((internal::mul64_setup(d3[i], radius.raw()) * 2) >> 14);
      if (beyond_int32(e)) return Status::kOutOfRange;
      e3[i] = static_cast<int32_t>(e);
    }
    if (7 * r / 2 > INT32_MAX) return Status::kOutOfRange;
    const Vec3q eye = raw3(e3[0], e3[1], e3[2]);
    // The view looks from the light towards the scene: along −direction.
    if (const Status s = look_along(eye, -d, &m.view); s != Status::kOk) return s;
    m.perspective = false;
    m.near = q16(r / 2);
    m.far = q16(7 * r / 2);
    if (const Status s = orthographic(radius, radius, m.near, m.far, &m.projection); s != Status::kOk) return s;
    *map = m;
    return Status::kOk;
  }
  // Perspective from the light's position along its axis.
  Vec3u axis = L.spot_direction;
  if (L.type == LightType::kRectangle) {
    const Vec3q& u = L.edge_u;
    const Vec3q& v = L.edge_v;
    const int32_t u3[3] = {u.x.raw(), u.y.raw(), u.z.raw()}, v3[3] = {v.x.raw(), v.y.raw(), v.z.raw()};
    int64_t n[3];  // u × v, exact
    detail::cross_exact(u3, v3, n);
    shrink_below(n, 61);
    if (!normalize64(n[0], n[1], n[2], &axis)) return Status::kBadLight;
    m.light_size = q16(length_raw(u.x.raw(), u.y.raw(), u.z.raw()) + length_raw(v.x.raw(), v.y.raw(), v.z.raw()));
  } else if (L.type == LightType::kDisc) {
    m.light_size = q16(2 * int64_t{L.radius.raw()});
  }
  const int32_t p3[3] = {L.position.x.raw(), L.position.y.raw(), L.position.z.raw()};
  const int16_t a3[3] = {axis.x.raw(), axis.y.raw(), axis.z.raw()};
  int64_t dv[3];      // centre − position
  int64_t along = 0;  // dv·axis, Q16.16 × Q2.14
  for (int i = 0; i < 3; ++i) {
    dv[i] = int64_t{c3[i]} - p3[i];
    along += dv[i] * a3[i];
  }
  const int64_t dist = length_raw(dv[0], dv[1], dv[2]);
  uint32_t half;  // half the field of view, binary units
  if (L.type == LightType::kSpot) {
    half = acos_units(int64_t{L.cos_cutoff.raw()} << 16);
  } else {
    // The sphere seen from the light: its centre's offset along the axis (a) and across it (b);
    // the half-angle atan2(b + r, a), a at least r/4 (a light inside the sphere looks at the
    // part of it ahead).
    const int64_t a = along >> 14;
    const int64_t b2 = dist * dist - a * a;
    const int64_t b = b2 > 0 ? static_cast<int64_t>(internal::isqrt64(static_cast<uint64_t>(b2))) : 0;
    const int64_t ahead = a > r / 4 ? a : r / 4;
    const uint32_t ang = internal::atan2_q30(static_cast<uint64_t>(b + r), ahead);  // radians, Q.30
    half = static_cast<uint32_t>((uint64_t{ang} * 65536) / (uint64_t{internal::kPiQ30} * 2));
  }
  const uint32_t kMin = 910, kMax = 14564;  // 5°, 80°
  half = half < kMin ? kMin : (half > kMax ? kMax : half);
  const int64_t near = dist - r > r / 256 ? dist - r : (r / 256 > 0 ? r / 256 : 1);
  const int64_t far = dist + r;
  if (far > INT32_MAX) return Status::kOutOfRange;
  if (const Status s = look_along(L.position, axis, &m.view); s != Status::kOk) return s;
  m.perspective = true;
  m.near = q16(near);
  m.far = q16(far);
  if (const Status s = perspective(Angle{static_cast<uint16_t>(2 * half)}, m.depth.width < 1 ? 1 : m.depth.width,
                                   m.depth.height < 1 ? 1 : m.depth.height, m.near, m.far, &m.projection);
      s != Status::kOk)
    return s;
  *map = m;
  return Status::kOk;
}

void clear_shadow_map(const ShadowMap& map) {
  if (map.depth.validate() == Status::kOk) map.depth.fill(kDepthClear);
}

FIXSHADE_V6M_COLD Status bind_shadow_camera(ShadowMap* map, const Mat4& v) {
  if (map == nullptr) return Status::kBadArgument;
  // Armv6-M: the exact products by the object's one mul64 copy (the parts with the least flash;
  // per frame).
  const auto mul = [](Q16_16 a, Q16_16 b) { return internal::mul64_setup(a.raw(), b.raw()); };
  // A rigid view: rows of the 3×3 of unit length within 2^-8.
  for (int i = 0; i < 3; ++i) {
    const int64_t s = kCompactCode
                          ? mul(v.m[i][0], v.m[i][0]) + mul(v.m[i][1], v.m[i][1]) + mul(v.m[i][2], v.m[i][2])
                          : int64_t{v.m[i][0].raw()} * v.m[i][0].raw() + int64_t{v.m[i][1].raw()} * v.m[i][1].raw() +
                                int64_t{v.m[i][2].raw()} * v.m[i][2].raw();
    if (iabs(s - (int64_t{1} << 32)) > (int64_t{1} << 25)) return Status::kDegenerateCamera;
    if (v.m[3][i].raw() != 0) return Status::kDegenerateCamera;
  }
  // inverse = [Rᵀ | −Rᵀ·t].
  Mat4 inv = Mat4::identity();
  for (int i = 0; i < 3; ++i) {
    int64_t t = 0;
    for (int j = 0; j < 3; ++j) {
      inv.m[i][j] = v.m[j][i];
      t += kCompactCode ? mul(v.m[j][i], v.m[j][3]) : int64_t{v.m[j][i].raw()} * v.m[j][3].raw();
    }
    const int64_t tr = -detail::shift_round(t, 16);
    if (tr > INT32_MAX || tr < INT32_MIN) return Status::kOutOfRange;
    inv.m[i][3] = Q16_16::from_raw(static_cast<int32_t>(tr));
  }
  map->eye_to_light = map->view * inv;
  map->bound = true;
  return Status::kOk;
}

namespace {

// A screen triangle of the map with its per-vertex depth values (see render_shadow_map).
struct MapTriangle {
  int32_t x[3], y[3];
  int32_t a[3];  // orthographic: depth·2^F + 2^(F−1); perspective: q = 2^30·near/w
};

// The perspective map's linear depth at q = 2^30·near/w (q ≤ 2^30): 65535·(w − near)/(far − near)
// in units of 2^-F, plus 2^(F−1) (so that >> F rounds), saturated at 65535.5·2^F.
uint32_t linear_depth(uint32_t q, uint64_t kq) {
  if (q == 0) return static_cast<uint32_t>(65535u << kDepthFrac) + (1u << (kDepthFrac - 1));
  const uint32_t x = mant_to_fixed(recip(q), 46);  // w/near in Q.16 (≥ 2^16 up to rounding)
  const uint64_t over = x > 65536u ? x - 65536u : 0u;
  const uint64_t d = (over * kq) >> 16;
  const uint64_t cap = uint64_t{65535} << kDepthFrac;
  return static_cast<uint32_t>((d > cap ? cap : d) + (1u << (kDepthFrac - 1)));
}

void draw_map_triangle(const ShadowMap& map, const MapTriangle& t, bool perspective, uint64_t kq, ShadowStats* st) {
  const int64_t area2 = internal::cross2(t.x[1] - t.x[0], t.y[2] - t.y[0], t.x[2] - t.x[0], t.y[1] - t.y[0]);
  if (area2 == 0) return;
  internal::TriangleGradients g;
  internal::make_gradients(t.x, t.y, area2, &g);
  scanline::Triangle tri;
  scanline::sort_triangle(t.x, t.y, area2, &tri);
  const internal::Plane pl = internal::make_plane(g, t.a[0], t.a[1], t.a[2]);
  internal::RowWalker w;
  if (!w.start(tri, 0, map.depth.height, map.depth.width)) return;
  internal::RowBatch b;
  uint32_t covered = 0;
  while (w.next(&b, &covered)) {
    for (int i = 0; i < b.n; ++i) {
      const int32_t row = b.row0 + i;
      uint16_t* zp = map.depth.row(row);
      uint32_t v = static_cast<uint32_t>(pl.at(b.x0[i], row, g.px_ref, g.py_ref));
      for (int32_t x = b.x0[i]; x < b.x1[i]; ++x, v += static_cast<uint32_t>(pl.dx)) {
        int32_t a = static_cast<int32_t>(v);
        if (g.clamped) a = pl.clamp(a);
        const uint32_t d = perspective ? linear_depth(a > 0 ? static_cast<uint32_t>(a) : 0u, kq)
                                       : static_cast<uint32_t>(a < 0 ? 0 : a);
        const uint32_t dv = d >> kDepthFrac;
        if (dv < zp[x]) zp[x] = static_cast<uint16_t>(dv);
      }
    }
  }
  ++st->triangles_drawn;
  st->texels_covered += covered;
}

// Source vertex k of a triangle as the clipper takes it (clip coordinates, weight 1 on itself);
// returns its outcode. Armv6-M: out of line, one copy for the three (the parts with the least
// flash).
FIXSHADE_V6M_OUTLINE uint8_t map_vertex(const internal::VertexTransform& xf, Vec3q p, int k, internal::ClipVertex* v) {
  internal::clip_coords(xf, p, v->c);
  for (int j = 0; j < 3; ++j) v->bary[j] = j == k ? (1 << 30) : 0;
  return internal::outcode(xf, v->c);
}

// render_shadow_map's checks and per-mesh set-up: the transform, and kq = 65535·2^F·near/(far − near)
// (perspective linear depth). Cold on Armv6-M (compiled for size); render_shadow_map calls it first,
// so that its triangle loop keeps the speed form.
FIXSHADE_V6M_COLD Status begin_map(const ShadowMap& map, const Mesh& mesh, const Mat4& model,
                                   internal::VertexTransform* xf, uint64_t* kq) {
  if (const Status s = mesh.validate(); s != Status::kOk) return s;
  if (!map_depth_valid(map)) return Status::kBadBuffer;
  internal::make_vertex_transform(map.view * model, map.projection, map.depth.width, map.depth.height, xf);
  *kq = static_cast<uint64_t>(
      internal::div_round(int64_t{65535} * map.near.raw() << kDepthFrac, int64_t{map.far.raw()} - map.near.raw()));
  return Status::kOk;
}

}  // namespace

Status render_shadow_map(const ShadowMap& map, const Mesh& mesh, const Mat4& model, ShadowStats* stats) {
  if constexpr (!compiled(feature::kShadow)) {
    return Status::kFeatureNotCompiled;
  } else {
    internal::VertexTransform xf;
    uint64_t kq = 0;
    if (const Status s = begin_map(map, mesh, model, &xf, &kq); s != Status::kOk) return s;
    const bool persp = map.perspective;
    ShadowStats st{};
    const auto value = [&](const int32_t c[4], uint32_t z) -> int32_t {
      if (!persp) return static_cast<int32_t>(z);
      const int64_t q = (int64_t{map.near.raw()} << 30) / (c[3] > 0 ? c[3] : 1);
      return static_cast<int32_t>(q > (int64_t{1} << 30) ? (int64_t{1} << 30) : q);
    };
    for (uint32_t tri = 0; tri < mesh.triangle_count; ++tri) {
      const uint16_t idx[3] = {mesh.indices[3 * tri], mesh.indices[3 * tri + 1], mesh.indices[3 * tri + 2]};
      internal::ClipVertex a[12], b[12];
      uint8_t oc_or = 0, oc_and = 0xFF;
      for (int k = 0; k < 3; ++k) {
        const uint8_t oc = map_vertex(xf, mesh.positions[idx[k]], k, &a[k]);
        oc_or = static_cast<uint8_t>(oc_or | oc);
        oc_and = static_cast<uint8_t>(oc_and & oc);
      }
      if (oc_and != 0) continue;
      int n = 3;
      internal::ClipVertex* in = a;
      internal::ClipVertex* out = b;
      if (oc_or != 0) {
        // The six planes, a table in flash; the guard band's planes scale w by the guard factor.
        struct Plane {
          uint8_t bit, axis;
          int8_t sign;
          bool guarded;
        };
        static constexpr Plane kPlanes[6] = {{internal::kClipNear, 2, 1, false},  {internal::kClipFar, 2, -1, false},
                                             {internal::kClipLeft, 0, 1, true},   {internal::kClipRight, 0, -1, true},
                                             {internal::kClipBottom, 1, 1, true}, {internal::kClipTop, 1, -1, true}};
        for (const Plane& q : kPlanes) {
          if ((oc_or & q.bit) == 0) continue;
          n = internal::clip_polygon(in, n, out, q.axis, q.sign, q.guarded ? xf.guard : 1);
          internal::ClipVertex* tmp = in;
          in = out;
          out = tmp;
          if (n < 3) break;
        }
      }
      if (n < 3) continue;
      int32_t sx[12], sy[12], av[12];
      bool ok = true;
      for (int k = 0; k < n; ++k) {
        if (in[k].c[3] <= 0) {
          ok = false;
          break;
        }
        const internal::ScreenVertex sv = internal::project(xf, in[k].c);
        sx[k] = sv.x, sy[k] = sv.y, av[k] = value(in[k].c, sv.z);
      }
      if (!ok) continue;
      for (int k = 1; k + 1 < n; ++k) {
        const MapTriangle t{{sx[0], sx[k], sx[k + 1]}, {sy[0], sy[k], sy[k + 1]}, {av[0], av[k], av[k + 1]}};
        draw_map_triangle(map, t, persp, kq, &st);
      }
    }
    if (stats != nullptr) {
      stats->triangles_drawn += st.triangles_drawn;
      stats->texels_covered += st.texels_covered;
    }
    return Status::kOk;
  }
}

}  // namespace fixshade
