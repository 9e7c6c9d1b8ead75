// SPDX-License-Identifier: MIT
// A study's own commands: `armbench robustness` (which verdicts survive the scoring choices the
// paper leaves open) and `armbench calibrate` (a nuisance parameter fitted to the paper's
// figure). The CLI parses the options into a request and asks the scenario's study
// (StudyInfo::robustness / ::calibrate) for its procedure: the study checks the scenario and
// the request (InputError, nothing written) and returns what runs once the output is open.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace armbench {

struct RobustnessRequest {
  int seeds = 0;  // replicates; 0: not given (the study's default, or its own draws)
  int jobs = 1;
  bool quiet = false;  // no progress lines on stderr
};

struct CalibrateRequest {
  // Fields fitted: "PATH" (one number) or "PATH[]" (one unknown per joint of a per-joint field)
  std::vector<std::string> parameters{"sensors.position.noise_std"};
  // rms | max (baseline observer, mean over joints) or a metrics.json path; with "[]" appended,
  // each entry (joint) is a target of its own
  std::string statistic = "rms";
  std::string target = "paper";  // paper | a number | NUMBER,NUMBER,... (one per entry)
  double low = 1e-6, high = 1e-2;
  int seeds = 8;
  int table_seeds = 32;  // 0 = no table at the fit
  int jobs = 1;
  bool quiet = false;  // no progress lines on stderr
};

struct StudyCommandResult {
  std::string text;          // report.txt and what is printed
  bool runs_failed = false;  // a run failed: the command exits 3 after writing what it has
};

// Runs the checked procedure; fills `result` (the command's JSON output).
using StudyProcedure = std::function<StudyCommandResult(nlohmann::json& result)>;

}  // namespace armbench
