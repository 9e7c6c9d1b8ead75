# SPDX-License-Identifier: MIT
# armbench.run from Python: the CLI's semantics, results as Python objects, the same version.
import json
import os
import subprocess

import numpy as np
import pytest

import armbench
from conftest import SHORT


def test_version_is_the_programs():
    # `import armbench` reports what `armbench --version` prints.
    out = subprocess.run([os.environ["ARMBENCH_EXE"], "--version"], capture_output=True, text=True,
                         check=True).stdout
    assert out == armbench.version_text()
    assert out.splitlines()[0] == "armbench " + armbench.__version__


def test_run_gives_metrics_tables_series(scenario):
    r = armbench.run(scenario, set=SHORT)
    assert r.out is None  # written to a temporary directory, read, removed
    assert r.metrics["name"] == "er3_table2"
    assert r.metrics["steps"] == 2000
    assert set(r.metrics["observers"]) == {"linear", "stsmo", "momentum"}
    assert "table2" in r.tables and len(r.tables["table2"]) > 0
    assert "Table 2" in r.report
    t = r.series["t"]
    assert t.dtype == np.float64 and t[-1] == pytest.approx(2.0, abs=0.01)
    assert r.series["linear.tau_hat1"].shape == t.shape
    # the columns are views of one table, not copies
    assert np.shares_memory(r.series["q1"], r.series_table)


def test_run_equals_the_cli(scenario, tmp_path):
    # The same scenario, --set and seed from Python and from the CLI: the same metrics.
    cli = tmp_path / "cli"
    subprocess.run([os.environ["ARMBENCH_EXE"], "run", scenario, "--set", "duration=2",
                    "--quiet", "--out", str(cli)], check=True, capture_output=True)
    with open(cli / "metrics.json") as f:
        expected = json.load(f)
    r = armbench.run(scenario, set={"duration": 2}, out=str(tmp_path / "py"))
    assert r.out == str(tmp_path / "py")
    for key in ("observers", "tracking", "torque", "table2"):
        assert r.metrics[key] == expected[key]
    assert r.metrics["invocation"]["argv"][:2] == ["python", "armbench.run"]


def test_seeds_and_jobs_give_intervals_independent_of_jobs(scenario):
    one = armbench.run(scenario, set={"duration": 1.0}, seeds=3, jobs=1)
    two = armbench.run(scenario, set={"duration": 1.0}, seeds=3, jobs=2)
    assert one.metrics["table2_ensemble"] == two.metrics["table2_ensemble"]
    rows = one.tables["table2_rms_error"]
    assert len(rows) == 6
    assert rows[0]["linear [N m] ci95 low"] <= rows[0]["linear [N m]"] <= rows[0]["linear [N m] ci95 high"]
    assert one.series is None  # an ensemble keeps no time series


def test_shipped_scenario_by_name():
    r = armbench.run("er3_table2", set={"duration": 0.6}, series=False)
    assert r.series is None and r.metrics["name"] == "er3_table2"


def test_dataframe_needs_pandas(scenario):
    r = armbench.run(scenario, set={"duration": 0.6})
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            r.dataframe()
    else:
        assert list(r.dataframe().columns) == r.columns
