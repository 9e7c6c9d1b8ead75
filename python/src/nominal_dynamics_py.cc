// SPDX-License-Identifier: MIT
#include "nominal_dynamics_py.h"

#include <pybind11/numpy.h>

#include <string>
#include <utility>

namespace py = pybind11;

namespace armbench::python {
namespace {

using In = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct Dynamics {
  armbench_dynamics d;
  int n;
  std::shared_ptr<bool> alive;

  const double* Check(const In& a, const char* method, const char* arg) const {
    if (!*alive)
      throw py::value_error(std::string("dynamics.") + method +
                            ": the plugin object that owned it is gone");
    if (a.ndim() != 1 || a.shape(0) != n)
      throw py::value_error(std::string("dynamics.") + method + ": " + arg + " must have shape (" +
                            std::to_string(n) + ",)");
    return a.data();
  }
  py::array_t<double> Vec() const { return py::array_t<double>(n); }
  py::array_t<double> Mat() const { return py::array_t<double>({n, n}); }
};

}  // namespace

void DefineDynamics(py::module_& m) {
  py::class_<Dynamics>(m, "Dynamics",
                       "The plugin's nominal model of the arm (the plant's MJCF and friction "
                       "unless the scenario's nominal block says otherwise).")
      .def_readonly("n", &Dynamics::n)
      .def(
          "mass_matrix",
          [](const Dynamics& s, const In& q) {
            auto M = s.Mat();
            s.d.mass_matrix(s.d.self, s.Check(q, "mass_matrix", "q"), M.mutable_data());
            return M;
          },
          py::arg("q"), "M(q), n x n")
      .def(
          "solve_mass",
          [](const Dynamics& s, const In& q, const In& y) {
            auto x = s.Vec();
            s.d.solve_mass(s.d.self, s.Check(q, "solve_mass", "q"), s.Check(y, "solve_mass", "y"),
                           x.mutable_data());
            return x;
          },
          py::arg("q"), py::arg("y"), "M(q)^-1 y")
      .def(
          "bias",
          [](const Dynamics& s, const In& q, const In& qd) {
            auto out = s.Vec();
            s.d.bias(s.d.self, s.Check(q, "bias", "q"), s.Check(qd, "bias", "qd"),
                     out.mutable_data());
            return out;
          },
          py::arg("q"), py::arg("qd"), "C(q, qd) qd + G(q)")
      .def(
          "gravity",
          [](const Dynamics& s, const In& q) {
            auto out = s.Vec();
            s.d.gravity(s.d.self, s.Check(q, "gravity", "q"), out.mutable_data());
            return out;
          },
          py::arg("q"), "G(q)")
      .def(
          "friction",
          [](const Dynamics& s, const In& qd) {
            auto out = s.Vec();
            s.d.friction(s.d.self, s.Check(qd, "friction", "qd"), out.mutable_data());
            return out;
          },
          py::arg("qd"), "friction torque f(qd) (eq. (2) plus MJCF damping)")
      .def(
          "free_acceleration",
          [](const Dynamics& s, const In& q, const In& qd) {
            auto acc = s.Vec();
            auto M = s.Mat();
            s.d.free_acceleration(s.d.self, s.Check(q, "free_acceleration", "q"),
                                  s.Check(qd, "free_acceleration", "qd"), acc.mutable_data(),
                                  M.mutable_data());
            return py::make_tuple(acc, M);
          },
          py::arg("q"), py::arg("qd"),
          "(acc, M): acc = -M^-1(q) (C(q, qd) qd + G(q) + f(qd)) (eq. (A.2)) and M(q)");
}

py::object MakeDynamics(const armbench_dynamics& d, int n, std::shared_ptr<bool> alive) {
  return py::cast(Dynamics{d, n, std::move(alive)});
}

}  // namespace armbench::python
