// SPDX-License-Identifier: MIT
#include "studies/observer/calibration/calibrate.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "studies/observer/calibration/held_out_table.h"
#include "studies/observer/calibration/vector_calibration.h"
#include "studies/observer/observer_pair.h"
#include "studies/observer/paper_values.h"

namespace armbench::calibration {
using nlohmann::json;

namespace {

double MeanOf(const double* row, int n) {
  double sum = 0;
  for (int j = 0; j < n; ++j) sum += row[j];
  return sum / n;
}

}  // namespace

namespace {

// The numbers of --target NUMBER[,NUMBER...]; InputError unless every entry is a finite number.
std::vector<double> TargetNumbers(const std::string& text) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw InputError("--target " + text +
                       ": expected 'paper', a number or NUMBER,NUMBER,... (one per entry)");
    out.push_back(v);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

bool EndsWithBrackets(const std::string& s) {
  return s.size() > 2 && s.compare(s.size() - 2, 2, "[]") == 0;
}

}  // namespace

CalibrationPlan PlanCalibration(const Scenario& s, const CalibrateRequest& r) {
  if (!s.variants.is_null() || !s.sweep.is_null())
    throw InputError(s.file + ": calibrate needs a single run (no variants or sweep)");
  const bool per_entry = EndsWithBrackets(r.statistic);
  const std::string statistic =
      per_entry ? r.statistic.substr(0, r.statistic.size() - 2) : r.statistic;
  const bool several = r.parameters.size() != 1 || EndsWithBrackets(r.parameters[0]);
  CalibrationPlan plan;
  plan.vector = several || per_entry;
  if (plan.vector)
    plan.vector_spec.unknowns = ExpandUnknowns(s, r.parameters);
  else
    CheckParameter(s, r.parameters[0]);

  FitSpec& spec = plan.spec;
  spec.parameter = r.parameters[0];
  spec.low = r.low;
  spec.high = r.high;
  spec.seeds = r.seeds;
  spec.first_seed = s.first_seed;
  spec.jobs = r.jobs;
  const bool shorthand = statistic == "rms" || statistic == "max";
  const bool has_baseline = [&] {
    for (const auto& o : s.observers)
      if (o.id == SectionOf<ObserverPair>(s).baseline) return true;
    return false;
  }();
  if (shorthand) {
    if (!has_baseline)
      throw InputError(s.file + ": --statistic " + r.statistic + ": no baseline observer '" +
                       SectionOf<ObserverPair>(s).baseline + "' in the scenario (pair.baseline)");
    spec.statistic = "observers." + SectionOf<ObserverPair>(s).baseline + ".tau_error_" + statistic;
  } else {
    spec.statistic = statistic;
  }
  std::vector<double> targets;
  std::string& target_text = plan.target_text;
  if (r.target == "paper") {
    if (!shorthand || s.n != 6)
      throw InputError(
          "--target paper: needs --statistic rms or max (or rms[] / max[]) on the 6-joint "
          "observer study (the paper's Table 2); give --target NUMBER otherwise");
    const double* row = statistic == "rms" ? paper::kRmsLinear : paper::kMaxLinear;
    if (per_entry)
      targets.assign(row, row + 6);
    else
      targets = {MeanOf(row, 6)};
    target_text = "the paper's Table 2 " + statistic + " row of the linear observer" +
                  (per_entry ? ", joint by joint" : ", mean over joints");
  } else {
    targets = TargetNumbers(r.target);
    target_text = "given on the command line";
    if (!per_entry && targets.size() != 1)
      throw InputError("--target " + r.target + ": " + std::to_string(targets.size()) +
                       " values for one statistic (its mean); append [] to --statistic for one "
                       "target per entry");
    if (per_entry && shorthand && static_cast<int>(targets.size()) != s.n)
      throw InputError("--target " + r.target + ": expected " + std::to_string(s.n) +
                       " values (one per joint of the model's " + std::to_string(s.n) + ") for " +
                       r.statistic + ", got " + std::to_string(targets.size()));
  }
  spec.target = targets[0];
  if (plan.vector) {
    VectorFitSpec& v = plan.vector_spec;
    v.statistic = spec.statistic;
    v.per_entry = per_entry;
    v.target = targets;
    v.low = r.low;
    v.high = r.high;
    v.seeds = r.seeds;
    v.first_seed = s.first_seed;
    v.jobs = r.jobs;
    CheckDetermined(s, v);
  }
  const ObserverPair& pair = SectionOf<ObserverPair>(s);
  plan.table = r.table_seeds > 0 && s.n == 6 && has_baseline && [&] {
    for (const auto& o : s.observers)
      if (o.id == pair.proposed && o.id != pair.baseline) return true;
    return false;
  }();
  return plan;
}

void AppendTableAtFit(const Scenario& s, const CalibrateRequest& r, const CalibrationPlan& plan,
                      const Settings& fitted, const std::string& fitted_how, std::string& text,
                      json& result) {
  if (!plan.table) {
    if (r.table_seeds > 0)
      text +=
          "\n(no Table 2 at the fit: it needs the 6-joint observer study with both observers "
          "of pair.baseline / pair.proposed)\n";
    return;
  }
  HeldOutSpec hs;
  hs.settings = fitted;
  hs.fitted_statistic = plan.vector ? plan.vector_spec.statistic : plan.spec.statistic;
  hs.fitted_how = fitted_how;
  hs.seeds = r.table_seeds;
  hs.first_seed = s.first_seed;
  hs.jobs = r.jobs;
  if (!r.quiet)
    std::fprintf(stderr, "armbench: calibrate: Table 2 at %s on %d seeds...\n",
                 SettingsText(hs.settings).c_str(), hs.seeds);
  json table;
  text += "\n" + HeldOutTable2(s, hs, table);
  result["table2_at_fit"] = table;
}

std::string RunCalibration(const Scenario& s, const CalibrateRequest& r,
                           const CalibrationPlan& plan, json& result) {
  if (plan.vector) return RunVectorCalibration(s, r, plan, result);
  const FitSpec& spec = plan.spec;
  const std::string& target_text = plan.target_text;
  const FitResult fit = FitParameter(s, spec, [&] {
    if (!r.quiet)
      std::fprintf(stderr, "armbench: calibrate: fitting %s on %d seeds (bracket holds)...\n",
                   spec.parameter.c_str(), r.seeds);
  });
  result = json::object();
  result["scenario"] = s.name;
  result["parameter"] = spec.parameter;
  result["statistic"] = spec.statistic;
  result["statistic_reduction"] = "mean over its entries (joints)";
  result["target"] = {{"value", spec.target}, {"source", target_text}};
  result["bracket"] = json{r.low, r.high};
  result["method"] =
      "per seed: root of statistic(exp(x)) - target on [log LOW, log HIGH] by Boost.Math "
      "toms748_solve, final bracket width 1e-3 in log space";
  result["fit"] = fit.ToJson();

  std::string text;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "Calibration of %s: %s (%s) = %.4f N m target (%s)\n"
                "bracket [%s, %s], log space, TOMS 748 per seed; %d seeds from %llu\n\n",
                spec.parameter.c_str(), spec.statistic.c_str(), "mean over joints", spec.target,
                target_text.c_str(), ReportNumber(spec.low).c_str(),
                ReportNumber(spec.high).c_str(), r.seeds,
                static_cast<unsigned long long>(spec.first_seed));
  text += buf;
  text += "seed   fitted value   statistic there   runs\n";
  for (const auto& f : fit.seeds) {
    std::snprintf(buf, sizeof(buf), "%-6llu %-14.5g %-17.5f %d\n",
                  static_cast<unsigned long long>(f.seed), f.value, f.statistic, f.runs);
    text += buf;
  }
  const json& fj = result["fit"];
  std::snprintf(
      buf, sizeof(buf),
      "\nfitted %s = %.4g (geometric mean over %d seeds); 95%% CI of it %s; per-seed "
      "95%% prediction interval %s\n",
      spec.parameter.c_str(), fit.value, r.seeds,
      fj["ci95"].is_null()
          ? "(one seed: none)"
          : ("[" + ReportNumber(fj["ci95"][0]) + ", " + ReportNumber(fj["ci95"][1]) + "]").c_str(),
      fj["prediction95"].is_null() ? "(one seed: none)"
                                   : ("[" + ReportNumber(fj["prediction95"][0]) + ", " +
                                      ReportNumber(fj["prediction95"][1]) + "]")
                                         .c_str());
  text += buf;

  AppendTableAtFit(s, r, plan, {{spec.parameter, std::stod(ReportNumber(fit.value))}},
                   "mean over joints", text, result);
  return text;
}

StudyProcedure CalibrateCommand(const Scenario& s, const CalibrateRequest& r) {
  const CalibrationPlan plan = PlanCalibration(s, r);
  return [s, r, plan](nlohmann::json& result) {
    return StudyCommandResult{RunCalibration(s, r, plan, result)};
  };
}

}  // namespace armbench::calibration
