#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The unity build (CMakeLists.txt: CMAKE_UNITY_BUILD) compiles batches of a target's .cc files
# as one translation unit, where every anonymous namespace of the batch is the same one. Two
# files of a target that define the same name there either fail to compile together or, worse,
# one file's call silently picks the other's overload. Which files share a batch changes as
# files are added, so this checks every pair of files of a target, not today's batches:
# - src/, bench/, python/src/: no name (function, type, constant) defined at the top of an
#   anonymous namespace in two files of one library or program (an identical `using X = ...;`
#   alias is allowed: redeclaring an alias of the same type is legal), nor one that a header of
#   src/ or include/ declares (in a batch the file-local one would hide it from the files after);
# - tests/<folder>/test_*.cc: each file's code in a namespace named after the file
#   (`namespace armbench::test_foo {`), so its helpers never meet another file's.
# Prints each finding and exits 1; `--list` prints the names checked.
import collections
import glob
import os
import re
import sys

os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def target_of(path):
    """The CMake target a source file is compiled into (CMakeLists.txt, bench/, python/)."""
    if path.startswith("src/"):
        layer = re.match(r"src/(cli|video|studies|figures|stats)/", path)
        if not layer:
            return "armbench_engine"
        return "armbench_" + {"stats": "figures"}.get(layer.group(1), layer.group(1))
    if path.startswith("bench/"):
        return path  # one program per file
    return "armbench_python_core"


def top_level_names(path, anonymous):
    """(name, line text) of each definition at the top level of the file's namespaces, only in
    its anonymous namespaces when `anonymous`. The code is clang-formatted: a namespace's
    members start at column 0, bodies and continuation lines are indented."""
    inside = not anonymous
    for line in open(path, encoding="utf-8"):
        if anonymous and re.match(r"namespace \{", line):
            inside = True
            continue
        if anonymous and re.match(r"\}  // namespace\s*$", line):
            inside = False
            continue
        if not inside or not line[:1].isalpha():
            continue  # indented (a body), a comment, a preprocessor line or a brace
        alias = re.match(r"using (\w+) =", line)
        if alias:
            yield alias.group(1), line.strip()
            continue
        if re.match(r"(using|namespace|template|return)\b", line):
            continue
        kind = re.match(r"(?:struct|class|enum(?: class)?) (\w+)", line)
        call = re.match(r"[^=(]*?\b(\w+)\s*\(", line)
        value = re.match(r"[^=(]*?\b(\w+)\s*(=|\{|\[)", line)
        for m in (kind, call, value):
            if m and m.group(1) not in ("if", "for", "while", "operator"):
                yield m.group(1), None  # None: a definition, never identical by text
                break


findings = []
declared = {}  # name -> a header that declares it
for header in sorted(glob.glob("src/**/*.h", recursive=True) + glob.glob("include/**/*.h",
                                                                         recursive=True)):
    for name, _ in top_level_names(header, anonymous=False):
        declared.setdefault(name, header)
defined = collections.defaultdict(lambda: collections.defaultdict(list))
sources = sorted(glob.glob("src/**/*.cc", recursive=True) + glob.glob("bench/*.cc") +
                 glob.glob("python/src/*.cc"))
for path in sources:
    for name, text in top_level_names(path, anonymous=True):
        defined[target_of(path)][name].append((path, text))
for target, names in sorted(defined.items()):
    for name, places in sorted(names.items()):
        files = sorted({p for p, _ in places})
        if name in declared and name != "json":
            findings.append(f"{' and '.join(files)}: '{name}' in an anonymous namespace is also "
                            f"declared by {declared[name]}; give the file's own a name of its own")
        same_alias = all(t is not None for _, t in places) and len({t for _, t in places}) == 1
        if len(files) > 1 and not same_alias:
            findings.append(f"{target}: '{name}' is defined in the anonymous namespaces of "
                            f"{' and '.join(files)}; give one a name of its own")

for path in sorted(glob.glob("tests/*/test_*.cc")):
    stem = os.path.basename(path)[:-3]
    text = open(path, encoding="utf-8").read()
    if not re.search(r"^namespace (\w+::)*%s \{" % stem, text, re.M):
        findings.append(f"{path}: its code is not in a namespace named after the file "
                        f"(namespace armbench::{stem} {{ ... }})")

if "--list" in sys.argv:
    for target, names in sorted(defined.items()):
        print(target, " ".join(sorted(names)))
for f in findings:
    print(f)
sys.exit(1 if findings else 0)
