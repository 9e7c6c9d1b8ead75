// SPDX-License-Identifier: MIT
// armbench._core: the extension behind the Python package (python/armbench/). `run` is the
// CLI's `armbench run` (cli/cmd_run.cc) called in process with a catalog that adds the Python
// classes (python_kinds.h); errors come back as (status, message) and the package raises
// armbench.InputError / armbench.RunFailed with the CLI's one line.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "build_info.h"
#include "cli/commands.h"
#include "cli/help_text.h"
#include "cli/shipped_scenarios.h"
#include "core/error.h"
#include "core/mujoco_hooks.h"
#include "nominal_dynamics_py.h"
#include "plugin_host/catalog.h"
#include "python_kinds.h"
#include "studies/study.h"

namespace py = pybind11;

namespace armbench::python {
namespace {

// The registered studies with the built-in kinds, plus the Python classes when there are any.
std::shared_ptr<const StudyCatalog> CatalogWith(const py::list& classes) {
  if (classes.empty()) return RegisteredStudyCatalog();
  auto catalog = std::make_shared<StudyCatalog>(*RegisteredStudyCatalog());
  catalog->plugins = PluginCatalog::WithLibrary(PluginCatalog::Builtins(), PythonLibrary(classes),
                                                "plugins=");
  return catalog;
}

// `armbench run` blocks the termination signals on its thread for its cleanup thread
// (core/temp_registry.h); the interpreter's thread gets its mask back, so Ctrl-C still reaches
// Python after a run.
class SignalMaskGuard {
 public:
  SignalMaskGuard() { pthread_sigmask(SIG_SETMASK, nullptr, &saved_); }
  ~SignalMaskGuard() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

 private:
  sigset_t saved_;
};

py::tuple Run(const std::string& scenario, const std::vector<std::string>& sets, int seeds,
              int jobs, const std::string& out, bool force, bool quiet, bool no_series, bool plots,
              const py::list& classes, const std::vector<std::string>& argv) {
  RunArgs a;
  a.scenarios = {ShippedScenarioPath(scenario)};
  a.sets = sets;
  a.seeds = seeds;
  a.jobs = jobs;
  a.out = out;
  a.force = force;
  a.quiet = quiet;
  a.no_series = no_series;
  a.plots = plots;
  a.report_to_stdout = false;
  a.argv = argv;
  std::error_code ec;
  a.cwd = std::filesystem::current_path(ec).string();
  try {
    a.catalog = CatalogWith(classes);
    int code = kExitOk;
    {
      SignalMaskGuard mask;
      // Python plugins take the GIL back for each call, on whichever run thread calls them.
      py::gil_scoped_release release;
      code = CommandRun(a);
    }
    return py::make_tuple(code == kExitOk ? "ok" : "failed", "");
  } catch (const InputError& e) {
    return py::make_tuple("input", e.what());
  } catch (const RunFailed& e) {
    return py::make_tuple("failed", e.what());
  } catch (const WriteFailed& e) {
    return py::make_tuple("failed", e.what());
  }
}

}  // namespace
}  // namespace armbench::python

PYBIND11_MODULE(_core, m) {
  using namespace armbench::python;
  armbench::InstallMujocoHooks();
  m.doc() = "armbench's engine and CLI run path (use the package armbench, not this module)";
  m.attr("version") = ARMBENCH_VERSION;
  m.def("version_text", &armbench::VersionText, "what `armbench --version` prints");
  DefineDynamics(m);
  m.def("run", &Run, py::arg("scenario"), py::arg("sets"), py::arg("seeds"), py::arg("jobs"),
        py::arg("out"), py::arg("force"), py::arg("quiet"), py::arg("no_series"),
        py::arg("plots"), py::arg("classes"), py::arg("argv"));
}
