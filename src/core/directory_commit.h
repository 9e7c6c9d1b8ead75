// SPDX-License-Identifier: MIT
// Putting a finished temporary directory in place, the one way armbench commits a directory
// (a results directory, the figures of a result): renameat2(RENAME_EXCHANGE) when the final
// directory exists, so it always holds the old or the new content, never neither, then the old
// content is removed; RENAME_NOREPLACE when it does not. Where the file system has neither, two
// plain renames (a short window without the directory).
#pragma once

#include <string>

namespace armbench {

// Moves the registered temporary `tmp` (core/temp_paths.h) to `final_dir`, replacing it when it
// exists (its result marker, if any, is removed first, so that a removal cut short leaves a
// stale temporary, not a result). Throws RunFailed "<final_dir>: cannot move the results into
// place: <reason>" (exit 3); `tmp` stays registered then.
void CommitDirectory(const std::string& tmp, const std::string& final_dir);

}  // namespace armbench
