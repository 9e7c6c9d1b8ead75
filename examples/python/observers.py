# SPDX-License-Identifier: MIT
"""Observers written in Python for armbench.run(..., plugins=[...]).

PyLinear is the built-in `linear` observer (observer paper eq. (40): the
third-order observer of eq. (5) with every exponent 1) in numpy, with the same
state, the same explicit Euler step and the same order of operations as
src/observers/third_order_observer.cc (and examples/plugins/c_linear_observer/):

    e1     = q - th1~
    th1~' = th2~ + k1 e1
    th2~' = th3~ + g(sat_N(th1~), sat_N(th2~)) + k2 e1      (g of eq. (A.2))
    th3~' = k3 e1
    tau_hat = M(sat_N(th1~_k)) th3~_{k+1},  qd_hat = th2~_{k+1}

FilteredDifference is a small observer of our own, for comparison: velocity by a
first-order filtered difference of the measured angle, torque by the inverse
dynamics of the nominal model, tau_hat = M(q) qdd + C(q, qd) qd + G(q) + f(qd),
with qdd the filtered difference of that velocity. It is not from the papers.
"""

import numpy as np

import armbench
from armbench import Param


class PyLinear(armbench.Observer):
    kind = "py_linear"
    summary = "the built-in linear observer, eq. (40), in numpy"
    params = [
        Param("k1", "vector", 400.0, "positive", "gain k1 (th1~ injection)"),
        Param("k2", "vector", 120000.0, "positive", "gain k2 (th2~ injection)"),
        Param("k3", "vector", 8000000.0, "positive", "gain k3 (th3~ injection)"),
        Param("N", "number", 10.0, "positive", "bound N of sat_N inside g (Definition 2)"),
    ]

    def reset(self, setup, q_meas0):
        p = setup.params
        self.k1, self.k2, self.k3, self.N = p["k1"], p["k2"], p["k3"], p["N"]
        self.dt = setup.dt
        self.dynamics = setup.dynamics
        self.th1 = q_meas0.copy()
        self.th2 = np.zeros(setup.n)
        self.th3 = np.zeros(setup.n)

    def update(self, t, q_meas, tau_applied):
        N = self.N
        # g(sat_N(th1~), sat_N(th2~)) of eq. (A.2) and M at the same angle, one evaluation
        g, M = self.dynamics.free_acceleration(np.clip(self.th1, -N, N), np.clip(self.th2, -N, N))
        e1 = q_meas - self.th1
        # explicit Euler; each line reads the old value of the state it uses
        self.th1 = self.th1 + self.dt * (self.th2 + self.k1 * e1)
        self.th2 = self.th2 + self.dt * (self.th3 + g + self.k2 * e1)
        self.th3 = self.th3 + self.dt * (self.k3 * e1)
        return M @ self.th3, self.th2


class FilteredDifference(armbench.Observer):
    kind = "py_filtered_difference"
    summary = "filtered finite differences + nominal inverse dynamics (an example, not a paper's)"
    params = [Param("cutoff_hz", "number", 50.0, "positive", "first-order filter cutoff [Hz]")]

    def reset(self, setup, q_meas0):
        self.dt = setup.dt
        self.dynamics = setup.dynamics
        self.alpha = 1.0 - np.exp(-2.0 * np.pi * setup.params["cutoff_hz"] * setup.dt)
        self.q_prev = q_meas0.copy()
        self.qd = np.zeros(setup.n)
        self.qdd = np.zeros(setup.n)

    def update(self, t, q_meas, tau_applied):
        qd_raw = (q_meas - self.q_prev) / self.dt
        self.q_prev = q_meas
        qd_new = self.qd + self.alpha * (qd_raw - self.qd)
        self.qdd = self.qdd + self.alpha * ((qd_new - self.qd) / self.dt - self.qdd)
        self.qd = qd_new
        d = self.dynamics
        tau_hat = d.mass_matrix(q_meas) @ self.qdd + d.bias(q_meas, self.qd) + d.friction(self.qd)
        return tau_hat, self.qd
