// SPDX-License-Identifier: MIT
// Writing a new file in one piece, with the reason of a failure.
#pragma once

#include <string>

namespace armbench {

// Creates `path` (exclusively, never through a symlink) and writes `content` to it. A failure
// (disk full, I/O error) throws WriteFailed "<shown>: cannot write: <errno text>"; `shown` is
// the name the user knows the file by (the final path of a temporary).
void WriteNewFile(const std::string& path, const std::string& shown, const std::string& content);

// The same into the empty file `path` this process created exclusively (CreateTemporaryFile),
// opened without following a symlink.
void WriteCreatedFile(const std::string& path, const std::string& shown,
                      const std::string& content);

}  // namespace armbench
