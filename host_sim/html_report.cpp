// SPDX-License-Identifier: MIT
// host_sim/html_report.cpp — see html_report.hpp.
#include "html_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

namespace fixshade::host {

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// A number for data-v (sorting): finite as is, +inf as a large number.
std::string sort_key(double v) {
  return std::isfinite(v) ? fmt("%.9g", v) : std::string("1e300");
}

std::string db(double v) {
  return std::isfinite(v) ? fmt("%.1f", v) : std::string("&infin;");
}

std::string rgb_ints(int r, int g, int b) {
  return std::to_string(r) + "/" + std::to_string(g) + "/" + std::to_string(b);
}

const char* shading_explained(Shading s) {
  switch (s) {
    case Shading::kFlat:
      return "flat: lit once per triangle, at its centroid with the face normal";
    case Shading::kGouraud:
      return "Gouraud: lit per vertex, colours interpolated across the triangle";
    case Shading::kPhong:
      return "Phong: normals interpolated, lit per pixel";
  }
  return "";
}

// Feature names (feature_names, fixshade/features.hpp) → short tag and explanation. Unknown
// names are shown as they are.
struct FeatureTag {
  const char* name;
  const char* tag;
  const char* meaning;
};
constexpr FeatureTag kFeatureTags[] = {
    {"flat_shading", "flat", "flat shading: lit once per triangle"},
    {"gouraud_shading", "gouraud", "Gouraud shading: lit per vertex, colours interpolated"},
    {"phong_shading", "phong", "Phong shading: normals interpolated, lit per pixel"},
    {"no_depth_test", "no depth", "drawn without the depth test"},
    {"dither", "dither", "4x4 ordered dither before RGB565 rounding"},
    {"specular", "spec", "specular terms (some light with a non-zero s_m s_i)"},
    {"phong_specular", "r.v", "the Phong (r.v)^s specular model (without it Blinn-Phong (n.h)^s)"},
    {"local_viewer", "local", "local viewer: v points to the eye (else v = (0,0,1))"},
    {"point_light", "point", "point or spot lights: the light vector varies over the surface"},
    {"spot_light", "spot", "a spot light's cone and exponent"},
    {"attenuation", "att", "1/(kc + kl d + kq d^2) for some positional light"},
    {"none", "none", "no feature beyond ambient and diffuse lighting with directional lights"},
};

const FeatureTag* find_tag(const std::string& name) {
  for (const FeatureTag& t : kFeatureTags)
    if (name == t.name) return &t;
  return nullptr;
}

std::vector<std::string> split_plus(const std::string& s) {
  std::vector<std::string> v;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t p = s.find('+', start);
    const std::string part = s.substr(start, p == std::string::npos ? std::string::npos : p - start);
    if (!part.empty()) v.push_back(part);
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return v;
}

std::string tags_html(const std::string& names, const char* cls) {
  std::string h;
  for (const std::string& n : split_plus(names)) {
    const FeatureTag* t = find_tag(n);
    h += "<span class=\"" + std::string(cls) + "\" title=\"" + esc(n) + (t ? std::string(": ") + t->meaning : "") +
         "\">" + esc(t ? t->tag : n) + "</span>";
  }
  return h;
}

const char* kStyle = R"CSS(
:root{--bg:#16161a;--panel:#1f1f25;--line:#33333c;--text:#ddd;--dim:#999;--ok:#6c6;--bad:#f66;--warn:#fc6;--link:#9bf}
*{box-sizing:border-box}
body{margin:0;padding:12px 16px;background:var(--bg);color:var(--text);font:13px/1.4 system-ui,sans-serif}
h1{font-size:18px;margin:0 0 4px}
h2{font-size:15px;margin:0}
a{color:var(--link)}
p{margin:4px 0}
.dim{color:var(--dim)}
.ok{color:var(--ok)}
.bad{color:var(--bad)}
.warn{color:var(--warn)}
table.summary{border-collapse:collapse;width:100%;margin:8px 0;font-variant-numeric:tabular-nums}
table.summary th,table.summary td{padding:3px 6px;border-bottom:1px solid var(--line);text-align:right;white-space:nowrap}
table.summary th{cursor:pointer;user-select:none;background:var(--panel);position:sticky;top:0}
table.summary th:first-child,table.summary td:first-child,table.summary th:nth-child(2),table.summary td:nth-child(2),
table.summary td.status,table.summary th.status{text-align:left}
table.summary th[data-dir=asc]::after{content:" \25B2"}
table.summary th[data-dir=desc]::after{content:" \25BC"}
table.summary tbody tr:hover{background:#24242c}
td.status{max-width:260px;overflow:hidden;text-overflow:ellipsis}
.legend{display:flex;flex-wrap:wrap;gap:4px 16px;margin:6px 0 14px;color:var(--dim)}
.sw{display:inline-block;width:11px;height:11px;vertical-align:-1px;margin-right:4px;border:1px solid #555}
.run{background:var(--panel);border:1px solid var(--line);border-radius:6px;padding:8px 10px;margin:0 0 12px}
.run.target{outline:2px solid var(--link)}
.run header{display:flex;flex-wrap:wrap;align-items:baseline;gap:4px 10px}
.mode{font-weight:normal;color:var(--dim)}
.status-badge{padding:0 6px;border-radius:3px;background:#2a3a2a}
.status-badge.bad{background:#4a2525}
.tag{display:inline-block;padding:0 4px;margin:0 2px 0 0;border-radius:3px;background:#2b3350;color:#cdf;font-size:11px}
.tag.ref{background:none;border:1px dashed #555;color:var(--dim)}
.metrics{display:flex;flex-wrap:wrap;gap:2px 14px;margin:4px 0 6px;color:var(--dim);font-variant-numeric:tabular-nums}
.metrics b{color:var(--text);font-weight:normal}
.panels{display:flex;flex-wrap:wrap;gap:10px}
figure{margin:0}
figcaption{display:flex;align-items:center;gap:6px;height:22px;color:var(--dim)}
figcaption .which{color:var(--text);min-width:64px}
img.frame{display:block;image-rendering:pixelated;cursor:zoom-in;background:#000}
button{background:#2b2b34;color:var(--text);border:1px solid #444;border-radius:3px;padding:0 6px;font:inherit;font-size:12px;cursor:pointer}
button[aria-pressed=true]{background:#3b4a7a;border-color:#68c}
#zoom{position:fixed;inset:0;background:rgba(10,10,12,.96);display:none;flex-direction:column;z-index:10}
#zoom.open{display:flex}
#zoom .bar{display:flex;flex-wrap:wrap;align-items:center;gap:6px;padding:8px 12px;border-bottom:1px solid var(--line)}
#zoom .view{flex:1;overflow:auto}
#zoom img{display:block;image-rendering:pixelated;margin:0}
dl.cols{display:grid;grid-template-columns:max-content 1fr;gap:2px 12px;margin:6px 0}
dl.cols dt{color:var(--text)}
dl.cols dd{margin:0;color:var(--dim)}
details{margin:8px 0}
)CSS";

const char* kScript = R"JS(
(function () {
  'use strict';
  // Sorting: click a header; numbers by data-v, text otherwise; again to reverse.
  document.querySelectorAll('table.summary th').forEach(function (th, col) {
    th.addEventListener('click', function () {
      var table = th.closest('table');
      var dir = th.dataset.dir === 'asc' ? 'desc' : 'asc';
      table.querySelectorAll('th').forEach(function (o) { delete o.dataset.dir; });
      th.dataset.dir = dir;
      var rows = Array.prototype.slice.call(table.tBodies[0].rows);
      rows.sort(function (a, b) {
        var x = a.cells[col].dataset.v, y = b.cells[col].dataset.v;
        var r = (x !== undefined && y !== undefined) ? parseFloat(x) - parseFloat(y)
                                                     : a.cells[col].textContent.localeCompare(b.cells[col].textContent);
        return dir === 'asc' ? r : -r;
      });
      rows.forEach(function (r) { table.tBodies[0].appendChild(r); });
    });
  });

  // Swap and flicker: the first panel shows the fixed frame or the reference.
  function show(run, which) {
    var img = run.querySelector('img.swappable');
    if (!img) return;
    img.src = which === 'ref' ? img.dataset.ref : img.dataset.fixed;
    run.dataset.showing = which;
    run.querySelector('.which').textContent = which === 'ref' ? 'reference' : 'fixed';
  }
  function stopFlicker(run) {
    if (run.flickerTimer) { clearInterval(run.flickerTimer); run.flickerTimer = null; }
    var b = run.querySelector('button.flicker');
    if (b) b.setAttribute('aria-pressed', 'false');
  }
  document.querySelectorAll('.run').forEach(function (run) {
    var swap = run.querySelector('button.swap'), flick = run.querySelector('button.flicker');
    if (swap) swap.addEventListener('click', function () {
      stopFlicker(run);
      show(run, run.dataset.showing === 'ref' ? 'fixed' : 'ref');
    });
    if (flick) flick.addEventListener('click', function () {
      if (run.flickerTimer) { stopFlicker(run); show(run, 'fixed'); return; }
      flick.setAttribute('aria-pressed', 'true');
      show(run, 'ref');
      run.flickerTimer = setInterval(function () { show(run, run.dataset.showing === 'ref' ? 'fixed' : 'ref'); }, 400);
    });
  });

  // Zoom: nearest-neighbour, on click; the overlay has the run's images, its own flicker
  // and the zoom factor. Keys: 1 2 3 pick fixed/reference/diff, f flicker, + - zoom, Esc closes.
  var zoom = document.getElementById('zoom'), zimg = zoom.querySelector('img'), view = zoom.querySelector('.view');
  var ztitle = zoom.querySelector('.title'), zfactor = 4, zsrc = {}, zwhich = 'fixed', ztimer = null;
  function zshow(which) {
    if (!zsrc[which]) return;
    zwhich = which;
    zimg.src = zsrc[which];
    zoom.dataset.showing = which;
    zoom.querySelectorAll('button.pick').forEach(function (b) {
      b.setAttribute('aria-pressed', b.dataset.pick === which ? 'true' : 'false');
      b.disabled = !zsrc[b.dataset.pick];
    });
  }
  function zscale(f, cx, cy) {
    var fx = cx === undefined ? 0.5 : cx, fy = cy === undefined ? 0.5 : cy;
    var w = parseInt(zimg.dataset.w, 10), h = parseInt(zimg.dataset.h, 10);
    zfactor = f;
    zimg.style.width = (w * f) + 'px';
    zimg.style.height = (h * f) + 'px';
    zoom.dataset.factor = String(f);
    zoom.querySelectorAll('button.factor').forEach(function (b) {
      b.setAttribute('aria-pressed', parseInt(b.dataset.f, 10) === f ? 'true' : 'false');
    });
    view.scrollLeft = fx * w * f - view.clientWidth / 2;
    view.scrollTop = fy * h * f - view.clientHeight / 2;
  }
  function zstop() {
    if (ztimer) { clearInterval(ztimer); ztimer = null; }
    zoom.querySelector('button.zflicker').setAttribute('aria-pressed', 'false');
  }
  function zopen(srcs, which, title, w, h, fx, fy) {
    zsrc = srcs;
    ztitle.textContent = title;
    zimg.dataset.w = w;
    zimg.dataset.h = h;
    zoom.classList.add('open');
    zshow(which);
    zscale(zfactor, fx, fy);
  }
  function zclose() { zstop(); zoom.classList.remove('open'); }
  document.querySelectorAll('img.frame').forEach(function (img) {
    img.addEventListener('click', function (e) {
      var run = img.closest('.run');
      var r = img.getBoundingClientRect();
      var which = img.dataset.role === 'first' ? (run.dataset.showing || 'fixed') : img.dataset.role;
      zopen({fixed: run.dataset.fixed, ref: run.dataset.ref, diff: run.dataset.diff}, which, run.dataset.title,
            img.naturalWidth, img.naturalHeight, (e.clientX - r.left) / r.width, (e.clientY - r.top) / r.height);
    });
  });
  document.querySelectorAll('a.zoom-link').forEach(function (a) {
    a.addEventListener('click', function (e) {
      e.preventDefault();
      var run = a.closest('.run');
      zopen({overdraw: a.getAttribute('href')}, 'overdraw', run.dataset.title + ' overdraw',
            parseInt(a.dataset.w, 10), parseInt(a.dataset.h, 10));
    });
  });
  zoom.querySelectorAll('button.pick').forEach(function (b) {
    b.addEventListener('click', function () { zstop(); zshow(b.dataset.pick); });
  });
  zoom.querySelectorAll('button.factor').forEach(function (b) {
    b.addEventListener('click', function () { zscale(parseInt(b.dataset.f, 10)); });
  });
  zoom.querySelector('button.zflicker').addEventListener('click', function () {
    if (ztimer) { zstop(); zshow('fixed'); return; }
    if (!zsrc.fixed || !zsrc.ref) return;
    this.setAttribute('aria-pressed', 'true');
    zshow('ref');
    ztimer = setInterval(function () { zshow(zwhich === 'ref' ? 'fixed' : 'ref'); }, 400);
  });
  zoom.querySelector('button.close').addEventListener('click', zclose);
  zimg.addEventListener('mousemove', function (e) {
    var r = zimg.getBoundingClientRect();
    zoom.querySelector('.pos').textContent = 'pixel ' + Math.floor((e.clientX - r.left) / zfactor) + ', ' +
                                             Math.floor((e.clientY - r.top) / zfactor);
  });
  document.addEventListener('keydown', function (e) {
    if (!zoom.classList.contains('open')) return;
    if (e.key === 'Escape') zclose();
    else if (e.key === '1') { zstop(); zshow('fixed'); }
    else if (e.key === '2') { zstop(); zshow('ref'); }
    else if (e.key === '3') { zstop(); zshow('diff'); }
    else if (e.key === 'f') zoom.querySelector('button.zflicker').click();
    else if (e.key === '+' || e.key === '=') zscale(Math.min(16, zfactor * 2));
    else if (e.key === '-') zscale(Math.max(1, zfactor / 2));
  });
  // A run linked from the summary is outlined.
  function mark() {
    document.querySelectorAll('.run.target').forEach(function (r) { r.classList.remove('target'); });
    var t = location.hash && document.getElementById(location.hash.slice(1));
    if (t) t.classList.add('target');
  }
  window.addEventListener('hashchange', mark);
  mark();
})();
)JS";

struct RunView {
  const HtmlRun* r;
  std::string id, base, title, short_title, status_text, status_class;
};

std::string summary_row(const RunView& v) {
  const SceneRun& run = *v.r->run;
  std::string h = "<tr><td><a href=\"#" + v.id + "\" title=\"" + esc(v.title) + "\">" + esc(v.r->scene) +
                  "</a></td><td title=\"" + esc(shading_explained(run.shading)) + "\">" + shading_name(run.shading) +
                  (run.dither ? " +dither" : "") + "</td>";
  if (run.has_reference) {
    const ImageError& e = run.error;
    h += "<td data-v=\"" + std::to_string(e.max_abs) +
         "\" title=\"per channel r/g/b: " + rgb_ints(e.channel[0].max_abs, e.channel[1].max_abs, e.channel[2].max_abs) +
         "\">" + std::to_string(e.max_abs) + " <span class=\"dim\">(" +
         rgb_ints(e.channel[0].max_abs, e.channel[1].max_abs, e.channel[2].max_abs) + ")</span></td>";
    const double mean = (e.channel[0].mean_abs + e.channel[1].mean_abs + e.channel[2].mean_abs) / 3;
    h += "<td data-v=\"" + sort_key(mean) + "\">" + fmt("%.3f", e.channel[0].mean_abs) + "/" +
         fmt("%.3f", e.channel[1].mean_abs) + "/" + fmt("%.3f", e.channel[2].mean_abs) + "</td>";
    h += "<td data-v=\"" + sort_key(e.share_over1) + "\">" + fmt("%.3f", 100 * e.share_over1) + "</td>";
    h += "<td data-v=\"" + sort_key(e.share_eq1) + "\">" + fmt("%.3f", 100 * e.share_eq1) + "</td>";
    h += "<td data-v=\"" + sort_key(e.psnr_native_db) + "\">" + db(e.psnr_native_db) + "</td>";
    h += "<td data-v=\"" + std::to_string(run.ill_conditioned_pixels) + "\">" +
         std::to_string(run.ill_conditioned_pixels) + "</td>";
    h += "<td data-v=\"" + std::to_string(run.coverage_mismatches) + "\">" + std::to_string(run.coverage_mismatches) +
         "</td>";
  } else {
    for (int i = 0; i < 7; ++i) h += "<td data-v=\"-1\" class=\"dim\">-</td>";
  }
  h += "<td data-v=\"" + std::to_string(run.fixed.overdraw_total) + "\">" + std::to_string(run.fixed.overdraw_total) +
       "</td>";
  h += "<td class=\"status " + v.status_class + "\" title=\"" + esc(v.status_text) + "\">" + esc(v.status_text) +
       "</td></tr>\n";
  return h;
}

std::string run_card(const RunView& v, const HtmlOptions& o) {
  const HtmlRun& r = *v.r;
  const SceneRun& run = *r.run;
  const int w = run.fixed.width, hgt = run.fixed.height;
  const std::string fixed = v.base + "_fixed.png", ref = v.base + "_ref.png", diff = v.base + "_diff.png";
  const bool ref_images = o.images && run.has_reference;
  std::string h =
      "<section class=\"run\" id=\"" + v.id + "\" data-title=\"" + esc(v.short_title) + "\" data-showing=\"fixed\"";
  if (o.images) h += " data-fixed=\"" + esc(fixed) + "\"";
  if (ref_images) h += " data-ref=\"" + esc(ref) + "\" data-diff=\"" + esc(diff) + "\"";
  h += ">\n<header><h2>" + esc(r.scene) + " <span class=\"mode\" title=\"" + esc(shading_explained(run.shading)) +
       "\">" + shading_name(run.shading) + (run.dither ? " + dither" : "") + "</span></h2>";
  h += "<span class=\"status-badge " + v.status_class + "\" title=\"" + esc(v.status_text) + "\">" +
       esc(v.status_text) + "</span>";
  h += "<span title=\"the features the library's draws used (union over the draws)\">" +
       tags_html(feature_names(run.features), "tag") + "</span>";
  if (r.report != nullptr) {
    const auto re = r.report->find("reference_features");
    if (re != r.report->end() && re->is_object() && re->contains("names") && (*re)["names"].is_string())
      h += "<span title=\"the lighting features the double reference evaluated\"><span class=\"dim\">ref</span> " +
           tags_html((*re)["names"].get<std::string>(), "tag ref") + "</span>";
  }
  if (o.overdraw && o.images)
    h += "<a class=\"zoom-link overdraw\" href=\"" + esc(v.base + "_overdraw.png") + "\" data-w=\"" +
         std::to_string(w) + "\" data-h=\"" + std::to_string(hgt) +
         "\" title=\"per pixel the largest per-mesh coverage count: black 0, grey 1, yellow 2, red 3 or "
         "more\">overdraw " +
         std::to_string(run.fixed.overdraw_total) + " px</a>";
  if (r.report != nullptr) h += "<a href=\"" + esc(v.base + ".json") + "\" title=\"docs/report-format.md\">report</a>";
  h += "</header>\n";

  if (run.has_reference) {
    const ImageError& e = run.error;
    h += "<div class=\"metrics\"><span>max <b>" +
         rgb_ints(e.channel[0].max_abs, e.channel[1].max_abs, e.channel[2].max_abs) + "</b> LSB</span>";
    h += "<span>mean <b>" + fmt("%.3f", e.channel[0].mean_abs) + "/" + fmt("%.3f", e.channel[1].mean_abs) + "/" +
         fmt("%.3f", e.channel[2].mean_abs) + "</b></span>";
    h += "<span>&gt;1 LSB <b>" + fmt("%.3f", 100 * e.share_over1) + " %</b></span>";
    h += "<span>=1 LSB <b>" + fmt("%.3f", 100 * e.share_eq1) + " %</b></span>";
    h += "<span>PSNR <b>" + db(e.psnr_native_db) + "</b> dB (565), <b>" + db(e.psnr_8bit_db) + "</b> dB (8-bit)</span>";
    h += "<span>compared <b>" + std::to_string(e.pixels_compared) + "</b> px</span>";
    h += "<span title=\"pixels whose exact answer is discontinuous: left out of the bound\">ill-conditioned <b>" +
         std::to_string(run.ill_conditioned_pixels) + "</b>";
    if (run.ill_conditioned_pixels > 0)
      h += " (max incl. them <b>" +
           rgb_ints(run.error_all.channel[0].max_abs, run.error_all.channel[1].max_abs,
                    run.error_all.channel[2].max_abs) +
           "</b>)";
    h += "</span><span>coverage &ne; <b>" + std::to_string(run.coverage_mismatches) + "</b></span></div>\n";
  } else {
    h += "<div class=\"metrics\">rendered without the reference (--no-reference): no error figures</div>\n";
  }

  if (!o.images) {
    h += "<p class=\"dim\">No images: fixshade_sim ran with --no-images.</p>\n</section>\n";
    return h;
  }
  const std::string size = " width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(hgt) + "\"";
  h += "<div class=\"panels\">\n";
  h += "<figure><figcaption><span class=\"which\">fixed</span>";
  if (ref_images)
    h += "<button class=\"swap\" title=\"show the other of fixed and reference in this panel\">swap</button>"
         "<button class=\"flicker\" aria-pressed=\"false\" title=\"alternate fixed and reference every 0.4 s: "
         "differences blink\">flicker</button>";
  h += "</figcaption><img class=\"frame swappable\" data-role=\"first\" data-fixed=\"" + esc(fixed) + "\"" +
       (ref_images ? " data-ref=\"" + esc(ref) + "\"" : std::string()) + " src=\"" + esc(fixed) + "\"" + size +
       " alt=\"the library's frame\"></figure>\n";
  if (ref_images) {
    h += "<figure><figcaption><span class=\"which-static\">reference</span></figcaption><img class=\"frame\" "
         "data-role=\"ref\" src=\"" +
         esc(ref) + "\"" + size + " alt=\"the double reference's frame\"></figure>\n";
    h += "<figure><figcaption><span class=\"which-static\">diff</span><span class=\"dim\">worst channel</span>"
         "</figcaption><img class=\"frame\" data-role=\"diff\" src=\"" +
         esc(diff) + "\"" + size + " alt=\"the worst-channel error per pixel\"></figure>\n";
  }
  h += "</div>\n</section>\n";
  return h;
}

}  // namespace

std::string html_report(const std::vector<HtmlRun>& runs, const HtmlOptions& o) {
  std::vector<RunView> views;
  int n_fail = 0, n_ref = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const HtmlRun& r = runs[i];
    RunView v;
    v.r = &r;
    v.id = "run-" + std::to_string(i + 1);
    v.base = o.image_dir.empty() || o.image_dir == "." ? r.label : o.image_dir + "/" + r.label;
    std::string file;
    if (r.report != nullptr && r.report->contains("scene") && (*r.report)["scene"].contains("file") &&
        (*r.report)["scene"]["file"].is_string())
      file = (*r.report)["scene"]["file"].get<std::string>();
    v.title = r.scene + " (" + (file.empty() ? r.scene : file) + "), " + shading_explained(r.run->shading);
    v.short_title = r.scene + " \xC2\xB7 " + shading_name(r.run->shading);
    if (!r.run->has_reference) {
      v.status_text = "no reference";
      v.status_class = "dim";
    } else if (r.ok) {
      v.status_text = "ok";
      v.status_class = "ok";
      ++n_ref;
    } else {
      v.status_text = (o.check ? "FAIL: " : "over: ") + r.why;
      v.status_class = o.check ? "bad" : "warn";
      ++n_ref;
      ++n_fail;
    }
    views.push_back(v);
  }

  std::string h =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width\">\n"
      "<title>fixshade: fixed point vs double reference</title>\n<style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>fixshade: the fixed-point library against the double reference</h1>\n";
  h += "<p>" + std::to_string(runs.size()) + " runs (scene &times; shading mode); " +
       (n_ref == 0 ? std::string("none compared with the reference")
                   : (n_fail == 0 ? "<span class=\"ok\">all " + std::to_string(n_ref) + " within the bounds</span>"
                                  : "<span class=\"bad\">" + std::to_string(n_fail) + " of " + std::to_string(n_ref) +
                                        " over the bounds</span>")) +
       ". Errors are in native RGB565 LSBs (red and blue 1/31, green 1/63 of full scale) against a double-precision "
       "rendering of the same algorithm, over the pixels either renderer wrote, ill-conditioned pixels left out. "
       "Bounds: 1 LSB (flat, Gouraud), 2 LSB (Phong), 3 LSB (textured), no coverage mismatch. Click a column to sort, "
       "a run to go to "
       "its images, an image to zoom.</p>\n";

  h += "<table class=\"summary\" id=\"summary\"><thead><tr>"
       "<th title=\"the scene file's name\">scene</th>"
       "<th title=\"shading mode: flat (per triangle), gouraud (per vertex), phong (per pixel)\">mode</th>"
       "<th title=\"largest error of any channel, LSB (per channel r/g/b)\">max</th>"
       "<th title=\"mean absolute error per channel r/g/b, LSB (sorted by their average)\">mean r/g/b</th>"
       "<th title=\"share of compared pixels with some channel more than 1 LSB off\">&gt;1 LSB %</th>"
       "<th title=\"share of compared pixels whose worst channel is exactly 1 LSB off\">=1 LSB %</th>"
       "<th title=\"PSNR in dB against the native RGB565 range\">PSNR</th>"
       "<th title=\"pixels left out: depth ties and lighting discontinuities\">ill px</th>"
       "<th title=\"pixels whose coverage differs from an exact rasteriser\">cov &ne;</th>"
       "<th title=\"pixels a mesh covers more than once\">overdraw</th>"
       "<th class=\"status\" title=\"within the bounds, or what failed\">status</th>"
       "</tr></thead><tbody>\n";
  for (const RunView& v : views) h += summary_row(v);
  h += "</tbody></table>\n";

  h += "<div class=\"legend\" id=\"diff-legend\"><span>diff image, worst channel:</span>"
       "<span><i class=\"sw\" style=\"background:#101018\"></i>0 (reference dimmed)</span>"
       "<span><i class=\"sw\" style=\"background:rgb(40,80,255)\"></i>1 LSB</span>"
       "<span><i class=\"sw\" style=\"background:rgb(0,220,220)\"></i>2</span>"
       "<span><i class=\"sw\" style=\"background:rgb(0,200,0)\"></i>3</span>"
       "<span><i class=\"sw\" style=\"background:rgb(255,230,0)\"></i>4&ndash;7</span>"
       "<span><i class=\"sw\" style=\"background:rgb(255,0,0)\"></i>&ge;8</span>"
       "<span><i class=\"sw\" style=\"background:rgb(255,0,255)\"></i>coverage mismatch</span>"
       "<span>images 1:1, 8-bit by bit replication</span></div>\n";

  for (const RunView& v : views) h += run_card(v, o);

  h += "<details id=\"explained\"><summary>What the names mean</summary><dl class=\"cols\">";
  h += "<dt>scene</dt><dd>the scene file's name without .json (docs/scene-format.md)</dd>";
  h += "<dt>flat, gouraud, phong</dt><dd>the shading mode of the run: " +
       std::string(shading_explained(Shading::kFlat)) + "; " + shading_explained(Shading::kGouraud) + "; " +
       shading_explained(Shading::kPhong) + "</dd>";
  for (const FeatureTag& t : kFeatureTags)
    h += "<dt><span class=\"tag\">" + std::string(t.tag) + "</span> " + t.name + "</dt><dd>" + esc(t.meaning) + "</dd>";
  h += "<dt><span class=\"tag ref\">tag</span></dt><dd>a lighting feature the double reference evaluated for "
       "the run (it skips what is exactly zero)</dd>";
  h += "<dt>ill-conditioned</dt><dd>a depth test decided within 2 of 65535 depth units, or lighting within 1/1024 "
       "of a jump of the model (n&middot;l = 0 with specular, a spot's cone edge): left out of the bounds</dd>";
  h += "</dl></details>\n";

  h += "<div id=\"zoom\" role=\"dialog\" aria-label=\"zoom\"><div class=\"bar\"><b class=\"title\"></b>"
       "<button class=\"pick\" data-pick=\"fixed\" title=\"key 1\">fixed</button>"
       "<button class=\"pick\" data-pick=\"ref\" title=\"key 2\">reference</button>"
       "<button class=\"pick\" data-pick=\"diff\" title=\"key 3\">diff</button>"
       "<button class=\"zflicker\" aria-pressed=\"false\" title=\"key f\">flicker</button><span "
       "class=\"dim\">zoom</span>";
  for (int f : {1, 2, 4, 8, 16})
    h += "<button class=\"factor\" data-f=\"" + std::to_string(f) + "\">" + std::to_string(f) + "&times;</button>";
  h += "<button class=\"close\" title=\"Esc\">close</button><span class=\"dim pos\"></span></div><div "
       "class=\"view\"><img alt=\"zoomed\"></div>"
       "</div>\n<script>";
  h += kScript;
  h += "</script>\n</body></html>\n";
  return h;
}

bool write_html_report(const std::string& path, const std::vector<HtmlRun>& runs, const HtmlOptions& options,
                       std::string* error) {
  std::ofstream f(path, std::ios::binary);
  if (f) f << html_report(runs, options);
  if (!f) {
    *error = path + ": cannot write";
    return false;
  }
  return true;
}

}  // namespace fixshade::host
