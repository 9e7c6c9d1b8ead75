# SPDX-License-Identifier: MIT
# Bad input from Python: the CLI's one line as armbench.InputError, nothing written; a Python
# plugin that misbehaves stops the run with armbench.RunFailed naming it and the field.
import os

import numpy as np
import pytest

import armbench
from armbench import Param
from observers import PyLinear


def test_unknown_field(scenario, tmp_path):
    out = tmp_path / "r"
    with pytest.raises(armbench.InputError, match=r"duratoin: unknown field; .*did you mean 'duration'"):
        armbench.run(scenario, set={"duratoin": 2}, out=str(out))
    assert not out.exists()


def test_wrong_type_in_set(scenario, tmp_path):
    with pytest.raises(armbench.InputError, match=r"duration: expected a number > 0, got \"long\""):
        armbench.run(scenario, set={"duration": "long"}, out=str(tmp_path / "r"))
    with pytest.raises(armbench.InputError, match=r"set=: duration: expected a JSON value"):
        armbench.run(scenario, set={"duration": object()})
    assert not (tmp_path / "r").exists()


def test_bad_seeds_and_jobs(scenario):
    with pytest.raises(armbench.InputError, match=r"jobs=: expected a whole number in 1..64"):
        armbench.run(scenario, jobs=0)
    with pytest.raises(armbench.InputError, match=r"seeds=: expected a whole number"):
        armbench.run(scenario, seeds=2.5)


def test_missing_scenario():
    with pytest.raises(armbench.InputError, match=r"no_such\.json"):
        armbench.run("no_such.json")


def test_plugin_parameter_rules(scenario):
    # Parameters are validated with the built-ins' rules and messages.
    with pytest.raises(armbench.InputError, match=r"observers\[0\]\.k1: expected a number > 0, got -1"):
        armbench.run(scenario, set={"observers": [{"kind": "py_linear", "id": "p", "k1": -1}]},
                     plugins=[PyLinear])


class WrongShape(PyLinear):
    kind = "py_wrong_shape"

    def update(self, t, q_meas, tau_applied):
        tau, qd = super().update(t, q_meas, tau_applied)
        return tau[:-1], qd


class GoesNaN(PyLinear):
    kind = "py_nan"

    def update(self, t, q_meas, tau_applied):
        tau, qd = super().update(t, q_meas, tau_applied)
        if t > 0.1:
            tau = tau.copy()
            tau[2] = np.nan
        return tau, qd


class Raises(PyLinear):
    kind = "py_raises"

    def update(self, t, q_meas, tau_applied):
        raise ZeroDivisionError("the observer divided by zero")


class RaisesInInit(armbench.Observer):
    kind = "py_init_raises"

    def __init__(self):
        raise RuntimeError("no hardware")


@pytest.mark.parametrize("cls, field", [
    (WrongShape, r"update returned tau_hat of shape \(5,\), expected \(6,\)"),
    (GoesNaN, r"update returned a non-finite tau_hat\[2\]"),
    (Raises, r"update raised ZeroDivisionError: the observer divided by zero \(at .*test_bad_input.py:\d+\)"),
])
def test_misbehaving_python_observer(scenario, tmp_path, cls, field):
    out = tmp_path / "r"
    observers = [{"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"},
                 {"kind": cls.kind, "id": "mine"}]
    with pytest.raises(armbench.RunFailed) as e:
        armbench.run(scenario, set={"duration": 0.8, "observers": observers}, out=str(out),
                     plugins=[cls])
    message = str(e.value)
    assert "mine" in message and "python class test_bad_input." + cls.__name__ in message
    assert __import__("re").search(field, message), message
    assert not out.exists()


def test_python_observer_that_cannot_be_made(scenario, tmp_path):
    with pytest.raises(armbench.InputError, match=r"py_init_raises.*RuntimeError: no hardware"):
        armbench.run(scenario, set={"observers": [{"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"},
                                        {"kind": "py_init_raises", "id": "x"}]},
                     out=str(tmp_path / "r"), plugins=[RaisesInInit])
    assert not (tmp_path / "r").exists()


def test_not_a_plugin_class(scenario):
    with pytest.raises(armbench.InputError, match=r"plugins=: .* not a subclass"):
        armbench.run(scenario, plugins=[dict])


def test_bad_param_declaration(scenario):
    class BadRule(PyLinear):
        kind = "py_bad_rule"
        params = [Param("k", "number", 1.0, "positiv")]

    with pytest.raises(armbench.InputError, match=r"BadRule: params: k: rule: expected one of"):
        armbench.run(scenario, plugins=[BadRule])
