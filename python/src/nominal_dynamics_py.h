// SPDX-License-Identifier: MIT
// The plugin's nominal dynamics (armbench_dynamics of the C ABI) as a Python object on numpy
// arrays: setup.dynamics.mass_matrix(q), solve_mass(q, y), bias(q, qd), gravity(q),
// friction(qd), free_acceleration(q, qd) -> (acc, M). Each checks its inputs' shapes (ValueError
// naming the argument) and returns new arrays.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "armbench/plugin.h"

namespace armbench::python {

void DefineDynamics(pybind11::module_& m);

// `alive` turns false when the plugin object is destroyed: a later call raises instead of
// touching freed storage.
pybind11::object MakeDynamics(const armbench_dynamics& d, int n, std::shared_ptr<bool> alive);

}  // namespace armbench::python
