# SPDX-License-Identifier: MIT
"""Observers and controllers written in Python.

A subclass of Observer or Controller becomes a plugin kind of the C ABI
(include/armbench/plugin.h) for the runs it is passed to: armbench.run(...,
plugins=[MyObserver]). armbench validates its parameters with the built-ins'
rules and messages, builds one object per run (the class is called with no
arguments), calls reset(setup, q_meas0) once and update(...) once per control
tick, on the run's thread, holding the GIL.
"""

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np


@dataclass(frozen=True)
class Param:
    """One declared parameter (the C ABI's armbench_param_spec).

    kind: "number", "vector" (per joint: a list of n numbers, or one number
    for every joint), "bool" or "string". default None: the scenario must give
    it. rule (numbers and vectors): any, positive, non_negative, open_unit,
    unit_interval, positive_int, non_negative_int.
    """

    name: str
    kind: str = "number"
    default: Any = None
    rule: str = "any"
    meaning: str = ""
    max: Optional[float] = None
    choices: Optional[List[str]] = None


@dataclass
class Setup:
    """What reset() gets: joint count, control period, layout, validated
    parameters (vectors as numpy arrays of n) and the nominal dynamics
    (armbench.Dynamics: mass_matrix, solve_mass, bias, gravity, friction,
    free_acceleration, all on numpy arrays)."""

    n: int
    dt: float
    joint_names: List[str]
    tau_max: np.ndarray
    params: Dict[str, Any] = field(default_factory=dict)
    dynamics: Any = None


class Observer:
    """Base of a Python torque observer.

    Class attributes: kind (the scenario's observers[i].kind), summary (one
    line), params (a list of Param). Methods:
      reset(setup, q_meas0)                  once before the first tick
      update(t, q_meas, tau_applied) -> (tau_hat, qd_hat)
                                             once per control tick; arrays of n
    The input arrays are fresh copies (keep them if you like). A wrong shape,
    a non-finite value or an exception stops the run: armbench.RunFailed
    naming the observer, the class and the field, nothing written.
    """

    family = "observer"
    kind: Optional[str] = None
    summary = ""
    params: List[Param] = []

    def reset(self, setup: Setup, q_meas0: np.ndarray) -> None:
        pass

    def update(self, t, q_meas, tau_applied):
        raise NotImplementedError("an armbench.Observer must define update")


class Controller:
    """Base of a Python position controller: as Observer, with
      update(t, q_meas, q_ref, qd_ref, qdd_ref) -> tau   (n commanded torques)."""

    family = "controller"
    kind: Optional[str] = None
    summary = ""
    params: List[Param] = []

    def reset(self, setup: Setup, q_meas0: np.ndarray) -> None:
        pass

    def update(self, t, q_meas, q_ref, qd_ref, qdd_ref):
        raise NotImplementedError("an armbench.Controller must define update")
