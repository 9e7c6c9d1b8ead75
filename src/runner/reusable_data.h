// SPDX-License-Identifier: MIT
// One worker's plant mjData, reused run after run instead of a fresh mj_makeData per run.
// MuJoCo's mj_makeData is allocation plus mj_resetData (engine_io.c: the buffer is filled with
// zeros and the defaults set; the stack is left uninitialised either way), so a reset mjData is
// in exactly the state a new one is and a run gives the same numbers on either. What it saves
// is the allocation of the arena (10 MB of stack for the ER3: mmap, page faults, munmap) once
// per ensemble member. An ensemble's workers prepare and step their members through the
// overloads below.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "model/arm_model.h"
#include "runner/batch.h"
#include "runner/runner.h"

namespace armbench {

class ReusableData {
 public:
  // An mjData of `model` in the state mj_makeData gives: the one of the previous call, reset,
  // when it was made for the same model; else a new one.
  mjData* Reset(const std::shared_ptr<const mjModel>& model);

 private:
  std::shared_ptr<const mjModel> model_;  // kept alive: data_ was made for it
  MjDataPtr data_;
};

// What a worker keeps from one ensemble member to the next: the plant's mjData and the
// plugins' rigid-body evaluators (each with its own mjData; an evaluator's results are a
// function of the state it is asked at, its cache is keyed on that exact state, so a member
// gets the same numbers from a used one as from a new one).
struct WorkerScratch {
  ReusableData plant;
  EvaluatorCache evaluators;
};

// PrepareRun (runner/runner.h) taking the plugins' rigid-body evaluators from `evaluators`
// (and adding the ones it lacks) instead of building its own.
PreparedRun PrepareRun(const Scenario& s, EvaluatorCache& evaluators);
// ExecuteRun (runner/runner.h) with the plant stepped on `data`, reset for this run.
RunOutput ExecuteRun(PreparedRun& run, const ExecuteOptions& options, ReusableData& data);
// ExecuteAndAnalyze (runner/batch.h) the same way.
AnalyzedRun ExecuteAndAnalyze(PreparedRun& run, const std::vector<PostRunHook>& hooks, size_t index,
                              const std::string& label, bool keeps_files, bool write_series,
                              ReusableData& data);

}  // namespace armbench
