#include "studies/observer/calibration/calibrate.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "studies/observer/calibration/held_out_table.h"
#include "studies/observer/paper_values.h"

namespace armbench::calibration {
using nlohmann::json;

namespace {

std::string Num(double v) { return Significant(v, 4); }

double MeanOf(const double* row, int n) {
  double sum = 0;
  for (int j = 0; j < n; ++j) sum += row[j];
  return sum / n;
}

}  // namespace

CalibrationPlan PlanCalibration(const Scenario& s, const CalibrateRequest& r) {
  if (!s.variants.is_null() || !s.sweep.is_null())
    throw InputError(s.file + ": calibrate needs a single run (no variants or sweep)");
  CheckParameter(s, r.parameter);

  CalibrationPlan plan;
  FitSpec& spec = plan.spec;
  spec.parameter = r.parameter;
  spec.low = r.low;
  spec.high = r.high;
  spec.seeds = r.seeds;
  spec.first_seed = s.first_seed;
  spec.jobs = r.jobs;
  const bool shorthand = r.statistic == "rms" || r.statistic == "max";
  const bool has_baseline = [&] {
    for (const auto& o : s.observers)
      if (o.id == s.pair_baseline) return true;
    return false;
  }();
  if (shorthand) {
    if (!has_baseline)
      throw InputError(s.file + ": --statistic " + r.statistic + ": no baseline observer '" +
                       s.pair_baseline + "' in the scenario (pair.baseline)");
    spec.statistic = "observers." + s.pair_baseline + ".tau_error_" + r.statistic;
  } else {
    spec.statistic = r.statistic;
  }
  std::string& target_text = plan.target_text;
  if (r.target == "paper") {
    if (!shorthand || s.n != 6)
      throw InputError(
          "--target paper: needs --statistic rms or max on the 6-joint observer "
          "study (the paper's Table 2); give --target NUMBER otherwise");
    spec.target = MeanOf(r.statistic == "rms" ? paper::kRmsLinear : paper::kMaxLinear, 6);
    target_text = "the paper's Table 2 " + r.statistic +
                  " row of the linear observer, mean "
                  "over joints";
  } else {
    size_t used = 0;
    try {
      spec.target = std::stod(r.target, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != r.target.size() || !std::isfinite(spec.target))
      throw InputError("--target " + r.target + ": expected 'paper' or a number");
    target_text = "given on the command line";
  }
  plan.table = r.table_seeds > 0 && s.n == 6 && has_baseline && [&] {
    for (const auto& o : s.observers)
      if (o.id == s.pair_proposed && o.id != s.pair_baseline) return true;
    return false;
  }();
  return plan;
}

std::string RunCalibration(const Scenario& s, const CalibrateRequest& r,
                           const CalibrationPlan& plan, json& result) {
  const FitSpec& spec = plan.spec;
  const std::string& target_text = plan.target_text;
  const FitResult fit = FitParameter(s, spec, [&] {
    if (!r.quiet)
      std::fprintf(stderr, "armbench: calibrate: fitting %s on %d seeds (bracket holds)...\n",
                   r.parameter.c_str(), r.seeds);
  });
  result = json::object();
  result["scenario"] = s.name;
  result["parameter"] = r.parameter;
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
                r.parameter.c_str(), spec.statistic.c_str(), "mean over joints", spec.target,
                target_text.c_str(), Num(spec.low).c_str(), Num(spec.high).c_str(), r.seeds,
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
      r.parameter.c_str(), fit.value, r.seeds,
      fj["ci95"].is_null() ? "(one seed: none)"
                           : ("[" + Num(fj["ci95"][0]) + ", " + Num(fj["ci95"][1]) + "]").c_str(),
      fj["prediction95"].is_null()
          ? "(one seed: none)"
          : ("[" + Num(fj["prediction95"][0]) + ", " + Num(fj["prediction95"][1]) + "]").c_str());
  text += buf;

  if (plan.table) {
    HeldOutSpec hs;
    hs.parameter = r.parameter;
    hs.value = std::stod(Num(fit.value));  // the value a scenario would commit (4 digits)
    hs.seeds = r.table_seeds;
    hs.first_seed = s.first_seed;
    hs.jobs = r.jobs;
    if (!r.quiet)
      std::fprintf(stderr, "armbench: calibrate: Table 2 at %s = %s on %d seeds...\n",
                   r.parameter.c_str(), Num(hs.value).c_str(), hs.seeds);
    json t;
    text += "\n" + HeldOutTable2(s, hs, t);
    result["table2_at_fit"] = t;
  } else if (r.table_seeds > 0) {
    text +=
        "\n(no Table 2 at the fit: it needs the 6-joint observer study with both observers "
        "of pair.baseline / pair.proposed)\n";
  }
  return text;
}

}  // namespace armbench::calibration
