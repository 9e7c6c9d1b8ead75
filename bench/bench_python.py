#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Speed of armbench from Python (docs/python.md), by CPU time, never by timed tests.

1. armbench.run of a built-in scenario against the CLI on the same scenario and --set: CPU time
   of the whole run (the CLI: a child's user + system time; Python: a fresh interpreter's, from
   before the call to after the Result is read, so it includes reading timeseries.csv back).
2. The per-tick overhead of a Python observer: er3_table2 with a third observer, the numpy port
   of the linear observer (examples/python/observers.py, PyLinear) against a second built-in
   linear, all else equal; (CPU(py) - CPU(built-in)) / control ticks.

Each figure is the minimum over --repeat runs (the least disturbed by other load).
Run: PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--duration 5] [--repeat 3]
"""

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(SOURCE, "examples", "python"))

import armbench  # noqa: E402
from observers import PyLinear  # noqa: E402

SCENARIO = os.path.join(SOURCE, "scenarios", "er3_table2.json")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cli_cpu(exe, sets, out):
    before = children_cpu()
    argv = [exe, "run", SCENARIO, "--quiet", "--out", out, "--force"]
    for s in sets:
        argv += ["--set", s]
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
    return children_cpu() - before


def python_cpu(sets, plugins=()):
    before = time.process_time()
    armbench.run(SCENARIO, set=sets, plugins=plugins)
    return time.process_time() - before


def fresh_python_cpu(sets):
    """armbench.run in a new interpreter, as the CLI runs in a new process: the model is compiled
    there too (a second run in one process reuses the compiled model, model/model_cache.h).
    Interpreter start and `import armbench` are not counted."""
    code = ("import time, armbench; t = time.process_time(); armbench.run(%r, set=%r); "
            "print(time.process_time() - t)" % (SCENARIO, sets))
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return float(out.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=5.0, help="simulated seconds per run")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--exe", default=os.environ.get("ARMBENCH_EXE",
                                                    os.path.join(SOURCE, "build", "armbench")))
    a = ap.parse_args()
    sets = ["duration=%g" % a.duration]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cli")
        cli = min(cli_cpu(a.exe, sets, out) for _ in range(a.repeat))
        py = min(fresh_python_cpu(sets) for _ in range(a.repeat))
    print("er3_table2, %g s: CLI %.3f s CPU, armbench.run %.3f s CPU: ratio %.4f (%+.1f %%)"
          % (a.duration, cli, py, py / cli, 100 * (py / cli - 1)))

    # Table 2's report needs the built-in linear and stsmo; the third observer is the one compared.
    base = '{"kind": "linear", "id": "linear"}, {"kind": "stsmo", "id": "stsmo"}'
    one = ['observers=[%s, {"kind": "linear", "id": "third"}]' % base]
    ported = ['observers=[%s, {"kind": "py_linear", "id": "third"}]' % base]
    builtin = min(python_cpu(sets + one) for _ in range(a.repeat))
    python = min(python_cpu(sets + ported, [PyLinear]) for _ in range(a.repeat))
    ticks = round(a.duration / 1e-3)  # er3_table2: 1 kHz control
    print("third observer, %g s (%d ticks): built-in %.3f s CPU, numpy port %.3f s CPU: "
          "%.1f us per tick beyond the built-in" % (a.duration, ticks, builtin, python,
                                                    1e6 * (python - builtin) / ticks))


if __name__ == "__main__":
    main()
