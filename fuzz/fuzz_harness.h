// SPDX-License-Identifier: MIT
// What the libFuzzer targets and their regression test (tests/cli/test_fuzz_regressions.cc) share:
// how an input's bytes become a scenario file plus --set overrides, a private sandbox
// directory for the files a target writes, and the two target bodies. InputError (bad input,
// exit 2) and RunFailed (exit 3) are expected outcomes; any other exception escapes the body
// and is a finding (armbench would exit 1, "internal error").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace armbench::fuzz {

// Input format: the scenario document, then any number of override lines, each starting
// "\n--set " (the value runs to the next "\n--set " or the end of the input). The committed
// scenarios/*.json, which contain no "\n--set ", are valid seeds as they are.
struct FuzzInput {
  std::string document;
  std::vector<std::string> sets;
};
FuzzInput SplitFuzzInput(const std::string& bytes);

// A temporary directory laid out like the repository (models/ is a symlink to the source
// tree's, scenarios/ holds the input), so the seeds' "../models/..." paths resolve. One per
// process, because libFuzzer's entry points carry no context; removed at exit (a crash leaves
// it in TMPDIR).
class Sandbox {
 public:
  static Sandbox& Get();
  ~Sandbox();
  // Writes `document` to <sandbox>/scenarios/fuzz.json and returns that path.
  std::string WriteScenario(const std::string& document) const;
  const std::string& root() const { return root_; }

 private:
  Sandbox();
  std::string root_;
};

enum class Outcome { kAccepted, kBadInput, kRunFailed, kSkipped };
const char* OutcomeName(Outcome o);

// fuzz_scenario: what `armbench validate FILE --set ...` does (load, overrides, every
// variant/sweep child, every plugin built), and one property: the resolved scenario.json of a
// valid scenario is itself valid (a violation throws std::logic_error).
Outcome ValidateTarget(const std::string& bytes);

// fuzz_run: a short run through the batch runner, metrics and study reports, written into the
// sandbox and never committed. Simulated time is capped at 0.05 s and 500 steps per run.
Outcome ShortRunTarget(const std::string& bytes);

// Numbers at the edges of double and of the integers JSON can spell: the dictionary's and the
// structural mutator's, so that gains, times and sizes meet overflow, underflow and -0.
const std::vector<std::string>& ExtremeNumbers();

// A structural mutation of an input whose document is a JSON object (the --set lines are
// kept): a sweep axis over a field with extreme or empty values, variants of which one runs
// without observers, a numeric leaf replaced by an extreme number, the observers removed. The
// choice follows `seed`. Empty when the document is not a JSON object (libFuzzer then mutates
// the bytes).
std::string MutateStructure(const std::string& bytes, unsigned seed);

// Inputs the targets skip because their cost grows without bound (more than 8 runs or 8
// observers): the validator's bounds (32 observers, 100 000 runs) allow inputs that take
// minutes each, and a target that spends minutes on one input finds nothing else.
bool WithinHarnessBounds(const Scenario& s);

}  // namespace armbench::fuzz
