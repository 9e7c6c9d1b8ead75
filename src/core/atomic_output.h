// SPDX-License-Identifier: MIT
// Writing an output file atomically and safely, the one way armbench writes a single file
// outside a results directory (clips, stills, golden files, shard records, report pages): the file is written as
// "<path>.tmp-<pid>-<random>/<name>", inside a private directory created exclusively next to
// <path> (so no planted file or symlink can be followed, whatever the writer library opens),
// registered for cleanup on SIGINT/SIGTERM (core/temp_registry.h), and renamed to <path> only
// when complete. On failure (destroyed without Commit) the temporary is removed, so <path> is
// either the old file or the new one. Stale temporaries of dead processes next to <path> are
// removed first.
#pragma once

#include <string>

namespace armbench {

class AtomicOutput {
 public:
  // kPrivateDirectory: the temporary is "<path>.tmp-<pid>-<random>/<name>" (any writer library).
  // kBesidePath: the temporary is the file "<path>.tmp-<pid>-<random>" itself, in <path>'s own
  // directory, for a file that is read back before Commit where relative paths inside it must
  // resolve as they will at <path> (an MJCF model naming its meshes). Only for content written
  // with WriteNewFile (exclusive creation, never through a symlink).
  enum class Temporary { kPrivateDirectory, kBesidePath };

  // Creates the temporary directory now (kBesidePath: the empty temporary file), so an unwritable
  // destination is reported before any work: throws InputError "<path>: cannot write:
  // <reason>" (an existing <path> must be a regular file), or WriteFailed when the file system
  // is full.
  explicit AtomicOutput(const std::string& path,
                        Temporary temporary = Temporary::kPrivateDirectory);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& path() const { return path_; }
  // Where the writer writes; same file name (and extension) as path().
  const std::string& temp_path() const { return temp_path_; }
  // Writes `content` as the whole temporary file (a failure: WriteFailed naming path()).
  void Write(const std::string& content) const;
  // Renames the finished temporary to path(). Throws WriteFailed "<path>: cannot write: ...".
  void Commit();

 private:
  std::string path_, temp_dir_, temp_path_;  // kBesidePath: temp_dir_ == temp_path_
  bool beside_ = false;
  bool committed_ = false;
};

// Writes `content` to `path` through an AtomicOutput: a reader (or an interrupt) sees the old
// file or the whole new one. Throws WriteFailed "<path>: cannot write: <reason>" (disk full),
// InputError when <path> cannot be a file (a directory, a missing parent).
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace armbench
