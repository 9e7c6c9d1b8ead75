// SPDX-License-Identifier: MIT
// Figures and report.html (armbench plot / --plots): every figure is a valid PNG of the asked
// size and a valid SVG, not blank; the data beside it is the run's (histogram counts sum to the
// scored samples, series equal timeseries.csv); the report opens in headless Chromium without
// errors or missing files, shows every figure, and its numbers equal metrics.json.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "cli_support.h"
#include "controllers/registry.h"
#include "figures/csv_table.h"
#include "figures/palette.h"
#include "figures/result_table.h"
#include "observers/registry.h"

namespace armbench::test_figures {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using testing::ReadFile;
using testing::RunArmbench;
using testing::ScratchDir;

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

Png ReadPng(const std::string& path) {
  Png p;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return p;
  image.format = PNG_FORMAT_RGB;
  p.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, p.rgb.data(), 0, nullptr)) return {};
  p.width = static_cast<int>(image.width);
  p.height = static_cast<int>(image.height);
  return p;
}

// Fraction of pixels that are not the background (the top-left pixel's colour).
double InkFraction(const Png& p) {
  if (p.rgb.empty()) return 0;
  long ink = 0;
  for (size_t i = 0; i + 2 < p.rgb.size(); i += 3)
    ink += p.rgb[i] != p.rgb[0] || p.rgb[i + 1] != p.rgb[1] || p.rgb[i + 2] != p.rgb[2];
  return static_cast<double>(ink) / (p.rgb.size() / 3);
}

json ReadJsonFile(const std::string& path) { return json::parse(ReadFile(path)); }

// Checks every figure of dir/figures/figures.json; returns their stems.
std::set<std::string> CheckFigures(const fs::path& dir, int width) {
  std::set<std::string> stems;
  const json list = ReadJsonFile((dir / "figures" / "figures.json").string());
  EXPECT_FALSE(list.empty());
  for (const auto& f : list) {
    const std::string stem = f["stem"];
    stems.insert(stem);
    const Png png = ReadPng((dir / "figures" / f["png"].get<std::string>()).string());
    EXPECT_EQ(png.width, width) << stem;
    EXPECT_GT(png.height, 200) << stem;
    EXPECT_GT(InkFraction(png), 0.02) << stem << ": blank PNG";
    const std::string svg = ReadFile((dir / "figures" / f["svg"].get<std::string>()).string());
    EXPECT_NE(svg.find("<svg"), std::string::npos) << stem;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << stem;
    EXPECT_NE(svg.find("width=\"" + std::to_string(width)), std::string::npos) << stem;
    EXPECT_GT(std::count(svg.begin(), svg.end(), '\n'), 100) << stem << ": empty SVG";
    EXPECT_TRUE(fs::exists(dir / "figures" / f["script"].get<std::string>())) << stem;
    for (const auto& d : f["data"]) EXPECT_TRUE(fs::exists(dir / "figures" / d.get<std::string>()));
  }
  return stems;
}

// Whitespace-separated data file with a "#" header: rows of numbers.
std::vector<std::vector<double>> ReadDat(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> row;
    std::string cell;
    while (ls >> cell) row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

// The observer study's figures (Fig. 2-4) at 900 px are valid, non-blank PNG and SVG; every
// scored sample lies in exactly one histogram bin per joint and observer, the densities
// integrate to 1 (1e-6), and the zoom data are timeseries.csv's samples.
TEST(Figures, ObserverFiguresAndHistograms) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --set duration=3 --quiet --plots "
      "--plot-width 900 --out " +
      (dir / "er3"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "er3";
  const auto stems = CheckFigures(out, 900);
  for (const char* s :
       {"fig2_torque", "fig2_torque_zoom", "fig3_error_histograms", "fig4_velocity_zoom"})
    EXPECT_TRUE(stems.count(s)) << s;
  // Every scored sample (t >= metrics.from, first row 1: the estimate at row k is scored against
  // the torque of row k - 1) is in exactly one bin, for each joint and observer.
  const auto ts = figures::CsvTable::Read((out / "timeseries.csv").string());
  const json sc = ReadJsonFile((out / "scenario.json").string());
  const long k0 =
      std::max(1L, std::lround(sc["metrics"]["from"].get<double>() / sc["timestep"].get<double>()));
  const double scored = static_cast<double>(ts.rows()) - k0;
  const auto hist = ReadDat((out / "figures" / "fig3_error_histograms.dat").string());
  ASSERT_FALSE(hist.empty());
  const size_t observers = (hist[0].size() - 3) / 2;
  ASSERT_EQ(observers, 3u);
  std::map<int, std::vector<double>> sums;
  for (const auto& row : hist) {
    auto& s = sums[static_cast<int>(row[0])];
    s.resize(observers, 0);
    for (size_t i = 0; i < observers; ++i) s[i] += row[3 + 2 * i];
  }
  ASSERT_EQ(sums.size(), 6u);
  for (const auto& [joint, s] : sums)
    for (size_t i = 0; i < observers; ++i) EXPECT_EQ(s[i], scored) << "joint " << joint;
  // The densities of the bins plus the share of the tail rows (density NaN) make 1.
  double integral = 0;
  for (const auto& row : hist)
    if (row[0] == 1) integral += std::isnan(row[4]) ? row[3] / scored : row[4] * (row[2] - row[1]);
  EXPECT_NEAR(integral, 1.0, 1e-6);
  // The zoom data are the timeseries' samples (every sample, truth lagged by one row).
  const auto zoom = ReadDat((out / "figures" / "fig2_torque_zoom.dat").string());
  ASSERT_FALSE(zoom.empty());
  const auto& t = ts.Col("t");
  const size_t k = static_cast<size_t>(std::lround(zoom[0][0] / sc["timestep"].get<double>()));
  EXPECT_EQ(t[k], zoom[0][0]);
  EXPECT_NEAR(zoom[0][1], ts.Col("tau1")[k - 1], 1e-9 * (1 + std::fabs(zoom[0][1])));
  EXPECT_NEAR(zoom[0][2], ts.Col("linear.tau_hat1")[k], 1e-9 * (1 + std::fabs(zoom[0][2])));
}

// `armbench plot --bins 40 --log-density` redraws the histograms with 40 bins and the two tail
// rows per joint, on a logarithmic density axis.
TEST(Figures, UserBinsAndLogScale) {
  ScratchDir dir;
  ASSERT_EQ(
      RunArmbench("run scenarios/er3_table2.json --set duration=1 --quiet --out " + (dir / "r"))
          .exit_code,
      0);
  const auto r = RunArmbench("plot " + (dir / "r") + " --bins 40 --log-density --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto hist = ReadDat(dir / "r/figures/fig3_error_histograms.dat");
  EXPECT_EQ(hist.size(), 6u * (40 + 2));  // 40 bins and the two tail rows per joint
  EXPECT_NE(ReadFile(dir / "r/figures/fig3_error_histograms.gp").find("set logscale y"),
            std::string::npos);
}

// A clip the page showed stays on it when the figures are redrawn without --clip (while it
// exists), and goes when it is gone.
TEST(Figures, ReplotKeepsTheClip) {
  ScratchDir dir;
  const std::string clip = dir / "clip.mp4";
  auto r =
      RunArmbench("run scenarios/arm3_sim1.json --set duration=0.5 --quiet --size 160x128 --out " +
                  (dir / "r") + " --video " + clip + " --plots");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(ReadFile(dir / "r/report.html").find("<video"), std::string::npos);
  r = RunArmbench("plot " + (dir / "r") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(ReadFile(dir / "r/report.html").find("src=\"../clip.mp4\""), std::string::npos);
  std::filesystem::remove(clip);
  r = RunArmbench("plot " + (dir / "r") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir / "r/report.html").find("<video"), std::string::npos);
}

// The controller study's figures in the paper's layout (errors and torques per controller, and
// the comparison) are valid; the torque figure draws tau_max = 50 and bound (22) = 38.40, and
// its data are timeseries.csv's.
TEST(Figures, ControllerPaperLayout) {
  ScratchDir dir;
  const auto r =
      RunArmbench("run scenarios/arm3_sim1.json --set duration=3 --quiet --out " + (dir / "sim1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p = RunArmbench("plot " + (dir / "sim1") + " --quiet");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto stems = CheckFigures(dir / "sim1", 1200);
  for (const char* s :
       {"sofpd_s_errors", "sofpd_s_torques", "lopd_s_errors", "lopd_s_torques", "comparison"})
    EXPECT_TRUE(stems.count(s)) << s;
  // tau_max and bound (22) are drawn in the torque figure of SOFPD+S.
  const std::string gp = ReadFile(dir / "sim1/figures/sofpd_s_torques.gp");
  EXPECT_NE(gp.find("_{max} = 50"), std::string::npos);
  EXPECT_NE(gp.find("bound (22) = 38.40"), std::string::npos);
  // The series beside the figure are the run's: first row e1 and tau_cmd1 of timeseries.csv.
  const auto ts = figures::CsvTable::Read(dir / "sim1/sofpd_s/timeseries.csv");
  const auto dat = ReadDat(dir / "sim1/figures/sofpd_s.dat");
  EXPECT_NEAR(dat[0][1], ts.Col("e1")[0], 1e-9);
  EXPECT_NEAR(dat[0][7], ts.Col("tau_cmd1")[0], 1e-9 * (1 + std::fabs(dat[0][7])));
}

// The noise sweep of ensembles draws a regime map of 18 cells with a three-valued verdict per
// claim, and the ensemble figure as one figure per joint with every cell in each panel, each
// mean inside its interval, the metric's unit on the axis.
TEST(Figures, SweepRegimeMap) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_noise_study.json --set duration=1 --set ensemble.seeds=2 --jobs 2 "
      "--quiet --plots --out " +
      (dir / "sweep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stems = CheckFigures(dir / "sweep", 1200);
  EXPECT_TRUE(stems.count("regime_map"));
  const auto map = ReadDat(dir / "sweep/figures/regime_map.dat");
  EXPECT_EQ(map.size(), 18u);  // 6 noise levels x 3 mismatches
  // A sweep of ensembles: every cell has a three-valued verdict (1, 0.5 or 0) per claim.
  for (const auto& row : map)
    for (size_t c = 2; c < row.size(); c += 2)
      EXPECT_TRUE(row[c] == 1 || row[c] == 0.5 || row[c] == 0) << row[c];
  // The ensemble figure: 18 cells x 3 observers x 6 joints do not stand apart in one 1200 px
  // panel, so one figure per joint (small multiples) from one data file; in each, every sweep
  // cell in every panel, one panel per metric with its unit on the axis, dots at the means
  // inside their intervals; no scoring-window start.
  EXPECT_FALSE(stems.count("ensemble_intervals"));
  for (int j = 1; j <= 6; ++j)
    ASSERT_TRUE(stems.count("ensemble_intervals_joint" + std::to_string(j))) << j;
  const auto bars = ReadDat(dir / "sweep/figures/ensemble_intervals.dat");
  ASSERT_FALSE(bars.empty());
  std::map<int, std::set<int>> cells_of_panel;  // run slot (rounded x) per panel
  std::map<std::pair<int, int>, int> dots;      // (panel, joint) -> dots
  for (const auto& row : bars) {
    cells_of_panel[static_cast<int>(row[0])].insert(static_cast<int>(std::lround(row[1])));
    ++dots[{static_cast<int>(row[0]), static_cast<int>(row[6])}];
    EXPECT_LE(row[3], row[2]);
    EXPECT_LE(row[2], row[4]);
  }
  EXPECT_EQ(cells_of_panel.size(), 2u);  // the study's headline: Table 2's max and RMS error
  for (const auto& [panel, cells] : cells_of_panel) EXPECT_EQ(cells.size(), 18u) << panel;
  for (const auto& [panel_joint, n] : dots) EXPECT_LE(n, 150) << panel_joint.first;
  const std::string gp = ReadFile(dir / "sweep/figures/ensemble_intervals_joint2.gp");
  EXPECT_NE(gp.find("$7==2"), std::string::npos);
  EXPECT_EQ(gp.find("metrics_from"), std::string::npos);
  EXPECT_NE(gp.find("set ylabel \"tau\\\\_error\\\\_rms [N m]\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("set multiplot layout " + std::to_string(cells_of_panel.size()) + ",1"),
            std::string::npos);
}

// Members of different durations are a legitimate sweep (e.g. how the errors grow with the run's
// length): each runs its own duration, the sweep's summary, figures and page have every member.
TEST(Figures, SweepOverDuration) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --set "
      "'sweep={\"axes\":[{\"name\":\"d\",\"paths\":[\"duration\"],\"values\":[1.5,2]}]}' "
      "--seeds 2 --jobs 2 --quiet --plots --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = figures::CsvTable::Read(dir / "r/summary.csv");
  ASSERT_EQ(summary.rows(), 2u);
  EXPECT_EQ(summary.Col("d"), (std::vector<double>{1.5, 2}));
  const auto stems = CheckFigures(dir / "r", 1200);
  ASSERT_TRUE(stems.count("ensemble_intervals"));
  std::set<int> cells;
  for (const auto& row : ReadDat(dir / "r/figures/ensemble_intervals.dat"))
    cells.insert(static_cast<int>(std::lround(row[1])));
  EXPECT_EQ(cells, (std::set<int>{0, 1}));
  const std::string html = ReadFile(dir / "r/report.html");
  EXPECT_NE(html.find("<th class=\"text\">d</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>1.5</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>2</td>"), std::string::npos);
}

// `armbench plot` on a folder without metrics.json is bad input: exit 2, one line naming it.
TEST(Figures, PlotOfANonResultIsBadInput) {
  ScratchDir dir;
  const auto r = RunArmbench("plot " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("metrics.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// --- report.html in headless Chromium ------------------------------------------------------

const char* kChromium = "/usr/bin/chromium";

std::string Chromium(const ScratchDir& profile, const std::string& args, const std::string& err) {
  return std::string(kChromium) +
         " --headless --no-sandbox --disable-gpu --disable-background-networking "
         "--disable-component-update --disable-sync --no-first-run --enable-logging=stderr --v=0 "
         "--user-data-dir=" +
         profile.path().string() + " " + args + " 2>" + err;
}

// Value at a path like "table2.max_error.linear[0]" or "report.runs.sofpd_s.iae[2]"; a key
// holding dots is quoted: "runs.sopd.figures['setpoint.iae[0]'].mean".
const json* At(const json& root, const std::string& path) { return figures::JsonAt(root, path); }

// The page at 1200 px width has no horizontal scrollbar: a copy of it (beside it, so its
// figures resolve) with a probe script that writes the scrolling element's scrollWidth and
// clientWidth and the elements reaching past it into the DOM (report.html has no script).
void ExpectNoHorizontalOverflow(const fs::path& dir, const ScratchDir& profile,
                                const ScratchDir& io) {
  std::string html = ReadFile(dir / "report.html");
  const size_t end = html.rfind("</body>");
  ASSERT_NE(end, std::string::npos);
  html.insert(end, R"(<script>addEventListener("load", () => {
  const s = document.scrollingElement, wide = [];
  for (const e of document.querySelectorAll("body *"))
    if (e.getBoundingClientRect().right > s.clientWidth + 0.5)
      wide.push(e.tagName + " " + (e.textContent || "").slice(0, 60));
  const p = document.createElement("pre");
  p.id = "probe";
  p.textContent = "WIDTH " + s.scrollWidth + " " + s.clientWidth + " " + wide.slice(0, 5).join(" | ");
  document.body.appendChild(p);
});</script>)");
  const fs::path probe = dir / "overflow_probe.html";
  testing::WriteFile(probe.string(), html);
  ASSERT_EQ(std::system((Chromium(profile,
                                  "--window-size=1200,900 --virtual-time-budget=3000 --dump-dom "
                                  "file://" +
                                      fs::absolute(probe).string(),
                                  io / "err3") +
                         " >" + (io / "probe"))
                            .c_str()),
            0);
  fs::remove(probe);
  const std::string dom = ReadFile(io / "probe");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"(WIDTH (\d+) (\d+)([^<]*))")))
      << "probe did not run";
  EXPECT_LE(std::stoi(m[1].str()), std::stoi(m[2].str()))
      << "horizontal scrollbar at 1200 px; too wide:" << m[3].str();
  EXPECT_GT(std::stoi(m[2].str()), 1000);
}

void CheckReportInChromium(const fs::path& dir) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << "chromium not installed (/usr/bin/chromium): report not opened";
  const fs::path page = dir / "report.html";
  ASSERT_TRUE(fs::exists(page));
  const std::string html = ReadFile(page.string());
  // Every referenced local file exists; nothing is fetched from the network.
  std::regex ref(R"re((?:src|href)="([^"#]+)")re");
  int refs = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator();
       ++it) {
    const std::string target = (*it)[1].str();
    EXPECT_EQ(target.find("://"), std::string::npos) << target;
    EXPECT_TRUE(fs::exists(dir / target)) << "missing resource " << target;
    ++refs;
  }
  EXPECT_GT(refs, 0);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  ScratchDir profile, io;
  const std::string url = "file://" + fs::absolute(page).string();
  ASSERT_EQ(std::system(
                (Chromium(profile, "--dump-dom " + url, io / "err") + " >" + (io / "dom")).c_str()),
            0);
  const std::string dom = ReadFile(io / "dom"), err = ReadFile(io / "err");
  for (const char* bad : {"Uncaught", "ERR_FILE_NOT_FOUND", "Failed to load", "net::ERR"})
    EXPECT_EQ(err.find(bad), std::string::npos) << bad << " in chromium log:\n" << err;
  // Every figure is on the page.
  const json figs = ReadJsonFile((dir / "figures" / "figures.json").string());
  for (const auto& f : figs)
    EXPECT_NE(dom.find("src=\"figures/" + f["svg"].get<std::string>() + "\""), std::string::npos)
        << f["stem"];
  // Every number shown equals metrics.json (4 significant digits).
  const json metrics = ReadJsonFile((dir / "metrics.json").string());
  std::regex cell(R"re(data-json="([^"]+)">([^<]+)<)re");
  int numbers = 0;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), cell); it != std::sregex_iterator();
       ++it) {
    const std::string path = (*it)[1].str();
    const json* v = At(metrics, path);
    ASSERT_NE(v, nullptr) << path;
    ASSERT_TRUE(v->is_number()) << path;
    const double shown = std::strtod((*it)[2].str().c_str(), nullptr), value = v->get<double>();
    // 4 significant digits, as a paper prints them.
    EXPECT_NEAR(shown, value, 5e-4 * std::fabs(value) + 1e-300) << path;
    ++numbers;
  }
  EXPECT_GT(numbers, 20);
  // A screenshot is not blank.
  ASSERT_EQ(
      std::system(Chromium(profile,
                           "--window-size=1280,1600 --screenshot=" + (io / "shot.png") + " " + url,
                           io / "err2")
                      .c_str()),
      0);
  EXPECT_GT(InkFraction(ReadPng(io / "shot.png")), 0.03);
  ExpectNoHorizontalOverflow(dir, profile, io);
  // Provenance renders as text: model_sha256 is "name: hash", not raw JSON.
  const size_t sha = html.find("model_sha256</th>");
  ASSERT_NE(sha, std::string::npos);
  const std::string row = html.substr(sha, html.find("</tr>", sha) - sha);
  EXPECT_EQ(row.find('{'), std::string::npos) << row;
  EXPECT_EQ(row.find("&quot;"), std::string::npos) << row;
  EXPECT_NE(row.find(": <code>"), std::string::npos) << row;
}

// The observer study's page passes CheckReportInChromium, shows the claims ledger and the
// provenance, every column with its unit (rad/s for velocities) and Table 2 once.
TEST(Report, ObserverReportOpensInChromium) {
  ScratchDir dir;
  ASSERT_EQ(RunArmbench("run scenarios/er3_table2.json --set duration=2 --quiet --plots --out " +
                        (dir / "r"))
                .exit_code,
            0);
  CheckReportInChromium(dir / "r");
  const std::string html = ReadFile(dir / "r/report.html");
  EXPECT_NE(html.find("not reproduced"), std::string::npos);  // the claims ledger
  EXPECT_NE(html.find("mujoco_version"), std::string::npos);
  // Every column with its unit: Table 2's velocity columns are rad/s, not the N m of torques.
  EXPECT_NE(html.find("<th>stsmo RMS error [rad/s]</th>"), std::string::npos);
  // Table 2 is shown once, as the study declares it (not again as raw per-quantity rows).
  size_t shown = 0;
  for (size_t at = 0;
       (at = html.find("data-json=\"table2.max_error.linear[0]\"", at)) != std::string::npos; ++at)
    ++shown;
  EXPECT_EQ(shown, 1u);
  EXPECT_NE(html.find(">peak absolute command</td><td class=\"text unit\">N m</td>"),
            std::string::npos);
  EXPECT_NE(html.find(">tau error RMS</td><td class=\"text unit\">N m</td>"), std::string::npos);
}

// The controller study's page passes CheckReportInChromium (files, figures, numbers equal to
// metrics.json, no horizontal scrollbar at 1200 px).
TEST(Report, ControllerReportOpensInChromium) {
  ScratchDir dir;
  ASSERT_EQ(RunArmbench("run scenarios/arm3_sim1.json --set duration=2 --quiet --plots --out " +
                        (dir / "r"))
                .exit_code,
            0);
  CheckReportInChromium(dir / "r");
}

// Five controllers side by side (a variants run): the widest table of any page still fits
// 1200 px, and every number shown is metrics.json's.
TEST(Report, FiveControllerPageInChromium) {
  ScratchDir dir;
  ASSERT_EQ(RunArmbench("run scenarios/arm3_all.json --set duration=1 --quiet --plots --out " +
                        (dir / "r"))
                .exit_code,
            0);
  CheckReportInChromium(dir / "r");
}

// Table 2 over seeds: the page shows the study's tables (mean, interval, paper, paired
// difference, verdict per joint; every number metrics.json's), the paper's claims apart from the
// comparisons of the further observer, and the ensemble figure's panels are Table 2's two
// statistics with their unit.
TEST(Report, ObserverEnsemblePage) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --seeds 3 --set duration=1 --jobs 2 --quiet --plots --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CheckReportInChromium(dir / "r");
  const std::string html = ReadFile(dir / "r/report.html");
  for (const char* t : {"table2_max_error", "table2_rms_error", "table2_velocity"})
    EXPECT_NE(html.find(std::string("id=\"table-") + t + "\""), std::string::npos) << t;
  EXPECT_EQ(html.find("No tables in metrics.json"), std::string::npos);
  EXPECT_NE(html.find("data-json=\"table2_ensemble.max_error.linear[0].ci95[0]\""),
            std::string::npos);
  EXPECT_NE(html.find("data-json=\"table2_ensemble.paper.max_error.baseline[0]\""),
            std::string::npos);
  const size_t ledger = html.find("Claims ledger: the paper's claims"),
               beyond = html.find("Comparisons beyond the paper");
  ASSERT_NE(ledger, std::string::npos);
  ASSERT_NE(beyond, std::string::npos);
  EXPECT_GT(html.find(">momentum.max<"), beyond);
  EXPECT_NE(html.find("intervals are 95 % over the 3 replicates"), std::string::npos);
  const std::string gp = ReadFile(dir / "r/figures/ensemble_intervals.gp");
  EXPECT_NE(gp.find("set multiplot layout 2,1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("tau\\\\_error\\\\_max [N m]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("tau\\\\_error\\\\_rms [N m]"), std::string::npos) << gp;
}

// The collision study over seeds: the page shows its table (mean, interval per observer; every
// number metrics.json's).
TEST(Report, CollisionEnsemblePage) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_collision.json --seeds 2 --set duration=2 --jobs 2 --quiet --plots "
      "--out " +
      (dir / "e"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CheckReportInChromium(dir / "e");
  const std::string html = ReadFile(dir / "e/report.html");
  EXPECT_NE(html.find("id=\"table-collision_ensemble\""), std::string::npos);
  EXPECT_NE(html.find("data-json=\"figures['collision.observers.momentum.detection_rate']"
                      ".ci95[0]\""),
            std::string::npos);
}

// A single collision run's page passes CheckReportInChromium and shows its table and its
// operating curve.
TEST(Report, CollisionRunPage) {
  ScratchDir dir;
  const auto one = RunArmbench(
      "run scenarios/er3_collision.json --set duration=2 --quiet --plots "
      "--out " +
      (dir / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  CheckReportInChromium(dir / "one");
  const std::string html = ReadFile(dir / "one/report.html");
  EXPECT_NE(html.find("id=\"table-collision\""), std::string::npos);
  EXPECT_NE(html.find("collision_operating_curve"), std::string::npos);
}

// The page-number check over the result kind the tests above leave out: the observer study as
// a variants run, each run's Table 2 on the page (with the single runs, the five-controller
// variants, both ensembles and the noise sweep above: every shown number is metrics.json's).
// The controller study has no sweep form (its `accepts` refuses one).
TEST(Report, ObserverVariantsPage) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --set duration=1 --set 'variants=[{\"name\":\"nominal\","
      "\"set\":{}},{\"name\":\"heavier\",\"set\":{\"observers.*.nominal.mass_scale\":1.2}}]' "
      "--jobs 2 --quiet --plots --out " +
      (dir / "v"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CheckReportInChromium(dir / "v");
  const std::string html = ReadFile(dir / "v/report.html");
  for (const char* t : {"table2_nominal", "table2_heavier", "table2_velocity_heavier"})
    EXPECT_NE(html.find(std::string("id=\"table-") + t + "\""), std::string::npos) << t;
}

// The controller draws: the claims' rates with their Wilson intervals and each controller's
// headline metrics on the page; the ensemble figure shows the study's headline metrics (the
// settling time, not the drawn initial error).
TEST(Report, ControllerDrawsPage) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/arm3_random_setpoints.json --set ensemble.setpoints.draws=3 --set "
      "duration=3 --jobs 2 --quiet --plots --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CheckReportInChromium(dir / "r");
  const std::string html = ReadFile(dir / "r/report.html");
  EXPECT_NE(html.find("id=\"table-claims_over_draws\""), std::string::npos);
  EXPECT_NE(html.find("id=\"table-controllers_over_draws\""), std::string::npos);
  EXPECT_NE(html.find("data-json=\"report.claims[0].wilson95[1]\""), std::string::npos);
  const std::string gp = ReadFile(dir / "r/figures/ensemble_intervals.gp");
  EXPECT_NE(gp.find("settling\\\\_time [s]"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("initial\\\\_error"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set multiplot layout 4,1"), std::string::npos) << gp;
}

// A user's own observer: its dots and its key entry in the ensemble figure come from one colour
// lookup (every dot colour is a key colour, no grey dots beside an olive key).
TEST(Figures, UserObserverOneColour) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --seeds 2 --set duration=1 --jobs 2 --set "
      "'observers=[{\"kind\":\"linear\",\"id\":\"linear\"},{\"kind\":\"stsmo\",\"id\":"
      "\"stsmo\"},{\"kind\":\"linear\",\"id\":\"mine\"}]' "
      "--quiet --plots --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string gp = ReadFile(dir / "r/figures/ensemble_intervals.gp");
  std::set<long> keys;
  const std::regex key(R"re(lc rgb "#([0-9A-Fa-f]{6})" title "([^"]+)")re");
  std::map<std::string, long> colour_of;
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), key); it != std::sregex_iterator();
       ++it) {
    keys.insert(std::stol((*it)[1].str(), nullptr, 16));
    colour_of[(*it)[2].str()] = std::stol((*it)[1].str(), nullptr, 16);
  }
  ASSERT_TRUE(colour_of.count("mine")) << gp;
  EXPECT_EQ(colour_of["mine"],
            std::stol(std::string(figures::ColourOf("mine").hex + 1), nullptr, 16));
  std::set<long> dots;
  for (const auto& row : ReadDat(dir / "r/figures/ensemble_intervals.dat"))
    dots.insert(std::lround(row[7]));
  EXPECT_EQ(dots, keys);
}

// A metrics.json lacking most keys still gives a page (exit 0) showing what is there: the
// claim's id and verdict and the invocation with its --set values.
TEST(Report, MissingKeysAreOmittedNotFatal) {
  ScratchDir dir;
  fs::create_directories(dir / "r");
  testing::WriteFile(
      dir / "r/metrics.json",
      R"({"report": {"claims": [{"id": "X1", "verdict": "undecided", "extra": 3}, {"claim": "only text"}]},
                         "invocation": {"argv": ["armbench", "run", "x.json"], "sets": ["a=1"]}})");
  const auto r = RunArmbench("plot " + (dir / "r") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = ReadFile(dir / "r/report.html");
  EXPECT_NE(html.find("X1"), std::string::npos);
  EXPECT_NE(html.find("undecided"), std::string::npos);
  EXPECT_NE(html.find("armbench run x.json"), std::string::npos);
  EXPECT_NE(html.find("a=1"), std::string::npos);
}

// Every registered observer has a colour no other observer has, every controller one no other
// controller has (the two families never share a figure), and the other lines of the observer
// figures (truth, raw and filtered finite difference) differ from every observer's.
TEST(Palette, DistinctPluginColours) {
  std::map<std::string, std::string> observers, controllers;  // colour -> id
  for (const auto& o : ObserverRegistry()) {
    const std::string hex = figures::ColourOf(o.name).hex;
    EXPECT_TRUE(observers.emplace(hex, o.name).second)
        << o.name << " and " << observers[hex] << " share " << hex;
  }
  for (const char* other : {"truth", "fd_raw", "fd_filtered"})
    EXPECT_FALSE(observers.count(figures::ColourOf(other).hex)) << other;
  for (const auto& c : ControllerRegistry()) {
    const std::string hex = figures::ColourOf(c.name).hex;
    EXPECT_TRUE(controllers.emplace(hex, c.name).second)
        << c.name << " and " << controllers[hex] << " share " << hex;
  }
  EXPECT_GE(observers.size(), 3u);
  EXPECT_GE(controllers.size(), 6u);
}

// The controller table: each quantity with its unit, no row repeating the column's name.
TEST(Report, ControllerTableUnits) {
  ScratchDir dir;
  ASSERT_EQ(
      RunArmbench("run scenarios/arm3_sim1.json --set duration=1 --quiet --out " + (dir / "r"))
          .exit_code,
      0);
  ASSERT_EQ(RunArmbench("plot " + (dir / "r") + " --quiet").exit_code, 0);
  const std::string html = ReadFile(dir / "r/report.html");
  const size_t table = html.find("<table class=\"runs\">");
  ASSERT_NE(table, std::string::npos);
  const std::string runs = html.substr(table, html.find("</table>", table) - table);
  EXPECT_NE(runs.find("<th class=\"text\">unit</th>"), std::string::npos);
  EXPECT_EQ(runs.find(">controller</td>"), std::string::npos) << runs;
  EXPECT_NE(runs.find(">IAE</td><td class=\"text unit\">rad s</td>"), std::string::npos) << runs;
  EXPECT_NE(runs.find(">settling time</td><td class=\"text unit\">s</td>"), std::string::npos);
}

// A sweep of ensembles: its page opens cleanly, the table names each cell by its axis values
// and says each claim's verdict in words (no raw JSON), and the ensemble figure is one figure
// per joint, every dot of each in the shared data file.
TEST(Report, SweepReportOpensInChromium) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_noise_study.json --set duration=0.6 --set ensemble.seeds=2 --jobs 2 "
      "--set 'sweep.axes=[{\"name\":\"noise_std\",\"paths\":[\"sensors.position.noise_std\"],"
      "\"values\":[0,0.001]},{\"name\":\"mismatch\",\"paths\":[\"observers.*.nominal.mass_"
      "scale\"],\"values\":[1,1.2]}]' --quiet --plots --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CheckReportInChromium(dir / "r");
  const std::string html = ReadFile(dir / "r/report.html");
  const size_t sweep = html.find("<h3>Sweep");
  ASSERT_NE(sweep, std::string::npos);
  const std::string table = html.substr(sweep, html.find("</table>", sweep) - sweep);
  EXPECT_EQ(table.find("{&quot;"), std::string::npos) << "raw JSON in the table: " << table;
  // The command line on the page pastes into a shell: the JSON of --set in single quotes.
  EXPECT_NE(html.find("--set 'sweep.axes=[{&quot;name&quot;"), std::string::npos);
  EXPECT_NE(html.find("<th class=\"text\">noise_std</th><th class=\"text\">mismatch</th>"),
            std::string::npos);
  EXPECT_NE(html.find("reproduced, <span data-json=\"report.rows[0].T1.counts.undecided\">"),
            std::string::npos);
  EXPECT_NE(html.find("noise_std sets <code>sensors.position.noise_std</code>"), std::string::npos);
  // 4 cells x 3 observers x 6 joints = 72 dots a panel: one figure (SweepRegimeMap: 18 cells,
  // one figure per joint).
  const auto stems = CheckFigures(dir / "r", 1200);
  EXPECT_TRUE(stems.count("ensemble_intervals"));
  EXPECT_FALSE(stems.count("ensemble_intervals_joint1"));
  const std::string gp = ReadFile(dir / "r/figures/ensemble_intervals.gp");
  EXPECT_NE(gp.find("(dots: joints 1-6 of each run, left to right)"), std::string::npos);
  EXPECT_NE(gp.find("with yerrorbars lc rgb variable"), std::string::npos);
}

// results/report/index.html: both studies under their own heading, every link resolving, no
// console errors from file://.
TEST(Report, IndexLinksBothStudies) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium not installed (/usr/bin/chromium)";
  ScratchDir dir, profile, io;
  for (const char* s : {"er3_table2", "arm3_sim1"}) {
    const auto r = RunArmbench(std::string("run scenarios/") + s +
                               ".json --set duration=2 --quiet --plots --out " + (dir / s));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ASSERT_EQ(RunArmbench("plot " + (dir / "er3_table2") + " " + (dir / "arm3_sim1") + " --index " +
                        (dir / "report"))
                .exit_code,
            0);
  const fs::path index = dir / "report/index.html";
  const std::string html = ReadFile(index.string());
  EXPECT_NE(html.find("<h2>Observer study: Table 2"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2>Controller study"), std::string::npos) << html;
  std::regex ref(R"re(href="([^"#]+)")re");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator();
       ++it, ++links)
    EXPECT_TRUE(fs::exists(index.parent_path() / (*it)[1].str())) << (*it)[1].str();
  EXPECT_EQ(links, 2);
  ASSERT_EQ(std::system((Chromium(profile, "--dump-dom file://" + fs::absolute(index).string(),
                                  io / "err") +
                         " >" + (io / "dom"))
                            .c_str()),
            0);
  const std::string err = ReadFile(io / "err");
  for (const char* bad : {"Uncaught", "ERR_FILE_NOT_FOUND", "Failed to load", "net::ERR"})
    EXPECT_EQ(err.find(bad), std::string::npos) << bad << " in chromium log:\n" << err;
  EXPECT_NE(ReadFile(io / "dom").find("arm3_sim1</a>"), std::string::npos);
}

// The index lists a result once however often it is given, says what it is over (seeds or one
// seed) and counts the paper's claims of an ensemble by their three-valued verdicts.
TEST(Report, IndexListsEachResultOnce) {
  ScratchDir dir;
  ASSERT_EQ(RunArmbench("run scenarios/er3_table2.json --seeds 3 --set duration=1 --jobs 2 "
                        "--quiet --plots --out " +
                        (dir / "ens"))
                .exit_code,
            0);
  ASSERT_EQ(RunArmbench("run scenarios/er3_table2.json --set duration=1 --set "
                        "description=one_seed_series --quiet --plots --out " +
                        (dir / "one"))
                .exit_code,
            0);
  ASSERT_EQ(RunArmbench("plot " + (dir / "ens") + " " + (dir / "one") + " " + (dir / "ens") +
                        " --index " + (dir / "report") + " --quiet")
                .exit_code,
            0);
  const std::string html = ReadFile(dir / "report/index.html");
  int links = 0;
  for (size_t at = html.find("href="); at != std::string::npos; at = html.find("href=", at + 1))
    ++links;
  EXPECT_EQ(links, 2) << html;
  const size_t ens = html.find("../ens/report.html"), one = html.find("../one/report.html");
  ASSERT_NE(ens, std::string::npos);
  ASSERT_NE(one, std::string::npos);
  const std::string ens_item = html.substr(ens, html.find("</li>", ens) - ens);
  EXPECT_NE(ens_item.find("(3 seeds; the paper's claims: "), std::string::npos) << ens_item;
  EXPECT_TRUE(ens_item.find("contradicted") != std::string::npos ||
              ens_item.find("undecided") != std::string::npos ||
              ens_item.find("reproduced") != std::string::npos)
      << ens_item;
  EXPECT_EQ(ens_item.find("not reproduced"), std::string::npos) << ens_item;
  const std::string one_item = html.substr(one, html.find("</li>", one) - one);
  EXPECT_NE(one_item.find("(one seed"), std::string::npos) << one_item;
  EXPECT_NE(one_item.find("one_seed_series"), std::string::npos) << one_item;
}

}  // namespace
}  // namespace armbench::test_figures
