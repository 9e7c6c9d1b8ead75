// SPDX-License-Identifier: MIT
// Error kinds and their exit codes. Exceptions are for bad user input found at load time
// (InputError) and for a run that failed (RunFailed); bugs are caught by ARMBENCH_DEMAND.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace armbench {

enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitRunFailed = 3 };

// Bad scenario, model or command line. what() is the one line the user sees:
// "<file>: <field path>: <what was expected>".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& path, const std::string& message)
      : std::runtime_error(Format(file, path, message)) {}
  explicit InputError(const std::string& line) : std::runtime_error(line) {}

 private:
  static std::string Format(const std::string& file, const std::string& path,
                            const std::string& message) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!path.empty()) s += ": " + path;
    return s + ": " + message;
  }
};

// The simulation itself failed (NaN/Inf state, a MuJoCo warning): exit code 3.
class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output file could not be written (disk full, I/O error): exit code 3 like RunFailed, but
// a separate type, so that a batch stops instead of recording it as one run's failure; the CLI
// reports it as RunFailed. what(): "<file>: cannot write: <reason>".
class WriteFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace armbench

// Invariant checks for programming errors (never for user input): print and abort.
#define ARMBENCH_DEMAND(cond)                                                                  \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "armbench: internal error: %s:%d: failed %s\n", __FILE__, __LINE__, \
                   #cond);                                                                     \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)
