// SPDX-License-Identifier: MIT
// host_sim/html_report.hpp — the HTML page of one fixshade_sim invocation (--html).
//
// One self-contained page, plain HTML, CSS and a little JavaScript written here (no network,
// no framework), laid out for a window 1280 pixels wide:
//   - a summary table, one row per run (scene × shading mode): worst-channel max and per
//     channel mean error in RGB565 LSBs, the shares more than and exactly 1 LSB off, PSNR,
//     ill-conditioned pixels, coverage mismatches, overdraw, status; sorted by clicking a
//     header (again: reversed); each row links to its run;
//   - per run fixed | reference | diff side by side at 1:1, a "swap" button and a "flicker"
//     toggle that alternate the first panel between the fixed frame and the reference, a
//     nearest-neighbour zoom (1×–16×) on click, the features the draws used as short tags
//     explained on hover, links to the overdraw image and the run's JSON report;
//   - a legend of the diff colours, the columns and the feature tags.
// The images are the PNGs fixshade_sim writes (NAME_fixed.png, …), referred to by relative
// paths, so the page works from the file system. Test hooks (ids, data-* attributes) are
// listed in tools/report-page/check.js, which drives the page in headless Chromium.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "render_host.hpp"

namespace fixshade::host {

struct HtmlRun {
  std::string label;                       // NAME[_MODE]: the files are label_fixed.png, label.json, …
  std::string scene;                       // the scene file's stem, as in the table
  const SceneRun* run = nullptr;           // metrics (the frames themselves are not read)
  const nlohmann::json* report = nullptr;  // the run's report (report_json), or null
  bool ok = true;                          // within_bounds
  std::string why;                         // what failed when !ok
};

struct HtmlOptions {
  std::string image_dir = ".";  // the directory of the PNGs and JSON reports, relative to the page
  bool images = true;           // the PNGs were written (fixshade_sim without --no-images)
  bool overdraw = false;        // NAME_overdraw.png were written (--overdraw)
  bool check = false;           // --check: a run over the bounds is a failure, not just "over"
};

// The page as text.
std::string html_report(const std::vector<HtmlRun>& runs, const HtmlOptions& options);

// Writes html_report to path. False with *error naming the path when it cannot be written.
bool write_html_report(const std::string& path, const std::vector<HtmlRun>& runs, const HtmlOptions& options,
                       std::string* error);

}  // namespace fixshade::host
