// SPDX-License-Identifier: MIT
// The armbench command line: run, validate, list, compare. Returns the process exit code.
#pragma once

namespace armbench {
int RunCli(int argc, char** argv);
}
