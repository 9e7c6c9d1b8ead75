// SPDX-License-Identifier: MIT
#include "cli/help_text.h"

#include <mujoco/mujoco.h>

#include <map>

#include "build_info.h"

namespace armbench {

std::string VersionText() {
  const std::string build = ARMBENCH_BUILD_TYPE;
  return std::string("armbench ") + ARMBENCH_VERSION + "\nMuJoCo " + mj_versionString() +
         " (mj_version() = " + std::to_string(mj_version()) +
         ")\nbuild type: " + (build.empty() ? "none" : build) + "\n";
}

namespace {

const char* kExitCodes =
    "Exit codes: 0 success; 2 bad input (command line, scenario, model: one line on stderr\n"
    "  naming the file, the field and what was expected; nothing is written); 3 the run failed\n"
    "  (NaN/Inf state or a MuJoCo warning) or an output could not be written (disk full: the\n"
    "  file is named); 1 internal error.\n";

std::string Docs() {
  return std::string("Docs: README.md and docs/ in the armbench source tree (") +
         ARMBENCH_SOURCE_DIR +
         "):\n"
         "  docs/scenario.md every scenario field; docs/plugins.md every controller, observer\n"
         "  and reference; docs/outputs.md every output file and CSV column;\n"
         "  docs/metrics.schema.json the JSON Schema of metrics.json.\n";
}

const char* kOutputs =
    "Outputs: in --out DIR (default results/runs/<scenario name>/, relative to the current\n"
    "  directory): timeseries.csv, metrics.json, scenario.json (reruns exactly, also after the\n"
    "  directory is moved: the models it used are copied into DIR/models/), report.txt, and\n"
    "  one subdirectory per variant or sweep combination. A run that fails or is interrupted\n"
    "  leaves no result that looks complete.\n";

const char* kRunExamples =
    "Examples:\n"
    "  armbench run scenarios/er3_table2.json               # Table 2 + claims\n"
    "  armbench run scenarios/arm3_sim2.json --out /tmp/sim2\n"
    "  armbench run scenarios/arm3_sim1.json --set duration=3 --set controller.kp=[12,6,6]\n"
    "  armbench run scenarios/er3_noise_study.json --jobs 2 # a sweep on two threads\n"
    "  armbench run scenarios/er3_table2.json --video er3.mp4 --frame 5 er3.png\n"
    "  armbench run results/runs/er3_table2/scenario.json   # rerun a result exactly\n"
    "  armbench run scenarios/er3_noise_study.json --shard 2/4 --out /tmp/s2  # one slice\n";

const char* kCompareExamples =
    "Examples:\n"
    "  armbench compare scenarios/arm3_all.json --video five.mp4 --size 1280x720\n"
    "  armbench compare scenarios/arm3_sim1.json scenarios/arm3_sim3.json --frame 0.5 both.png\n";

}  // namespace

std::string HelpFooter(const std::string& command) {
  if (command == "run")
    return std::string(kRunExamples) + "\n" + kOutputs + "\n" + kExitCodes + "\n" + Docs();
  if (command == "compare")
    return std::string(
               "compare needs --video FILE or --frame T FILE.png (or both): it exists to render.\n"
               "Each scenario's results go to --out DIR/<scenario name>/.\n\n") +
           kCompareExamples + "\n" + kExitCodes + "\n" + Docs();
  if (command == "validate")
    return std::string(
               "Checks the scenario, every --set override, the model and every plugin's\n"
               "parameters, exactly as run would, and prints one ok line; runs nothing.\n"
               "The in-memory record's size is checked as run with its defaults keeps it (a\n"
               "single run or variant writes its series; sweep children and replicates stream);\n"
               "--video, --no-series and --sweep-series change that and run checks again.\n\n"
               "Example:\n  armbench validate scenarios/arm3_all.json --set duration=3\n\n") +
           kExitCodes + "\n" + Docs();
  if (command == "list")
    return std::string(
               "Examples:\n  armbench list            # plugins and their parameters\n"
               "  armbench list --schema   # every scenario field\n\n") +
           Docs();
  if (command == "export")
    return std::string(
               "Writes the inputs an observer computed elsewhere needs, one row per physics step\n"
               "of the run: t, q_meas1..n, tau1..n, ref1..n (docs/offline-scoring.md). The run is\n"
               "executed again from DIR/scenario.json and must reproduce DIR/metrics.json bit for\n"
               "bit. A --seeds result exports a directory of replicate_<k>.csv.\n\n"
               "Example:\n  armbench export results/runs/er3_table2 -o inputs.csv\n\n") +
           kExitCodes + "\n" + Docs();
  if (command == "score")
    return std::string(
               "Scores an estimate computed elsewhere (CSV: t, tau_hat1..n and optionally\n"
               "qd_hat1..n, one row per exported row) against the run's ground truth with the\n"
               "code that scores a built-in observer: window, lag, Table 2 and its ledger; a\n"
               "--seeds result takes a directory of replicate_<k>.csv and reports intervals and\n"
               "paired differences. Missing or extra columns, a wrong row count, a non-finite\n"
               "cell or another run's time base: one line, exit 2, nothing written.\n\n"
               "Example:\n  armbench score results/runs/er3_table2 --estimates mine.csv --name "
               "mine\n\n") +
           kExitCodes + "\n" + Docs();
  if (command == "merge")
    return std::string(
               "Combines the shard directories of one sweep, variants or ensemble (armbench run\n"
               "SCENARIO --shard K/N --out DIR, K = 1..N) into the result directory a run on one\n"
               "machine writes: the same files and bytes, except how it was made (metrics.json\n"
               "invocation.merged_from, report.txt's merged: line). Shards of different sweeps,\n"
               "a shard given twice or a missing member: one line, exit 2, nothing written.\n"
               "Per-variant timeseries.csv and study files are not kept by shards.\n\n"
               "Example:\n"
               "  for k in 1 2 3 4; do armbench run scenarios/er3_noise_study.json --shard $k/4 "
               "\\\n"
               "    --out /tmp/shard$k; done\n"
               "  armbench merge /tmp/noise /tmp/shard1 /tmp/shard2 /tmp/shard3 /tmp/shard4\n\n") +
           kExitCodes + "\n" + Docs();
  if (command == "check")
    return std::string(
               "Compares RESULT_DIR/metrics.json with a golden file written by --write: every\n"
               "pinned figure within its tolerance, every verdict exactly. A golden file pins one\n"
               "scenario, study and seed count; a result of another is refused, not compared.\n\n"
               "Examples:\n"
               "  armbench run scenarios/arm3_sim1.json --out /tmp/sim1\n"
               "  armbench check /tmp/sim1 --against results/golden/arm3_sim1.json\n"
               "  armbench check /tmp/sim1 --write my_golden.json --about \"sim1 defaults\"\n\n"
               "Exit codes: 0 every pinned figure within tolerance (or --write done); 2 bad input\n"
               "  (no metrics.json, a golden file that is not one, or one of another scenario,\n"
               "  study or seed count: one line); 3 --write could not write the golden file;\n"
               "  4 a figure outside its tolerance or a verdict changed (each listed with its\n"
               "  relative change); 1 internal error.\n\n") +
           Docs();
  if (command == "help") return "Example:\n  armbench help run\n";
  return std::string(
             "Examples:\n"
             "  armbench run scenarios/er3_table2.json           # observer study, Table 2\n"
             "  armbench run scenarios/arm3_all.json             # controller study\n"
             "  armbench run scenarios/arm3_sim1.json --set controller.kp=[12,6,6]\n"
             "  armbench validate my_scenario.json               # check without running\n"
             "  armbench list                                    # what can be plugged in\n"
             "  armbench compare scenarios/arm3_all.json --video five.mp4\n"
             "  armbench help run                                # options of one command\n\n") +
         kOutputs + "\n" + kExitCodes + "\n" + Docs();
}

void TidyHelp(CLI::App* app) {
  static const std::map<std::string, std::string> kValueNames = {
      {"scenario", "FILE.json"},
      {"scenarios", "FILE.json ..."},
      {"--out", "DIR"},
      {"--set", "PATH=JSON"},
      {"--jobs", "N (1-64)"},
      {"--video", "FILE.mp4"},
      {"--fps", "FPS"},
      {"--size", "WxH"},
      {"--camera", "NAME"},
      {"--frame", "T FILE.png"},
      {"command", "COMMAND"},
      {"--seeds", "N (1-100000)"},
      {"--from", "T"},
      {"--to", "T"},
      {"--bins", "N (1-100000)"},
      {"--zoom", "T0 T1"},
      {"--plot-width", "PIXELS (300-8000)"},
      {"dirs", "DIR ..."},
      {"out", "OUT_DIR"},
      {"--shard", "K/N"},
      {"--clip", "FILE.mp4"},
      {"--index", "OUT_DIR"},
      {"result", "DIR"},
      {"--against", "GOLDEN.json"},
      {"--write", "GOLDEN.json"},
      {"--about", "WORDS"},
      {"--parameter", "PATH"},
      {"--statistic", "rms|max|PATH"},
      {"--target", "paper|NUMBER"},
      {"--bracket", "LOW,HIGH"},
      {"--table-seeds", "N (0-100000)"},
      {"model", "FILE.xml"},
      {"--model", "FILE.xml"},
      {"--output", "FILE"},  // init: a scenario; export: a CSV, or a directory of them
      {"--torque-limit", "JOINT=N_m"},
      {"--study", "observer|controller"},
      {"--speed-limit", "RAD_PER_S"},
      {"--estimates", "FILE.csv|DIR"},
      {"--name", "ID"},
      {"--plugin", "LIB.so"},
  };
  app->get_formatter()->column_width(30);
  app->get_formatter()->label("SUBCOMMAND", "COMMAND");
  for (CLI::Option* opt : app->get_options()) {
    const auto& long_names = opt->get_lnames();
    auto it = kValueNames.find(long_names.empty() ? opt->get_name() : "--" + long_names[0]);
    if (it != kValueNames.end()) opt->option_text(it->second);
  }
  for (CLI::App* sub : app->get_subcommands({})) {
    sub->group("Commands");
    TidyHelp(sub);
  }
}

}  // namespace armbench
