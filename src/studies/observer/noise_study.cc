// SPDX-License-Identifier: MIT
// A sweep run as an ensemble (the noise study): one row per cell with, for each claim judged
// joint by joint over the cell's replicates (T1, T2, T4), the joints reproduced / undecided /
// contradicted, and the mean over joints of each observer's torque errors. summary.csv has
// numeric columns only besides the axis labels.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/number_text.h"
#include "studies/ensemble_summary.h"
#include "studies/observer/mismatch_note.h"
#include "studies/observer/observer_study.h"
#include "studies/study.h"
#include "studies/sweep_summary.h"

namespace armbench {
using nlohmann::json;

namespace {

double MeanOverJoints(const json& cells) {
  double s = 0;
  for (const auto& c : cells) s += c["mean"].get<double>();
  return cells.empty() ? 0 : s / cells.size();
}

// Every observer of any cell, first seen first: a sweep may give cells different observers.
std::vector<std::string> ObserverIdsOfCells(const std::vector<EnsembleRun>& runs) {
  std::vector<std::string> ids;
  for (const auto& r : runs)
    for (const auto& o : r.scenario.observers)
      if (std::find(ids.begin(), ids.end(), o.id) == ids.end()) ids.push_back(o.id);
  return ids;
}

const char* const kCellClaims[] = {"T1", "T2", "T4"};

// summary.csv's header line and the text table's.
void SweepHeads(const Scenario& parent, const std::vector<std::string>& axes,
                const std::vector<std::string>& ids, std::ostringstream& csv, std::string& text) {
  for (const auto& a : axes) csv << a << ",";
  csv << "replicates,identical_replicates";
  for (const auto& id : ids)
    csv << "," << id << ".tau_error_max_mean," << id << ".tau_error_rms_mean";
  for (const char* c : kCellClaims)
    csv << "," << c << "_reproduced," << c << "_undecided," << c << "_contradicted";
  csv << "\n";
  text = "\nSweep " + parent.name + " over replicates: per cell and claim, joints " +
         "reproduced/undecided/contradicted (r/u/c, of " + std::to_string(parent.n) + ")\n";
  char buf[256];
  for (const auto& a : axes) {
    std::snprintf(buf, sizeof(buf), "%-11s", a.c_str());
    text += buf;
  }
  for (const auto& id : ids) {
    std::snprintf(buf, sizeof(buf), " %-19s", (id + " max/rms").c_str());
    text += buf;
  }
  text += "  T1 r/u/c  T2 r/u/c  T4 r/u/c\n";
}

// A cell's Table 2 over its replicates: each observer's mean errors over joints, then the joint
// counts of T1, T2 and T4 (into the row of the report too).
void CellTable2(const json& t, const std::vector<std::string>& ids, json& row,
                std::ostringstream& csv, std::string& text) {
  char buf[256];
  for (const auto& id : ids) {
    if (!t["max_error"].contains(id) || !t["rms_error"].contains(id)) {  // not in this cell
      std::snprintf(buf, sizeof(buf), " %-19s", "-");
      text += buf;
      csv << ",,";
      continue;
    }
    const double mx = MeanOverJoints(t["max_error"][id]), rm = MeanOverJoints(t["rms_error"][id]);
    std::snprintf(buf, sizeof(buf), " %s / %s", ReadableNumber("%8.3f", mx).c_str(),
                  ReadableNumber("%-8.3f", rm).c_str());
    text += buf;
    std::snprintf(buf, sizeof(buf), ",%.17g,%.17g", mx, rm);
    csv << buf;
  }
  text += " ";
  for (const auto& c : t["claims"]) {
    const std::string id = c["id"];
    if (id != "T1" && id != "T2" && id != "T4") continue;
    const json& k = c["counts"];
    const bool point = k.contains("point_estimates");
    std::snprintf(buf, sizeof(buf), point ? "  %d/%d/%d pt" : "  %d/%d/%d   ",
                  k["reproduced"].get<int>(), k["undecided"].get<int>(),
                  k["contradicted"].get<int>());
    text += buf;
    csv << "," << k["reproduced"].get<int>() << "," << k["undecided"].get<int>() << ","
        << k["contradicted"].get<int>();
    row[id] = {{"verdict", c["verdict"]}, {"counts", k}};
  }
}

// One cell's row of the report, of summary.csv and of the text table; sets `identical` when
// its replicates are one run repeated.
json SweepCellRow(const EnsembleRun& r, const json& m, const std::vector<std::string>& axes,
                  const std::vector<std::string>& ids, std::ostringstream& csv, std::string& text,
                  bool& any_identical) {
  char buf[256];
  json row{{"axes", r.spec.axis_values}};
  for (const auto& a : axes) {
    const std::string v = r.spec.axis_values[a].get<std::string>();
    std::snprintf(buf, sizeof(buf), "%-11s", v.c_str());
    text += buf;
    csv << v << ",";
  }
  if (!m.contains("table2_ensemble")) {
    text += " (no Table 2: the pair is missing or every replicate failed)\n";
    csv << "0\n";
    return row;
  }
  const json& t = m["table2_ensemble"];
  const bool identical = AllReplicatesIdentical(r);  // one run repeated: point estimates
  any_identical |= identical;
  csv << t["replicates"].get<size_t>() << "," << (identical ? 1 : 0);
  if (identical) row["identical_replicates"] = 1;  // a number: booleans are claims to figures
  CellTable2(t, ids, row, csv, text);
  csv << "\n";
  text += "\n";
  return row;
}

}  // namespace

std::string NoiseStudyEnsembleReport(const Scenario& parent, const EnsembleResult& e, json& metrics,
                                     ResultTree& out) {
  if (parent.sweep.is_null()) return "";
  const std::vector<EnsembleRun>& runs = e.runs;
  const json& per_run = metrics["runs"];
  json report;
  std::vector<std::string> axes;
  for (const auto& a : parent.sweep["axes"]) axes.push_back(a["name"]);
  std::ostringstream csv;  // a file of the result tree (runner/result_tree.h)
  const std::vector<std::string> ids = ObserverIdsOfCells(runs);
  std::string text;
  SweepHeads(parent, axes, ids, csv, text);
  json rows = json::array();
  bool any_identical = false;
  for (const auto& r : runs)
    rows.push_back(SweepCellRow(r, per_run[r.spec.label], axes, ids, csv, text, any_identical));
  text +=
      "(T1/T2: sliding-mode max/RMS torque error below the linear one; T4: STSMO velocity "
      "smoother than\n the finite difference; verdicts from 95% intervals of the paired "
      "difference over the cell's replicates)\n";
  if (any_identical)
    text +=
        "pt: POINT ESTIMATE. The cell's replicates are bit-identical (sensor noise 0 and no "
        "initial.perturbation:\n every seed is the same run), so its figures are ONE run, "
        "not a mean over independent replicates, and\n its r/u/c only count the side that one "
        "run lies on: no interval, no verdict (round-off can move it).\n";
  text += RealisedMismatchNote(runs);
  report["rows"] = rows;
  metrics["report"] = report;
  out.Add("summary.csv", csv.str());
  return text;
}

namespace {

// report "sweep" reads a sweep (each cell one run, or an ensemble of replicates).
void AcceptsSweep(const Scenario& s, const std::string& file) {
  const bool single = s.variants.is_null() && s.sweep.is_null();
  if (s.sweep.is_null())
    throw InputError(file, "report",
                     "sweep needs a sweep (sweep.axes); this scenario has " +
                         std::string(single ? "a single run" : "variants") +
                         "; use report none, or controller_study for variants");
}

PostRunHook Table2Analysis(const Scenario&) { return Table2Hook(); }

void RegimeMap(const std::string& dir, const json& metrics, const figures::FigureOptions& o,
               figures::FigureSet& set) {
  const json report = metrics.value("report", json::object());
  if (report.contains("rows")) figures::AddSweepFigures(dir, o, set);
}

}  // namespace

const StudyInfo& NoiseStudyInfo() {
  static const StudyInfo info{
      "sweep",
      "observer study over a sweep (the noise study): per cell the torque errors and claims "
      "T1, T2, T4",
      &AcceptsSweep,
      "none",
      &Table2Analysis,
      &SweepSummary,
      &Table2EnsembleRun,
      &NoiseStudyEnsembleReport,
      &RegimeMap,
      &ObserverStudyUnits,
      nullptr,  // its cells' rows are the sweep table of every sweep
      {"scenarios/er3_noise_study.json"},
      {},
      ObserverHeadline(),
      "Observer study: where the claims hold (noise x mismatch sweep)"};
  return info;
}

}  // namespace armbench
