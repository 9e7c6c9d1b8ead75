// SPDX-License-Identifier: MIT
#include "cli/study_output.h"

#include <cstdio>

#include "cli/invocation.h"
#include "cli/option_checks.h"
#include "cli/plugin_options.h"
#include "core/error.h"

namespace armbench {

void AddStudyOptions(CLI::App* app, RunArgs& common, const std::string& kind,
                     const std::string& jobs_help) {
  app->add_option("--set", common.sets, "override a field: PATH=JSON (repeatable)");
  AddPluginOption(app, common.plugins);
  app->add_option("--out", common.out,
                  "results directory (default results/" + kind + "/<scenario name>)");
  app->add_option("--jobs", common.jobs, jobs_help)->check(WholeNumberIn(1, 64));
  app->add_flag("--quiet", common.quiet, "no progress messages");
  app->add_flag("--force", common.force, "replace an existing --out that is not a result");
}

std::unique_ptr<OutputDir> OpenStudyOutput(const RunArgs& common, const Scenario& s,
                                           const std::string& kind) {
  std::string dir = common.out;
  if (dir.empty()) {
    CheckPathComponent(s.name, s.file + ": name");
    dir = "results/" + kind + "/" + s.name;
  }
  OutputPolicy policy;
  policy.force = common.force;
  policy.inputs = {s.file, s.model};
  return std::make_unique<OutputDir>(dir, policy);
}

int FinishStudyOutput(OutputDir& out, const RunArgs& common, const std::string& doc_name,
                      nlohmann::json& doc, const std::string& text) {
  doc["invocation"] = InvocationJson(common);
  out.WriteText(doc_name, doc.dump(2) + "\n");
  out.WriteText("report.txt", InvocationHeader(common) + text);
  out.Commit();
  if (!common.quiet) std::fprintf(stderr, "armbench: results in %s\n", out.final_dir().c_str());
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

}  // namespace armbench
