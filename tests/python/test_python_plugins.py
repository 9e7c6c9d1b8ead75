# SPDX-License-Identifier: MIT
# Python observers and controllers ride in the same run as the built-ins, through the C ABI.
import numpy as np
import pytest

import armbench
from armbench import Param
from observers import FilteredDifference, PyLinear


def relative_difference(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300))


def test_numpy_linear_gives_the_builtins_table2(scenario):
    # Fidelity: the numpy port of `linear` (eq. 40) beside the built-in on the same run gives
    # the built-in's Table 2 figures (max and RMS torque error per joint) to 1e-12 relative.
    observers = [{"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"},
                 {"kind": "py_linear", "id": "py"}]
    r = armbench.run(scenario, set={"duration": 3.0, "observers": observers}, plugins=[PyLinear])
    builtin, ported = r.metrics["observers"]["linear"], r.metrics["observers"]["py"]
    assert ported["kind"] == "py_linear"
    for key in ("tau_error_max", "tau_error_rms", "qd_error_max", "qd_error_rms"):
        assert relative_difference(ported[key], builtin[key]) <= 1e-12, key
    a, b = r.series["py.tau_hat1"], r.series["linear.tau_hat1"]
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))


def test_python_observer_beside_builtins(scenario):
    observers = [{"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"},
                 {"kind": "py_filtered_difference", "id": "fd", "cutoff_hz": 30}]
    r = armbench.run(scenario, set={"duration": 1.0, "observers": observers},
                     plugins=[FilteredDifference, PyLinear])
    assert set(r.metrics["observers"]) == {"linear", "stsmo", "fd"}
    assert np.all(np.isfinite(r.series["fd.tau_hat1"]))


def test_python_observer_with_jobs_is_deterministic(scenario):
    # jobs > 1 works with Python plugins (run threads, each call under the GIL): the same
    # numbers as jobs = 1.
    observers = [{"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"},
                 {"kind": "py_linear", "id": "py"}]
    runs = [armbench.run(scenario, set={"duration": 0.8, "observers": observers}, seeds=3,
                         jobs=j, plugins=[PyLinear]) for j in (1, 2)]
    assert runs[0].metrics == {**runs[1].metrics, "invocation": runs[0].metrics["invocation"]}


class PythonPD(armbench.Controller):
    kind = "py_pd_gravity"
    summary = "PD + gravity compensation in numpy"
    params = [Param("kp", "vector", None, "positive", "proportional gain"),
              Param("kd", "vector", None, "non_negative", "derivative gain"),
              # accepted so that the shipped scenario's pd_gravity block can be reused as is
              Param("feedforward", "bool", False, meaning="unused"),
              Param("velocity_cutoff_hz", "number", 50.0, "positive", "unused")]

    def reset(self, setup, q_meas0):
        self.kp, self.kd = setup.params["kp"], setup.params["kd"]
        self.dt, self.dynamics = setup.dt, setup.dynamics
        self.q_prev = q_meas0.copy()

    def update(self, t, q_meas, q_ref, qd_ref, qdd_ref):
        qd = (q_meas - self.q_prev) / self.dt
        self.q_prev = q_meas
        return (self.kp * (q_ref - q_meas) + self.kd * (qd_ref - qd)
                + self.dynamics.gravity(q_meas))


def test_python_controller(scenario):
    controller = {"kind": "py_pd_gravity", "kp": [800, 800, 400, 100, 100, 40],
                  "kd": [40, 40, 20, 5, 5, 2]}
    r = armbench.run(scenario, set={"duration": 1.0, "controller": controller},
                     plugins=[PythonPD])
    assert max(r.metrics["tracking"]["max_abs_error"]) < 0.2  # it tracks, it does not diverge


def test_dynamics_shape_errors_name_the_argument(scenario):
    class Probe(PyLinear):
        kind = "py_probe"

        def update(self, t, q_meas, tau_applied):
            self.dynamics.mass_matrix(q_meas[:3])

    with pytest.raises(armbench.RunFailed, match=r"ValueError: dynamics.mass_matrix: q must have shape \(6,\)"):
        armbench.run(scenario, set={"duration": 0.8, "observers": [
            {"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"},
            {"kind": "py_probe", "id": "p"}]},
            plugins=[Probe])
