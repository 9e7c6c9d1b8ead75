// SPDX-License-Identifier: MIT
// Names and exclusive creation of the temporaries behind an output path P:
// "P.tmp-<pid>-<random>", created with mkdir (fails if anything, a planted symlink included,
// already has the name) in P's directory, so a rename puts it in place atomically. The pid in
// the name lets a later run to the same P recognise the leftovers of a process that is gone
// (killed with SIGKILL, power loss) and remove them.
#pragma once

#include <string>

namespace armbench {

// Creates and registers (temp_registry.h) a fresh directory "P.tmp-<pid>-<random>" next to
// `final_path`, mode 0777 & ~umask. Throws InputError "<final_path>: cannot write: <reason>"
// (WriteFailed when the file system is full).
std::string CreateTemporaryDir(const std::string& final_path);
// The same for an empty file "P.tmp-<pid>-<random>" (O_EXCL, never through a symlink).
std::string CreateTemporaryFile(const std::string& final_path);

// Removes the siblings "P.tmp-<pid>..." (and the legacy "P.old-<pid>") whose process is no
// longer alive, that belong to this user and are not a committed armbench result.
void RemoveStaleTemporaries(const std::string& final_path);

// True when `dir` is a directory (not a symlink) holding the armbench result marker.
bool IsArmbenchResult(const std::string& dir);

// Name of the marker file OutputDir writes at commit.
inline const char* ResultMarkerName() { return ".armbench-result"; }

}  // namespace armbench
