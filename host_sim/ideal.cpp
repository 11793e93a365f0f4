// SPDX-License-Identifier: MIT
// host_sim/ideal.cpp — see ideal.hpp.
#include "ideal.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "host_math.hpp"
#include "raycast.hpp"
#include "ref_lighting.hpp"

namespace fixshade::host {

bool render_ideal(const SceneD& scene, const TraceLog& traces, IdealFrame* out, std::string* error,
                  const ReferenceOptions& options) {
  auto fail = [&](const std::string& what) {
    if (error) *error = scene.source_path + ": ideal reference: " + what;
    return false;
  };
  if (traces.size() != scene.meshes.size()) return fail("trace has a different number of meshes than the scene");
  const int w = scene.width, h = scene.height;
  M4 view, proj;
  if (!reference_camera(scene, options, &view, &proj)) return fail("degenerate camera");
  // Lights in eye space (the snapped scene's are already), and every triangle for the ray casts.
  std::vector<LightD> eye_lights;
  for (const LightD& l : scene.lights) eye_lights.push_back(light_to_eye(l, view));
  std::vector<std::array<V3, 3>> tris;
  for (const MeshD& m : scene.meshes) {
    const M4 mv = view * m.model;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      tris.push_back({transform_point(mv, m.positions[m.indices[t]]),
                      transform_point(mv, m.positions[m.indices[t + 1]]),
                      transform_point(mv, m.positions[m.indices[t + 2]])});
  }
  const Occluders occ(std::move(tris));

  IdealFrame& f = *out;
  f = IdealFrame{};
  f.width = w, f.height = h;
  const size_t npix = static_cast<size_t>(w) * static_cast<size_t>(h);
  f.color.assign(npix, scene.clear_color);
  f.written.assign(npix, 0);
  f.exact.resize(3 * npix);
  for (size_t i = 0; i < npix; ++i) {
    f.exact[3 * i] = (scene.clear_color >> 11 & 31) / 31.0;
    f.exact[3 * i + 1] = (scene.clear_color >> 5 & 63) / 63.0;
    f.exact[3 * i + 2] = (scene.clear_color & 31) / 31.0;
  }
  // The visible fragment per pixel: mesh, eye position and normal.
  struct Frag {
    double depth = 1e300;
    int mesh = -1;
    V3 p{}, n{};
  };
  std::vector<Frag> frag(npix);
  for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const MeshD& mesh = scene.meshes[mi];
    const M4 mv = view * mesh.model;
    const M4 nm = normal_matrix(mv);
    const size_t nv = mesh.positions.size();
    const bool has_normals = mesh.normals.size() == nv && nv > 0;
    std::vector<V3> pe(nv), ne(has_normals ? nv : 0);
    std::vector<std::array<double, 4>> clip(nv);
    for (size_t v = 0; v < nv; ++v) {
      pe[v] = transform_point(mv, mesh.positions[v]);
      transform_point4(proj, pe[v], clip[v].data());
      if (has_normals) ne[v] = normalize(transform_dir(nm, mesh.normals[v]));
    }
    const size_t ntri = mesh.indices.size() / 3;
    for (const TracedTriangle& t : traces[mi]) {
      if (t.source_triangle >= ntri) return fail("traced triangle index out of range in mesh " + mesh.name);
      size_t s[3], o[3];
      for (int j = 0; j < 3; ++j) {
        s[j] = t.source_vertex[j];
        o[j] = mesh.indices[3 * t.source_triangle + static_cast<size_t>(j)];
        if (s[j] >= nv) return fail("traced vertex index out of range in mesh " + mesh.name);
      }
      const V3 fn = normalize(cross(pe[o[1]] - pe[o[0]], pe[o[2]] - pe[o[0]]));
      double depth_k[3];
      V3 pos_k[3], nrm_k[3];
      int64_t xs[3], ys[3];
      for (int k = 0; k < 3; ++k) {
        double c4[4] = {0, 0, 0, 0};
        V3 p{}, n{};
        for (int j = 0; j < 3; ++j) {
          const double wgt = t.bary_q30[k][j] / 1073741824.0;
          for (size_t q = 0; q < 4; ++q) c4[q] += wgt * clip[s[j]][q];
          p = p + wgt * pe[s[j]];
          n = n + wgt * (has_normals ? ne[s[j]] : fn);
        }
        pos_k[k] = p, nrm_k[k] = n;
        depth_k[k] = (c4[2] / c4[3] + 1.0) * 0.5 * 65535.0;
        xs[k] = t.x[k], ys[k] = t.y[k];
      }
      rasterize_exact(xs, ys, w, h, [&](int px, int py, const double* l) {
        const size_t i = static_cast<size_t>(py) * static_cast<size_t>(w) + static_cast<size_t>(px);
        const double d = l[0] * depth_k[0] + l[1] * depth_k[1] + l[2] * depth_k[2];
        if (!(d < frag[i].depth)) return;
        const V3 n = l[0] * nrm_k[0] + l[1] * nrm_k[1] + l[2] * nrm_k[2];
        frag[i] = {d, static_cast<int>(mi), l[0] * pos_k[0] + l[1] * pos_k[1] + l[2] * pos_k[2],
                   dot(n, n) < 1e-4 ? fn : normalize(n)};
      });
    }
  }
  std::vector<RefLighting> lit;
  for (const MeshD& m : scene.meshes) {
    RefLighting r = ref_lighting(scene, eye_lights, m.material);
    r.ideal = true;
    r.occluders = &occ;
    lit.push_back(std::move(r));
  }
  for (size_t i = 0; i < npix; ++i) {
    if (frag[i].mesh < 0) continue;
    const V3 c = ref_shade(lit[static_cast<size_t>(frag[i].mesh)], frag[i].p, frag[i].n);
    f.exact[3 * i] = c.x, f.exact[3 * i + 1] = c.y, f.exact[3 * i + 2] = c.z;
    f.color[i] = static_cast<uint16_t>(quantize_channel(c.x, 31) << 11 | quantize_channel(c.y, 63) << 5 |
                                       quantize_channel(c.z, 31));
    f.written[i] = 1;
  }
  return true;
}

}  // namespace fixshade::host
