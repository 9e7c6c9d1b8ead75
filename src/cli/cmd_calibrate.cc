// `armbench calibrate SCENARIO`: fits one nuisance parameter so that a statistic of the
// baseline observer matches a target (the paper's Table 2 row by default), then Table 2 at the
// fitted value with the held-out observer against the paper. Writes calibration.json and
// report.txt into --out (default results/calibration/<scenario name>/); nothing on bad input.
#include <cmath>
#include <cstdio>

#include "calibration/fit.h"
#include "calibration/held_out_table.h"
#include "cli/cmd_calibrate.h"
#include "cli/invocation.h"
#include "core/error.h"
#include "studies/observer/paper_values.h"
#include "runner/output_dir.h"

namespace armbench {
using nlohmann::json;

void AddCalibrateOptions(CLI::App* app, CalibrateArgs& a) {
  app->add_option("scenario", a.common.scenarios, "scenario JSON file (a single run)")
      ->required()
      ->expected(1);
  app->add_option("--parameter", a.parameter,
                  "numeric scenario field to fit, searched in log space (default "
                  "sensors.position.noise_std)");
  app->add_option("--statistic", a.statistic,
                  "rms | max (mean over joints of the baseline observer's torque error) or a "
                  "metrics.json path (a number, or an array: its mean)");
  app->add_option("--target", a.target,
                  "paper (the paper's Table 2 row of the baseline, mean over joints) or a number");
  app->add_option("--bracket", a.bracket,
                  "LOW,HIGH: search interval of the parameter, 0 < LOW < HIGH")
      ->expected(2)
      ->delimiter(',');
  app->add_option("--seeds", a.seeds, "seeds fitted one by one (default 8)")
      ->check(CLI::Range(1, 100000));
  app->add_option("--table-seeds", a.table_seeds,
                  "seeds of Table 2 at the fitted value (default 32; 0 = no table)")
      ->check(CLI::Range(0, 100000));
  app->add_option("--set", a.common.sets, "override a field: PATH=JSON (repeatable)");
  app->add_option("--out", a.common.out,
                  "results directory (default results/calibration/<scenario name>)");
  app->add_option("--jobs", a.common.jobs, "seeds fitted in parallel threads")
      ->check(CLI::Range(1, 64));
  app->add_flag("--quiet", a.common.quiet, "no progress messages");
  app->add_flag("--force", a.common.force, "replace an existing --out that is not a result");
  app->footer(
      "Example:\n"
      "  armbench calibrate scenarios/er3_table2.json --seeds 8 --jobs 2\n"
      "    fits sensors.position.noise_std so that the linear observer's RMS torque error,\n"
      "    mean over joints, equals the paper's (3.631 N m); then Table 2 at the fit over\n"
      "    32 seeds with the STSMO (never fitted) against the paper.\n\n"
      "Exit codes: 0 ok, 2 bad input (unknown parameter or statistic, a bracket that does not\n"
      "contain the target; nothing written), 3 a run failed.\n");
}

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

double MeanOf(const double* row, int n) {
  double sum = 0;
  for (int j = 0; j < n; ++j) sum += row[j];
  return sum / n;
}

}  // namespace

int CommandCalibrate(const CalibrateArgs& a) {
  if (!(a.bracket.size() == 2 && a.bracket[0] > 0 && a.bracket[1] > a.bracket[0] &&
        std::isfinite(a.bracket[1])))
    throw InputError("--bracket: expected LOW,HIGH with 0 < LOW < HIGH");
  Scenario s = LoadScenario(a.common.scenarios.at(0), a.common.sets);
  if (!s.variants.is_null() || !s.sweep.is_null())
    throw InputError(s.file + ": calibrate needs a single run (no variants or sweep)");
  calibration::CheckParameter(s, a.parameter);

  calibration::FitSpec spec;
  spec.parameter = a.parameter;
  spec.low = a.bracket[0];
  spec.high = a.bracket[1];
  spec.seeds = a.seeds;
  spec.first_seed = s.first_seed;
  spec.jobs = a.common.jobs;
  const bool shorthand = a.statistic == "rms" || a.statistic == "max";
  const bool has_baseline = [&] {
    for (const auto& o : s.observers)
      if (o.id == s.pair_baseline) return true;
    return false;
  }();
  if (shorthand) {
    if (!has_baseline)
      throw InputError(s.file + ": --statistic " + a.statistic + ": no baseline observer '" +
                       s.pair_baseline + "' in the scenario (pair.baseline)");
    spec.statistic = "observers." + s.pair_baseline + ".tau_error_" + a.statistic;
  } else {
    spec.statistic = a.statistic;
  }
  std::string target_text;
  if (a.target == "paper") {
    if (!shorthand || s.n != 6)
      throw InputError(
          "--target paper: needs --statistic rms or max on the 6-joint observer "
          "study (the paper's Table 2); give --target NUMBER otherwise");
    spec.target = MeanOf(a.statistic == "rms" ? paper::kRmsLinear : paper::kMaxLinear, 6);
    target_text = "the paper's Table 2 " + a.statistic +
                  " row of the linear observer, mean "
                  "over joints";
  } else {
    size_t used = 0;
    try {
      spec.target = std::stod(a.target, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != a.target.size() || !std::isfinite(spec.target))
      throw InputError("--target " + a.target + ": expected 'paper' or a number");
    target_text = "given on the command line";
  }
  const bool table = a.table_seeds > 0 && s.n == 6 && has_baseline && [&] {
    for (const auto& o : s.observers)
      if (o.id == s.pair_proposed && o.id != s.pair_baseline) return true;
    return false;
  }();

  std::string dir = a.common.out;
  if (dir.empty()) {
    CheckPathComponent(s.name, s.file + ": name");
    dir = "results/calibration/" + s.name;
  }
  OutputPolicy policy;
  policy.force = a.common.force;
  policy.inputs = {s.file, s.model};
  OutputDir out(dir, policy);

  if (!a.common.quiet)
    std::fprintf(stderr, "armbench: calibrate: fitting %s on %d seeds...\n", a.parameter.c_str(),
                 a.seeds);
  const calibration::FitResult fit = calibration::FitParameter(s, spec);
  json result;
  result["scenario"] = s.name;
  result["parameter"] = a.parameter;
  result["statistic"] = spec.statistic;
  result["statistic_reduction"] = "mean over its entries (joints)";
  result["target"] = {{"value", spec.target}, {"source", target_text}};
  result["bracket"] = a.bracket;
  result["method"] =
      "per seed: root of statistic(exp(x)) - target on [log LOW, log HIGH] by Boost.Math "
      "toms748_solve, final bracket width 1e-3 in log space";
  result["fit"] = fit.ToJson();

  std::string text;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "Calibration of %s: %s (%s) = %.4f N m target (%s)\n"
                "bracket [%s, %s], log space, TOMS 748 per seed; %d seeds from %llu\n\n",
                a.parameter.c_str(), spec.statistic.c_str(), "mean over joints", spec.target,
                target_text.c_str(), Num(spec.low).c_str(), Num(spec.high).c_str(), a.seeds,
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
      a.parameter.c_str(), fit.value, a.seeds,
      fj["ci95"].is_null() ? "(one seed: none)"
                           : ("[" + Num(fj["ci95"][0]) + ", " + Num(fj["ci95"][1]) + "]").c_str(),
      fj["prediction95"].is_null()
          ? "(one seed: none)"
          : ("[" + Num(fj["prediction95"][0]) + ", " + Num(fj["prediction95"][1]) + "]").c_str());
  text += buf;

  if (table) {
    calibration::HeldOutSpec hs;
    hs.parameter = a.parameter;
    hs.value = std::stod(Num(fit.value));  // the value a scenario would commit (4 digits)
    hs.seeds = a.table_seeds;
    hs.first_seed = s.first_seed;
    hs.jobs = a.common.jobs;
    if (!a.common.quiet)
      std::fprintf(stderr, "armbench: calibrate: Table 2 at %s = %s on %d seeds...\n",
                   a.parameter.c_str(), Num(hs.value).c_str(), hs.seeds);
    json t;
    text += "\n" + calibration::HeldOutTable2(s, hs, t);
    result["table2_at_fit"] = t;
  } else if (a.table_seeds > 0) {
    text +=
        "\n(no Table 2 at the fit: it needs the 6-joint observer study with both observers "
        "of pair.baseline / pair.proposed)\n";
  }
  result["invocation"] = InvocationJson(a.common);
  out.WriteText("calibration.json", result.dump(2) + "\n");
  out.WriteText("report.txt", InvocationHeader(a.common) + text);
  out.Commit();
  if (!a.common.quiet) std::fprintf(stderr, "armbench: results in %s\n", out.final_dir().c_str());
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

}  // namespace armbench
