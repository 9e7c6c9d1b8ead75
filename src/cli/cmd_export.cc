// SPDX-License-Identifier: MIT
// `armbench export RESULT_DIR [-o FILE.csv | -o DIR]`: the inputs an observer computed outside
// armbench needs, one row per physics step of the run: t, q_meas1..n, tau1..n, ref1..n (the
// columns of timeseries.csv of the same names, docs/outputs.md). An ensemble (--seeds) exports
// a directory with one file per replicate, replicate_<k>.csv. Nothing is written on bad input;
// the file or directory appears complete or not at all.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/run_result.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "runner/csv_writer.h"
#include "runner/metrics.h"
#include "runner/output_dir.h"
#include "runner/runner.h"
#include "core/atomic_output.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The exported columns of a run's record, in the documented order.
Record InputColumns(const Record& r) {
  const RecordLayout& L = r.layout;
  const int n = L.n;
  Record out;
  out.layout.n = n;
  std::vector<int> from;
  auto add = [&](const std::string& name, int col) {
    out.layout.names.push_back(name);
    from.push_back(col);
  };
  add("t", L.t);
  for (const auto& [prefix, first] :
       {std::pair<const char*, int>{"q_meas", L.q_meas}, {"tau", L.tau}, {"ref", L.ref}})
    for (int j = 0; j < n; ++j) add(prefix + std::to_string(j + 1), first + j);
  out.layout.cols = static_cast<int>(from.size());
  out.rows = r.rows;
  out.data.resize(static_cast<size_t>(out.rows) * out.layout.cols);
  for (long k = 0; k < r.rows; ++k)
    for (int c = 0; c < out.layout.cols; ++c) out.Row(k)[c] = r.At(k, from[c]);
  return out;
}

// A write error (disk full) is a failed write: exit 3, naming the file as the user sees it
// (the temporary's path replaced by it).
void WriteInputs(const Record& record, const std::string& temp_path, const std::string& shown) {
  try {
    WriteTimeseriesCsv(InputColumns(record), 1, temp_path);
  } catch (const WriteFailed& e) {
    std::string why = e.what();
    for (size_t p; (p = why.find(temp_path)) != std::string::npos;)
      why.replace(p, temp_path.size(), shown);
    throw WriteFailed(why);
  }
}

// Reruns member k and returns its record; its generic metrics go to `metrics`.
Record RerunMember(const RunResult& r, size_t k, json& metrics) {
  PreparedRun run = PrepareRun(MemberScenario(r, k));
  RunOutput o = ExecuteRun(run);
  metrics = ComputeMetrics(run, o.record);
  return std::move(o.record);
}

int ExportOrFail(const ExportArgs& a) {
  const RunResult r = LoadRunResult(a.result_dir);
  const Scenario& s = r.scenario;
  const bool ensemble = s.ensemble;
  std::string target = a.out;
  if (target.empty()) {
    CheckPathComponent(s.name, s.file + ": name");
    target = "results/exports/" + s.name + (ensemble ? "" : ".csv");
  }
  const size_t members = MemberCount(r);
  std::vector<json> metrics(members);
  if (!ensemble) {
    if (std::error_code ec; fs::is_directory(target, ec))
      throw InputError("-o " + target, "", "is a directory; expected a CSV file to write");
    AtomicOutput out(target);
    const Record record = RerunMember(r, 0, metrics[0]);
    CheckRerunReproduces(r, metrics, ObserverIds(s));
    WriteInputs(record, out.temp_path(), target);
    out.Commit();
  } else {
    OutputPolicy policy;
    policy.force = a.force;
    policy.inputs = {s.file, s.model};
    OutputDir out(target, policy);
    for (size_t k = 0; k < members; ++k) {
      const Record record = RerunMember(r, k, metrics[k]);
      WriteInputs(record, out.Path(ReplicateFileName(k)),
                  (fs::path(target) / ReplicateFileName(k)).string());
      if (!a.quiet)
        std::fprintf(stderr, "\rarmbench: export: replicate %zu of %zu", k + 1, members);
    }
    if (!a.quiet) std::fprintf(stderr, "\n");
    CheckRerunReproduces(r, metrics, ObserverIds(s));
    out.Commit();
  }
  if (!a.quiet)
    std::fprintf(stderr, "armbench: exported %s%s to %s\n",
                 ensemble ? (std::to_string(members) + " replicates of ").c_str() : "",
                 r.dir.c_str(), target.c_str());
  return kExitOk;
}

}  // namespace

void AddExportOptions(CLI::App* app, ExportArgs& a) {
  app->add_option("result", a.result_dir, "results directory of one run or of a --seeds ensemble")
      ->required();
  app->add_option("-o,--output", a.out,
                  "CSV file to write (an ensemble: a directory of replicate_<k>.csv); default "
                  "results/exports/<scenario name>[.csv]");
  app->add_flag("--force", a.force, "replace an existing directory that is not an armbench result");
  app->add_flag("--quiet", a.quiet, "no progress messages");
}

int CommandExport(const ExportArgs& a) {
  InstallSignalCleanup();
  try {
    return ExportOrFail(a);
  } catch (const WriteFailed& e) {
    throw RunFailed(e.what());
  }
}

}  // namespace armbench
