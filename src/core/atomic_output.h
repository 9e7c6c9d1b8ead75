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
  // Creates the temporary directory now, so an unwritable destination is reported before any
  // work: throws InputError "<path>: cannot write: <reason>" (an existing <path> must be a
  // regular file), or WriteFailed when the file system is full.
  explicit AtomicOutput(const std::string& path);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& path() const { return path_; }
  // Where the writer writes; same file name (and extension) as path().
  const std::string& temp_path() const { return temp_path_; }
  // Renames the finished temporary to path(). Throws WriteFailed "<path>: cannot write: ...".
  void Commit();

 private:
  std::string path_, temp_dir_, temp_path_;
  bool committed_ = false;
};

// Writes `content` to `path` through an AtomicOutput: a reader (or an interrupt) sees the old
// file or the whole new one. Throws WriteFailed "<path>: cannot write: <reason>" (disk full),
// InputError when <path> cannot be a file (a directory, a missing parent).
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace armbench
