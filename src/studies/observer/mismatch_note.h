// SPDX-License-Identifier: MIT
// Which model mismatch the noise study's cells use, in numbers (so the
// mismatch a cell claims is the one it applies): nominal.mass_scale scales link masses and inertias but not the joint armature, so
// the realised change of each diagonal entry M_ii of the observers' mass matrix at q(0) is what
// the cell's "mismatch" means. The note lists it per distinct (mass_scale, armature_scale).
#pragma once

#include <string>
#include <vector>

#include "runner/ensemble.h"

namespace armbench {

std::string RealisedMismatchNote(const std::vector<EnsembleRun>& runs);

}  // namespace armbench
