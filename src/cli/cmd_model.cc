// SPDX-License-Identifier: MIT
#include "cli/cmd_model.h"

#include <cmath>
#include <cstdio>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "model/arm_model.h"
#include "model/arm_report.h"
#include "model/import/mjcf_import.h"

namespace armbench {
namespace {

ImportOptions ParseImportOptions(const ModelArgs& a) {
  ImportOptions o;
  for (const std::string& t : a.torque_limits) {
    const size_t eq = t.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(t.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || !end || *end || !(v > 0) || !std::isfinite(v))
      throw InputError("command line: --torque-limit " + t +
                       ": expected JOINT=N_m with a positive torque limit, e.g. elbow=28");
    o.torque_limits[t.substr(0, eq)] = v;
  }
  return o;
}

}  // namespace

ModelCommands AddModelCommands(CLI::App& app, ModelArgs& a) {
  ModelCommands c;
  c.model =
      app.add_subcommand("model", "import a robot model (MJCF) or check one: model import|check");
  c.model->require_subcommand(1);
  c.import = c.model->add_subcommand(
      "import", "write a torque-driven copy of a robot model (one motor per arm joint)");
  c.import->add_option("model", a.in, "MJCF file to convert")->required();
  c.import->add_option("-o,--output", a.out, "MJCF file to write")->required();
  c.import->add_option("--torque-limit", a.torque_limits,
                       "JOINT=N_m: the motor's torque limit (repeatable; overrides the model's)");
  c.import->footer(
      "Prints every change, one per line. Refuses (exit 2, one line per reason, nothing\n"
      "written) a branched tree, a floating base and ball joints on the arm. docs/models.md.\n");
  c.check = c.model->add_subcommand(
      "check", "print the chain, backend, collidable pairs and every reason a model is refused");
  c.check->add_option("model", a.check_file, "MJCF file")->required();
  c.check->footer("Exit 0 when armbench can run the model, 2 when not (every reason listed).\n");
  return c;
}

int CommandModelImport(const ModelArgs& a) {
  InstallSignalCleanup();  // an interrupt removes the temporary model
  const ImportResult r = ImportMjcf(a.in, a.out, ParseImportOptions(a));
  if (!r.refusals.empty()) {
    for (const std::string& why : r.refusals)
      std::fprintf(stderr, "armbench: %s: cannot import: %s\n", a.in.c_str(), why.c_str());
    return kExitBadInput;
  }
  // Written beside the output (so relative asset paths resolve as they will), loaded and
  // checked, then renamed: a model that does not load is never left at OUT.
  AtomicOutput out(a.out, AtomicOutput::Temporary::kBesidePath);
  out.Write(r.xml);
  try {
    ResolveArm(LoadMjcf(out.temp_path(), a.in + ": converted model").get(),
               a.in + ": converted model");
  } catch (const InputError& e) {
    std::string why = e.what();
    const size_t at = why.find(out.temp_path());
    if (at != std::string::npos) why.replace(at, out.temp_path().size(), a.out);
    throw InputError(why + " (nothing written)");
  }
  out.Commit();
  for (const std::string& c : r.changes) std::printf("%s\n", c.c_str());
  std::printf("wrote %s (%zu changes); next: armbench model check %s\n", a.out.c_str(),
              r.changes.size(), a.out.c_str());
  return kExitOk;
}

int CommandModelCheck(const ModelArgs& a) {
  MjModelPtr m;
  try {
    m = LoadMjcf(a.check_file, a.check_file);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) +
                     " ('armbench model import' translates what MuJoCo 2.2 cannot read)");
  }
  std::printf("model %s: %d joints, %d actuators, %d bodies\n", a.check_file.c_str(), m->njnt,
              m->nu, m->nbody - 1);
  std::printf("chain:\n");
  for (const std::string& line : DescribeChain(m.get())) std::printf("  %s\n", line.c_str());
  std::printf("dynamics backend: %s\n", DescribeBackend(m.get()).c_str());
  const std::vector<std::string> pairs = CollidablePairs(m.get());
  std::printf("collidable body pairs: %zu%s\n", pairs.size(),
              pairs.empty() ? " (no contacts possible)" : "");
  for (const std::string& p : pairs) std::printf("  %s\n", p.c_str());
  const std::vector<std::string> why = ArmRefusals(m.get());
  if (why.empty()) {
    std::printf("ok: armbench can run this model\n");
    return kExitOk;
  }
  for (const std::string& w : why)
    std::fprintf(stderr, "armbench: %s: %s\n", a.check_file.c_str(), w.c_str());
  return kExitBadInput;
}

}  // namespace armbench
