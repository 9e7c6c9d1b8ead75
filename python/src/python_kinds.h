// SPDX-License-Identifier: MIT
// Python observer and controller classes presented to the engine as an in-process plugin
// library of the C ABI (include/armbench/plugin.h): every class becomes an
// armbench_observer_kind or armbench_controller_kind whose reset / update / destroy are C
// functions that hold the GIL while they call the Python object, and the library's `create`
// (plugin_host/plugin_library.h) instantiates the class. Parameters, their validation and
// messages, the nominal dynamics, the finite-output check and the failure path are the ABI's,
// exactly as for a library loaded with --plugin.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "plugin_host/plugin_library.h"

namespace armbench::python {

// `classes`: subclasses of armbench.Observer / armbench.Controller (python/armbench/plugin.py),
// each with `kind`, `summary`, `params` and `family` ("observer" or "controller"). The result
// keeps the classes alive. Throws InputError naming the class on a malformed declaration.
std::shared_ptr<const PluginLibrary> PythonLibrary(const pybind11::list& classes);

}  // namespace armbench::python
