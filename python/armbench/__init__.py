# SPDX-License-Identifier: MIT
"""armbench from Python: run scenarios, get numpy arrays, write observers and
controllers in Python (docs/python.md).

    import armbench
    r = armbench.run("er3_table2", set={"duration": 5}, seeds=8, jobs=2)
    r.metrics["table2"], r.tables, r.report
"""

import json
import os
import shutil
import sys
import tempfile

from . import _core
from .plugin import Controller, Observer, Param, Setup
from .result import Result

__version__ = _core.version  # the same string as `armbench --version`
Dynamics = _core.Dynamics

__all__ = ["run", "Observer", "Controller", "Param", "Setup", "Result", "Dynamics",
           "Error", "InputError", "RunFailed", "version_text", "__version__"]


class Error(Exception):
    """Base of armbench's errors."""


class InputError(Error):
    """Bad input (the CLI's exit 2): the one line the CLI prints, naming the file, the
    field and what was expected. Nothing was written."""


class RunFailed(Error):
    """The run failed (the CLI's exit 3): a diverging simulation, a plugin that stopped
    it (a Python plugin's exception, wrong shape or NaN, naming it), or an output that
    could not be written."""


def version_text():
    """What `armbench --version` prints."""
    return _core.version_text()


def _set_lines(overrides):
    """set= as the CLI's --set PATH=JSON lines: a dict {path: value} or a list of lines."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        overrides = [overrides]
    if isinstance(overrides, dict):
        lines = []
        for path, value in overrides.items():
            try:
                lines.append("%s=%s" % (path, json.dumps(value, allow_nan=False)))
            except (TypeError, ValueError):
                raise InputError("set=: %s: expected a JSON value (number, string, bool, list, "
                                 "dict), got %r" % (path, value)) from None
        return lines
    lines = list(overrides)
    for line in lines:
        if not isinstance(line, str):
            raise InputError("set=: expected a dict {path: value} or strings PATH=JSON, got %r"
                             % (line,))
    return lines


def _whole(name, value, low, high):
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InputError("%s=: expected a whole number in %d..%d, got %r" % (name, low, high, value))
    return value


def run(scenario, set=None, seeds=None, jobs=1, out=None, force=False, quiet=True,
        series=True, plots=False, plugins=()):
    """Runs a scenario as `armbench run` does and returns a Result.

    scenario  a scenario file or a shipped scenario's name ("er3_table2")
    set       {path: value} or ["path=JSON", ...]: the CLI's --set
    seeds     N paired replicates: the CLI's --seeds (an ensemble with intervals)
    jobs      runs in parallel threads: the CLI's --jobs (results do not depend on it;
              Python plugins work too, their calls serialized by the GIL)
    out       result directory to write and keep (the CLI's --out); None: a temporary
              one, read and removed
    series    False: the CLI's --no-series
    plots     the CLI's --plots (figures and report.html; needs out=)
    plugins   armbench.Observer / armbench.Controller subclasses the scenario may name
    Raises InputError (nothing written) or RunFailed.
    """
    sets = _set_lines(set)
    seeds = 0 if seeds is None else _whole("seeds", seeds, 1, 100000)
    jobs = _whole("jobs", jobs, 1, 64)
    classes = list(plugins)
    for c in classes:
        if not (isinstance(c, type) and issubclass(c, (Observer, Controller))):
            raise InputError("plugins=: %r is not a subclass of armbench.Observer or "
                             "armbench.Controller" % (c,))
    if plots and out is None:
        raise InputError("plots=True: give out= (the figures are written into the result)")
    temp = None
    directory = out
    if directory is None:
        temp = tempfile.mkdtemp(prefix="armbench-")
        directory = os.path.join(temp, "result")
    # What metrics.json records as the command that made the result.
    argv = ["python", "armbench.run", str(scenario)]
    for line in sets:
        argv += ["--set", line]
    if seeds:
        argv += ["--seeds", str(seeds)]
    argv += ["--jobs", str(jobs)]
    for c in classes:
        argv += ["--python-plugin", "%s.%s" % (c.__module__, c.__qualname__)]
    try:
        status, message = _core.run(str(scenario), sets, seeds, jobs, directory, force, quiet,
                                    not series, plots, classes, argv)
        if status == "input":
            raise InputError(message)
        if status == "failed":
            raise RunFailed(message or "some runs failed; their failures are in %s"
                            % os.path.join(directory, "report.txt"))
        return Result(directory, keep_dir=temp is None)
    finally:
        if temp is not None:
            shutil.rmtree(temp, ignore_errors=True)
