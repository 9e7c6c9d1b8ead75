# SPDX-License-Identifier: MIT
# pytest setup of the Python module's tests (run by ctest: python/CMakeLists.txt sets
# PYTHONPATH to the build tree's python/ and ARMBENCH_EXE to the program).
import os
import sys

import pytest

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "examples", "python"))  # observers.py

# Short runs: the tests check behaviour, not the paper's numbers.
SHORT = {"duration": 2.0}


@pytest.fixture
def scenario():
    return os.path.join(SOURCE, "scenarios", "er3_table2.json")
