// SPDX-License-Identifier: MIT
// Whether a run is a paper's setup: its plant model file is the one the paper's arm was written
// into, identified by content (SHA-256 of the file's bytes), not by name, path or joint count:
// a copy of models/er3.xml anywhere is the paper's arm, an edited one or another 6-joint arm is
// not. Paper values and paper claims are printed only for the paper's setup; elsewhere the same
// comparisons are printed as comparisons of the observers (controllers) with each other.
//
// Editing models/er3.xml or models/arm3.xml on purpose means updating its hash here
// (tests/studies/test_arm_sizing.cc fails until then, naming the new one).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace armbench {

// SHA-256 of models/er3.xml (observer paper, the ER3 with Table 2's inertial parameters).
inline constexpr char kObserverPaperModelSha256[] =
    "04a287eefba6a90d437f01d346b339e4abb28405ce2ff55ebe217c071017382c";
// SHA-256 of models/arm3.xml (controller paper, the 3-DOF arm of section 4).
inline constexpr char kControllerPaperModelSha256[] =
    "ca286be3f06f3cc3d52e1d9cc58b85ee5a1d5c97a42abee56443e44de1618d82";

// True when the plant model of `s` has content hash `sha256`.
bool RunsModel(const Scenario& s, const char* sha256);

// The note printed (and recorded as "setup") where a run is not the paper's setup.
// compared: "observers" / "controllers".
std::string NotPaperSetupNote(const char* paper_model, const char* compared);

// Single-run claims as comparisons of this run's observers or controllers with each other: the
// paper's values dropped ("paper": "(not the paper's setup)") and verdicts "holds" / "does not
// hold" for "reproduced" / "not reproduced" (nothing of the paper is being reproduced); other
// verdicts ("not evaluated", "diverged", three-valued ones) are kept.
nlohmann::json AsComparisons(const nlohmann::json& claims);

}  // namespace armbench
