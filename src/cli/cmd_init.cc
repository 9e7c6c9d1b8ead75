// SPDX-License-Identifier: MIT
#include "cli/cmd_init.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "studies/arm_sizing.h"
#include "studies/study.h"

namespace armbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The studies that declare a starting scenario (StudyInfo::init), in table order.
std::vector<const StudyInfo*> InitStudies() {
  std::vector<const StudyInfo*> v;
  for (const StudyInfo& s : StudyRegistry())
    if (s.init.choice && s.init.scenario) v.push_back(&s);
  return v;
}

}  // namespace

CLI::App* AddInitCommand(CLI::App& app, InitArgs& a) {
  CLI::App* init = app.add_subcommand("init", "write a starting scenario for an arm model");
  init->add_option("--model", a.model, "MJCF of the arm (armbench model check passes)")->required();
  std::vector<std::string> choices;
  std::string which;
  for (const StudyInfo* s : InitStudies()) {
    choices.push_back(s->init.choice);
    which += std::string(which.empty() ? "" : "; ") + s->init.choice + ": " + s->summary;
  }
  if (a.study.empty() && !choices.empty()) a.study = choices.front();
  init->add_option("--study", a.study, "the study to start (" + which + ")")
      ->capture_default_str()
      ->check(CLI::IsMember(choices));
  init->add_option("-o,--output", a.out, "scenario file to write; default <model>_<study>.json");
  init->add_option("--speed-limit", a.speed_limit,
                   "peak joint speed of the excitation trajectory [rad/s]")
      ->check(CLI::PositiveNumber);
  init->footer(
      "The reference is sized to each joint's range (see docs/models.md), the gains to its\n"
      "torque limit. A starting point: read it, tune it, then armbench validate / run it.\n");
  return init;
}

int CommandInit(const InitArgs& a) {
  InstallSignalCleanup();  // an interrupt removes the temporary scenario
  MjModelPtr m = LoadMjcf(a.model, "--model");
  const ArmLayout layout = ResolveArm(m.get(), "--model " + a.model);
  const ArmEnvelope env = EnvelopeAroundHome(m.get(), layout, kInitExcursion);
  const std::string stem = fs::path(a.model).stem().string();
  const std::string out = a.out.empty() ? stem + "_" + a.study + ".json" : a.out;
  std::error_code ec;
  if (fs::exists(out, ec)) throw InputError(out + ": exists; give another -o or remove it");
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError("-o " + out + ": cannot write: " + ec.message());
  const fs::path out_dir = fs::absolute(out).parent_path();
  const std::string model_path =
      fs::absolute(a.model).lexically_normal().lexically_relative(out_dir).generic_string();
  json s = {{"name", stem + "_" + a.study}, {"model", model_path}, {"seed", 1}};
  for (const StudyInfo* study : InitStudies())
    if (a.study == study->init.choice)
      s.update(study->init.scenario(InitArm{stem, layout, env, a.speed_limit}));
  WriteFileAtomically(out, s.dump(2) + "\n");
  std::printf("wrote %s (%s study, %d joints); next: armbench validate %s\n", out.c_str(),
              a.study.c_str(), layout.n, out.c_str());
  return kExitOk;
}

}  // namespace armbench
