#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Validates metrics.json files against docs/metrics.schema.json (Debian python3-jsonschema).

usage: validate_metrics_schema.py SCHEMA [top:FILE | run:FILE]...
  top:FILE  a result's top-level metrics.json (single run, variants or sweep)
  run:FILE  a child's metrics.json (<label>/metrics.json): the schema's $defs/run
Prints one line per violation and exits 1 when there is any, 0 otherwise.
"""
import json
import sys

import jsonschema


def main():
    schema = json.load(open(sys.argv[1]))
    jsonschema.Draft202012Validator.check_schema(schema)
    top = jsonschema.Draft202012Validator(schema)
    run = jsonschema.Draft202012Validator(
        {"$defs": schema["$defs"], "$ref": "#/$defs/run", "unevaluatedProperties": False})
    bad = 0
    for arg in sys.argv[2:]:
        kind, path = arg.split(":", 1)
        doc = json.load(open(path))
        for e in (top if kind == "top" else run).iter_errors(doc):
            # A oneOf failure carries the reasons of each branch: report the most relevant.
            c = jsonschema.exceptions.best_match([e])
            where = "/".join(str(p) for p in c.absolute_path)
            print(f"{path}: /{where}: {c.message[:300]}")
            bad += 1
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
