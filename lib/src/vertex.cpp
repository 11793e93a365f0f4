// SPDX-License-Identifier: MIT
// The vertex stage (internal/vertex.hpp).
#include "fixshade/internal/vertex.hpp"

#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/math.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/precision.hpp"

namespace fixshade::internal {

namespace {

constexpr uint32_t uabs(int32_t v) {
  return v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
}

// The largest L such that every row maps points with components ≤ L to values below 2^31 − 1:
// Σ_j |m_ij|·L/2^16 + |t_i| + 1 < 2^31.
FIXSHADE_V6M_OUTLINE uint32_t row_limit(const TransformRow* rows, int n) {
  uint64_t lim = 0xFFFFFFFFu;
  for (int i = 0; i < n; ++i) {
    const uint64_t sum = uint64_t{uabs(rows[i].m[0])} + uabs(rows[i].m[1]) + uabs(rows[i].m[2]);
    const uint64_t t = uabs(rows[i].t);
    if (t + 2 >= (uint64_t{1} << 31)) return 0;
    if (sum == 0) continue;
    const uint64_t l = (((uint64_t{1} << 31) - 2 - t) << 16) / sum;
    lim = l < lim ? l : lim;
  }
  return static_cast<uint32_t>(lim);
}

// The smallest s ≥ 0 with v >> s below 2^bits (the loops of eye_face_normal, without a loop).
[[maybe_unused]] FIXSHADE_V6M_OUTLINE int bits_beyond(uint64_t v, int bits) {
  const int s = 64 - math_detail::clz64(v) - bits;
  return s > 0 ? s : 0;
}

// v >> s (s in [0, 63]) as int32, which it fits where eye_face_normal uses it.
[[maybe_unused]] FIXSHADE_V6M_OUTLINE int32_t shifted(int64_t v, int s) {
  return static_cast<int32_t>(v >> s);
}

uint32_t max_abs(Vec3q p) {
  const uint32_t a = uabs(p.x.raw()), b = uabs(p.y.raw()), c = uabs(p.z.raw());
  const uint32_t m = a > b ? a : b;
  return m > c ? m : c;
}

FIXSHADE_V6M_OUTLINE void set_row(const Mat4& a, int i, TransformRow* r) {
  for (int j = 0; j < 3; ++j) {
    r->m[j] = a.m[i][j].raw();
    r->hi[j] = static_cast<int16_t>(r->m[j] >> 16);
    r->lo[j] = static_cast<uint16_t>(static_cast<uint32_t>(r->m[j]) & 0xFFFFu);
  }
  r->t = a.m[i][3].raw();
}

Mat4 to_mat4(const TransformRow* rows, int n) {
  Mat4 r = Mat4::identity();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) r.m[i][j] = Q16_16::from_raw(rows[i].m[j]);
    r.m[i][3] = Q16_16::from_raw(rows[i].t);
  }
  return r;
}

// round(Σ_j m_j·p_j / 2^16) + t modulo 2^32 for each of N rows, exact (dot3_q16_wrap). On cores
// without a long multiply from the halves of the matrix (precomputed) and of the point (split
// once here): nine 32-bit multiplies per row, no 64-bit arithmetic.
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
// Armv6-M: one out-of-line copy for the 4 rows of clip_coords and the 3 of eye_position (the
// parts with the least flash).
FIXSHADE_V6M_OUTLINE void apply_n_rows(const TransformRow* rows, int n, Vec3q p, int32_t* out) {
  const uint32_t x = static_cast<uint32_t>(p.x.raw()), y = static_cast<uint32_t>(p.y.raw()),
                 z = static_cast<uint32_t>(p.z.raw());
  const int32_t xh = p.x.raw() >> 16, yh = p.y.raw() >> 16, zh = p.z.raw() >> 16;
  const uint32_t xl = x & 0xFFFFu, yl = y & 0xFFFFu, zl = z & 0xFFFFu;
  // One product's contribution to bits 16..47: high×point (= high×high << 16 plus high×low,
  // modulo 2^32), low×high, and the top half of low×low (its low half summed apart).
  const auto term = [](int32_t mh, uint32_t ml, uint32_t pv, int32_t ph, uint32_t pl, uint32_t& low) {
    const uint32_t ll = ml * pl;
    low += ll & 0xFFFFu;
    return static_cast<uint32_t>(mh) * pv + static_cast<uint32_t>(static_cast<int32_t>(ml) * ph) + (ll >> 16);
  };
  for (int i = 0; i < n; ++i) {
    const TransformRow& r = rows[i];
    uint32_t low = 0x8000u;
    uint32_t acc = static_cast<uint32_t>(r.t);
    acc += term(r.hi[0], r.lo[0], x, xh, xl, low);
    acc += term(r.hi[1], r.lo[1], y, yh, yl, low);
    acc += term(r.hi[2], r.lo[2], z, zh, zl, low);
    out[i] = static_cast<int32_t>(acc + (low >> 16));
  }
}
#endif

template <int N>
void apply_rows(const TransformRow* rows, Vec3q p, int32_t* out) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
  apply_n_rows(rows, N, p, out);
#else
#pragma GCC unroll 4
  for (int i = 0; i < N; ++i) out[i] = dot3_q16_wrap(rows[i].m, p.x.raw(), p.y.raw(), p.z.raw(), rows[i].t);
#endif
}

}  // namespace

FIXSHADE_V6M_COLD void make_vertex_transform(const Mat4& mv, const Mat4& proj, int32_t width, int32_t height,
                                             VertexTransform* out) {
  VertexTransform& t = *out;
  const Mat4 mvp = proj * mv;
  for (int i = 0; i < 4; ++i) set_row(mvp, i, &t.mvp[i]);
  for (int i = 0; i < 3; ++i) set_row(mv, i, &t.mv[i]);
  const uint32_t a = row_limit(t.mvp, 4), b = row_limit(t.mv, 3);
  t.fast_limit = a < b ? a : b;

  const NormalMatrix nm = normal_matrix(mv);  // largest entry in [½, 1] as Q16.16, or all zero
  t.nm_valid = false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      t.nm[i][j] = static_cast<int16_t>((nm.m[i][j].raw() + 2) >> 2);  // Q1.14, |.| ≤ 2^14
      t.nm_valid = t.nm_valid || nm.m[i][j].raw() != 0;
    }

  t.frame_width = width;
  t.frame_height = height;
  // Guard band: screen coordinates stay within ±4096 px when |x_ndc| ≤ guard, since
  // x_screen = (x_ndc + 1)·W/2 ≤ (guard + 1)·W/2.
  const int32_t dim = width > height ? width : height;
  t.guard = 8192 / dim - 1;
  if (t.guard < 1) t.guard = 1;
  t.guard_w_max = INT32_MAX / t.guard;
  // x/w within ±(guard + 1) after clipping: (guard + 2)·2^F < 2^31.
  int f = 30;
  while (int64_t{t.guard + 2} << f >= (int64_t{1} << 31)) --f;
  t.ratio_bits = f;
}

namespace {
// Points beyond fast_limit: the saturating general transform of the n ≤ 4 rows at `rows`
// (c[n..3]: the identity's rows), one copy for clip and eye coordinates, out of line so the
// common path keeps a small stack frame.
[[gnu::noinline]] void rows_general(const TransformRow* rows, int n, Vec3q p, int32_t c[4]) {
  const Vec4q q = transform_point(to_mat4(rows, n), p);  // saturates where the sums leave Q16.16
  c[0] = q.x.raw(), c[1] = q.y.raw(), c[2] = q.z.raw(), c[3] = q.w.raw();
}
// rows_general for clip coordinates: a call of three arguments keeps clip_coords, which runs per
// vertex, as small as its fast path needs.
[[gnu::noinline]] void clip_coords_general(const VertexTransform& t, Vec3q p, int32_t c[4]) {
  rows_general(t.mvp, 4, p, c);
}
}  // namespace

void clip_coords(const VertexTransform& t, Vec3q p, int32_t c[4]) {
  if (max_abs(p) <= t.fast_limit)
    apply_rows<4>(t.mvp, p, c);
  else
    clip_coords_general(t, p, c);
}

Vec3q eye_position(const VertexTransform& t, Vec3q p) {
  int32_t e[4];
  if (max_abs(p) <= t.fast_limit)
    apply_rows<3>(t.mv, p, e);
  else
    rows_general(t.mv, 3, p, e);
  return raw3(e[0], e[1], e[2]);
}

bool eye_normal(const VertexTransform& t, Vec3u n, Vec3u* out) {
  int32_t c[3];
  for (int i = 0; i < 3; ++i)  // |nm| ≤ 2^14, |n| < 1.07·2^14: each sum < 2^30
    c[i] = t.nm[i][0] * n.x.raw() + t.nm[i][1] * n.y.raw() + t.nm[i][2] * n.z.raw();
  if (!normalize(c[0], c[1], c[2], out)) {
    *out = {};
    return false;
  }
  return true;
}

bool eye_face_normal(const VertexTransform& t, Vec3q a, Vec3q b, Vec3q c, Vec3u* out) {
  *out = {};
  const int32_t pa[3] = {a.x.raw(), a.y.raw(), a.z.raw()}, pb[3] = {b.x.raw(), b.y.raw(), b.z.raw()},
                pc[3] = {c.x.raw(), c.y.raw(), c.z.raw()};
  int64_t e1[3], e2[3];
  uint64_t mx = 0;
  for (int i = 0; i < 3; ++i) {
    e1[i] = int64_t{pb[i]} - pa[i];
    e2[i] = int64_t{pc[i]} - pa[i];
    mx |= math_detail::abs_u64(e1[i]) | math_detail::abs_u64(e2[i]);
  }
  // Edges (< 2^33) scaled below 2^24 so the cross product (< 2^49) fits int64 with room.
  int sh = 0;
  if constexpr (kCompactCode) {
    sh = bits_beyond(mx, 24);
  } else {
    while ((mx >> sh) >= (uint64_t{1} << 24)) ++sh;
  }
  int32_t u[3], v[3];
  for (int i = 0; i < 3; ++i) u[i] = shifted(e1[i], sh), v[i] = shifted(e2[i], sh);
  int64_t cr[3];
  uint64_t cm = 0;
  for (int i = 0; i < 3; ++i) {  // cr_i = u_j·v_k − u_k·v_j for (i, j, k) a cyclic order
    const int j = i == 2 ? 0 : i + 1, k = j == 2 ? 0 : j + 1;
    cr[i] = mul64_setup(u[j], v[k]) - mul64_setup(u[k], v[j]);
    cm |= math_detail::abs_u64(cr[i]);
  }
  // Then below 2^15, so the normal-matrix products (≤ 2^14 each) stay in 32 bits.
  if (cm == 0) return false;
  int s2 = 0;
  if constexpr (kCompactCode) {
    s2 = bits_beyond(cm, 15);
  } else {
    while ((cm >> s2) >= (uint64_t{1} << 15)) ++s2;
  }
  int32_t m[3];
  for (int i = 0; i < 3; ++i) m[i] = shifted(cr[i], s2);
  int32_t n[3];
  for (int i = 0; i < 3; ++i) n[i] = t.nm[i][0] * m[0] + t.nm[i][1] * m[1] + t.nm[i][2] * m[2];
  return normalize(n[0], n[1], n[2], out);
}

namespace {
// round(a·b / 2^sh) for sh in [1, 62], truncated to int32 (project's ratios and screen
// coordinates fit). Armv6-M: project's one copy of the product and its variable 64-bit shift;
// other cores inline it.
FIXSHADE_V6M_OUTLINE int32_t product_rounded(int32_t a, int32_t b, int sh) {
  return static_cast<int32_t>((mul64_setup(a, b) + (int64_t{1} << (sh - 1))) >> sh);
}
}  // namespace

ScreenVertex project(const VertexTransform& t, const int32_t c[4]) {
  FIXSHADE_ASSERT(c[3] > 0);
  const uint32_t w = static_cast<uint32_t>(c[3]);
  const int s = math_detail::clz32(w);  // ≥ 1
  const int64_t y = recip62(w << s);    // 2^(62 + s)/w, < 2^31
  // x/w in Q(F): x·y / 2^(62 + s − F), rounded.
  const int f = t.ratio_bits;
  const auto ratio = [y, s](int32_t v, int frac) {
    const int sh = 62 - frac - s;  // ≥ 1
    return product_rounded(v, static_cast<int32_t>(y), sh);
  };
  const int32_t rx = ratio(c[0], f), ry = ratio(c[1], f);
  // screen = (1 ± ratio)·W·S/2, rounded: (W·u + 2^(sh−1)) >> sh with u = 2^F ± r (|u| < 2^31)
  // and sh = F + 1 − subpixel_bits. Where sh ≥ 16, from u's 16-bit halves in 32 bits (W ≤ 2^12,
  // so W·u_hi and W·u_lo fit; floor(floor(a/2^16)/2^k) = floor(a/2^(16+k)) keeps it exact).
  const int sh = f + 1 - scanline::kSubpixelBits;
  // Armv6-M: one out-of-line copy for both axes.
  const auto screen = [f, sh](int32_t dim, int32_t r) FIXSHADE_V6M_OUTLINE {
    // Wraps (defined) only where a hostile vertex makes r ≥ 2^31 − 2^F; the clamp below keeps
    // even that result a coordinate.
    const int32_t u = static_cast<int32_t>(static_cast<uint32_t>(r) + (uint32_t{1} << f));
    int32_t v;
    if (sh >= 16) {
      const int32_t hi = dim * (u >> 16);
      const uint32_t lo = static_cast<uint32_t>(dim) * (static_cast<uint32_t>(u) & 0xFFFFu) + (1u << (sh - 1));
      v = (hi + static_cast<int32_t>(lo >> 16)) >> (sh - 16);
    } else {
      v = product_rounded(dim, u, sh);
    }
    return v < -scanline::kMaxCoord ? -scanline::kMaxCoord : (v > scanline::kMaxCoord ? scanline::kMaxCoord : v);
  };
  ScreenVertex out;
  out.x = screen(t.frame_width, rx);
  out.y = screen(t.frame_height, -ry);  // y is flipped
  // depth: u = (z/w + 1)·2^30 ∈ [0, 2^31]; depth·2^F = u·65535 / 2^(31 − F).
  int32_t rz = ratio(c[2], 30);
  rz = rz < -(1 << 30) ? -(1 << 30) : (rz > (1 << 30) ? (1 << 30) : rz);
  const uint32_t u = static_cast<uint32_t>(rz) + (1u << 30);  // rz = 2^30 (the far plane) gives 2^31
  constexpr int kF = BuildPrecision::depth_frac_bits;
  const uint64_t d = ((uint64_t{u} << 16) - u + (uint64_t{1} << (30 - kF))) >> (31 - kF);  // ≤ 65535·2^F
  out.z = static_cast<uint32_t>(d) + (1u << (kF - 1));
  return out;
}

}  // namespace fixshade::internal
