// SPDX-License-Identifier: MIT
// The HTML report (host_sim/html_report.hpp): what the page contains for real runs. The page's
// behaviour in a browser (images load, sorting, swap, flicker, zoom) is checked by
// tools/report-page-test in headless Chromium.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "html_report.hpp"
#include "scene_files.hpp"
#include "scene_load.hpp"

using namespace fixshade::host;

namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

struct Runs {
  std::vector<SceneRun> runs;
  std::vector<nlohmann::json> reports;
};

// benchmark.json in flat and Gouraud with the reference, and once without it.
Runs benchmark_runs() {
  SceneD scene;
  std::string err;
  REQUIRE(load_scene((fixshade::test::scenes_dir() / "benchmark.json").string(), &scene, &err));
  Runs r;
  r.runs.resize(3);
  r.reports.resize(3);
  const Shading modes[3] = {Shading::kFlat, Shading::kGouraud, Shading::kGouraud};
  for (size_t i = 0; i < 3; ++i) {
    SceneD s = scene;
    s.shading = modes[i];
    RunOptions o;
    o.reference = i < 2;
    REQUIRE(run_scene(s, o, &r.runs[i], &err));
    r.reports[i] = report_json(s, r.runs[i]);
  }
  return r;
}

}  // namespace

TEST_CASE("html_report: one summary row and one section per run, images under image_dir, no network") {
  const Runs r = benchmark_runs();
  std::vector<HtmlRun> runs = {{"bench_flat", "bench", &r.runs[0], &r.reports[0], true, ""},
                               {"bench_gouraud", "bench", &r.runs[1], &r.reports[1], false, "max error 2 LSB > 1"},
                               {"bench_noref", "bench", &r.runs[2], &r.reports[2], true, ""}};
  HtmlOptions o;
  o.image_dir = "out";
  o.overdraw = true;
  o.check = true;
  const std::string page = html_report(runs, o);
  CHECK(count(page, "<section class=\"run\"") == 3);
  CHECK(count(page, "<td><a href=\"#run-") == 3);
  for (const char* f : {"out/bench_flat_fixed.png", "out/bench_flat_ref.png", "out/bench_flat_diff.png",
                        "out/bench_flat_overdraw.png", "out/bench_gouraud.json", "out/bench_noref_fixed.png"})
    CHECK_MESSAGE(page.find(std::string("\"") + f + "\"") != std::string::npos, f);
  // Without a reference there is neither a reference nor a diff panel, nor flicker.
  CHECK(page.find("bench_noref_ref.png") == std::string::npos);
  CHECK(count(page, "class=\"flicker\"") == 2);
  CHECK(page.find("FAIL: max error 2 LSB &gt; 1") != std::string::npos);
  CHECK(page.find("no reference") != std::string::npos);
  // Self-contained: no address outside the page's directory.
  CHECK(page.find("http:") == std::string::npos);
  CHECK(page.find("https:") == std::string::npos);
  CHECK(page.find("src=\"/") == std::string::npos);
  // Every feature tag of a run is explained on hover (the legend at the end explains beside).
  const std::string runs_part = page.substr(0, page.find("id=\"explained\""));
  CHECK(count(runs_part, "<span class=\"tag\" title=\"") > 0);
  CHECK(count(runs_part, "<span class=\"tag\" title=\"") == count(runs_part, "<span class=\"tag\""));
}

TEST_CASE("html_report: without --check a run over the bounds is 'over', not a failure") {
  const Runs r = benchmark_runs();
  std::vector<HtmlRun> runs = {{"b", "b", &r.runs[1], &r.reports[1], false, "2 coverage mismatches"}};
  const std::string page = html_report(runs, HtmlOptions{});
  CHECK(page.find("over: 2 coverage mismatches") != std::string::npos);
  CHECK(page.find("FAIL:") == std::string::npos);
  CHECK(page.find("\"b_fixed.png\"") != std::string::npos);  // image_dir "." adds no prefix
  CHECK(page.find("_overdraw.png") == std::string::npos);
}

TEST_CASE("html_report: names are escaped, --no-images leaves the images out") {
  const Runs r = benchmark_runs();
  std::vector<HtmlRun> runs = {{"a", "<b>&\"x\"", &r.runs[0], nullptr, true, ""}};
  HtmlOptions o;
  o.images = false;
  const std::string page = html_report(runs, o);
  CHECK(page.find("<b>&\"x\"") == std::string::npos);
  CHECK(page.find("&lt;b&gt;&amp;&quot;x&quot;") != std::string::npos);
  CHECK(page.find("<img class=\"frame") == std::string::npos);
  CHECK(page.find("--no-images") != std::string::npos);
}

TEST_CASE("html_report: an unwritable path is an error naming it") {
  const Runs r = benchmark_runs();
  std::vector<HtmlRun> runs = {{"a", "a", &r.runs[0], &r.reports[0], true, ""}};
  std::string err;
  CHECK_FALSE(write_html_report("/nonexistent-dir/index.html", runs, HtmlOptions{}, &err));
  CHECK(err.find("/nonexistent-dir/index.html") != std::string::npos);
}
