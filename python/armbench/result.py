# SPDX-License-Identifier: MIT
"""What armbench.run returns: a result directory read into Python objects."""

import csv
import json
import os

import numpy as np


def _number(text):
    try:
        return float(text)
    except ValueError:
        return text


class Result:
    """One result directory (docs/result-directories.md) as Python objects.

    metrics  the metrics.json content (dicts, lists, numbers)
    report   the study's report as `armbench run` prints it (tables, ledger)
    tables   {name: [row dict, ...]} from tables/*.csv (numbers as float)
    series   {column: numpy array} of timeseries.csv, columns named as in
             docs/outputs.md (t, q1.., linear.tau_hat1, ...); every array is a
             view of one table (series_table), no per-column copy; None when
             the run wrote no series (an ensemble, --no-series)
    out      the directory, or None when run() wrote to a temporary one
    """

    def __init__(self, directory, keep_dir):
        self.out = directory if keep_dir else None
        with open(os.path.join(directory, "metrics.json")) as f:
            self.metrics = json.load(f)
        report = os.path.join(directory, "report.txt")
        self.report = open(report).read() if os.path.exists(report) else ""
        self.tables = {}
        tables = os.path.join(directory, "tables")
        if os.path.isdir(tables):
            for name in sorted(os.listdir(tables)):
                if name.endswith(".csv"):
                    with open(os.path.join(tables, name), newline="") as f:
                        rows = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]
                    self.tables[name[:-4]] = rows
        self.series_table = None
        self.series = None
        self.columns = []
        path = os.path.join(directory, "timeseries.csv")
        if os.path.exists(path):
            with open(path) as f:
                self.columns = f.readline().strip().split(",")
            table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
            self.series_table = table
            self.series = {name: table[:, i] for i, name in enumerate(self.columns)}

    def dataframe(self):
        """timeseries.csv as a pandas DataFrame (needs pandas; Debian: python3-pandas)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Result.dataframe() needs pandas (Debian: python3-pandas); "
                              "Result.series holds the same columns as numpy arrays") from e
        if self.series_table is None:
            raise ValueError("this run wrote no timeseries.csv (an ensemble or --no-series)")
        return pandas.DataFrame(self.series_table, columns=self.columns, copy=False)

    def __repr__(self):
        return "armbench.Result(%r, %d series columns)" % (
            self.metrics.get("name"), len(self.columns))
