#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Table 2 of the observer paper with 95 % intervals, from Python.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/run_table2.py --seeds 8 --duration 5

Add --python-observer to run the numpy port of the linear observer (observers.py) beside the
built-ins on the same replicates.
"""

import argparse

import armbench
from observers import PyLinear


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--python-observer", action="store_true")
    a = ap.parse_args()
    overrides = {"duration": a.duration}
    plugins = []
    if a.python_observer:
        overrides["observers"] = [{"kind": "linear", "id": "linear"},
                                  {"kind": "stsmo", "id": "stsmo"},
                                  {"kind": "momentum", "id": "momentum"},
                                  {"kind": "py_linear", "id": "py_linear"}]
        plugins = [PyLinear]
    try:
        r = armbench.run("er3_table2", set=overrides, seeds=a.seeds, jobs=a.jobs, plugins=plugins)
    except armbench.Error as e:
        raise SystemExit("run_table2: %s" % e)
    print(r.report)


if __name__ == "__main__":
    main()
