// Writing an output file atomically and safely: the file is written as
// "<path>.tmp-<pid>-<random>/<name>", inside a private directory created exclusively next to
// <path> (so no planted file or symlink can be followed, whatever the writer library opens),
// registered for cleanup on SIGINT/SIGTERM (core/temp_registry.h), and renamed to <path> only
// when complete. On failure (destroyed without Commit) the temporary is removed, so <path> is
// either the old file or the new one. Stale temporaries of dead processes next to <path> are
// removed first.
#pragma once

#include <string>

namespace armbench::video {

class AtomicOutput {
 public:
  // Creates the temporary directory now, so an unwritable destination is reported before any
  // work: throws armbench::InputError "<path>: cannot write: <reason>"; an existing <path>
  // must be a regular file.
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

}  // namespace armbench::video
