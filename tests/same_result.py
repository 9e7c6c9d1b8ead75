#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Usage: same_result.py DIR_A DIR_B — exit 0 when two result directories hold the same files
with the same bytes, all but the record of how each was made: the commit marker
(.armbench-result: pid and time), report.txt's "command:" header and metrics.json's
"invocation" object. Otherwise prints the first difference and exits 1."""
import os
import sys


def files(root):
    out = {}
    for d, _, names in os.walk(root):
        for n in names:
            if n == ".armbench-result":
                continue
            p = os.path.join(d, n)
            text = open(p, "rb").read().decode("utf-8", "replace")
            if n == "report.txt" and text.startswith("command:"):
                text = text[text.index("\n\n") + 2:]
            if n == "metrics.json":  # drop the "invocation" object (dump(2))
                keep, skipping = [], False
                for line in text.split("\n"):
                    if line.startswith('  "invocation": {'):
                        skipping = True
                    elif skipping and line.startswith("  }"):
                        skipping = False
                    elif not skipping:
                        keep.append(line)
                text = "\n".join(keep)
            out[os.path.relpath(p, root)] = text
    return out


a, b = files(sys.argv[1]), files(sys.argv[2])
if sorted(a) != sorted(b):
    sys.exit("FAIL: different files: %s" % sorted(set(a) ^ set(b)))
bad = [n for n in sorted(a) if a[n] != b[n]]
if bad:
    sys.exit("FAIL: files differ: %s" % bad)
print("%d files identical: %s and %s" % (len(a), sys.argv[1], sys.argv[2]))
