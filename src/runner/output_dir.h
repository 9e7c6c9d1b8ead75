// SPDX-License-Identifier: MIT
// A results directory that never harms what it does not own.
//
// Files go into a private temporary "DIR.tmp-<pid>-<random>" (created exclusively, registered
// for cleanup on SIGINT/SIGTERM, see core/temp_registry.h); Commit() writes the marker
// DIR/.armbench-result and puts the directory in place atomically: renameat2(RENAME_EXCHANGE)
// when DIR exists (then the old result is removed), so DIR always holds the old or the new
// result, never neither. Destroyed without Commit (a failed or interrupted run), the temporary
// is removed and an existing DIR is left as it was.
//
// An existing DIR is replaced only when it is an armbench result (holds the marker); anything
// else (a file, a user's directory) is bad input unless `force`. Never, even with `force`: '/',
// $HOME, the current directory or one of its ancestors, a directory holding one of the run's
// input files, a path whose last component is '.' or '..'.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace armbench {

struct OutputPolicy {
  bool force = false;  // --force: replace an existing path that is not a result
  std::vector<std::string>
      inputs;  // files the run reads (scenario, models): DIR must not hold them
};

class OutputDir {
 public:
  // Checks the destination, removes stale temporaries of dead processes next to it and creates
  // the temporary. Throws InputError naming the path.
  explicit OutputDir(const std::string& final_dir, const OutputPolicy& policy = {});
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // A view of the subdirectory `name` (one safe path component): Path and WriteText relative to
  // it; committed with its parent (the view must not outlive it, and cannot Commit).
  std::unique_ptr<OutputDir> Subdir(const std::string& name) const;

  // Path of a file inside the (temporary) directory; its subdirectories are created. `name` is
  // relative and has no '.'/'..' components.
  std::string Path(const std::string& name) const;
  // Writes a new file; a write error (disk full) throws WriteFailed naming DIR/name (exit 3).
  void WriteText(const std::string& name, const std::string& content) const;
  // Throws RunFailed when the results cannot be put in place, WriteFailed for the marker.
  void Commit();
  const std::string& final_dir() const { return final_; }
  // `message` with the temporary's path replaced by the final one (for errors of writers that
  // were given a Path()).
  std::string NameOutputs(std::string message) const;

 private:
  OutputDir(const OutputDir& parent, const std::string& subdir);
  void CheckDestination(const OutputPolicy& policy) const;

  std::string final_;  // as the user sees it, e.g. results/runs/arm3_sim1 (a view: .../<subdir>)
  std::string tmp_;    // the temporary root (a view: .../<subdir>)
  bool owner_ = true;  // false for a Subdir view
  bool force_ = false;
  bool committed_ = false;
};

// Throws InputError "<what>: expected a single path component of [A-Za-z0-9._+=-], got '...'"
// unless `name` is one ('.' and '..' are not).
void CheckPathComponent(const std::string& name, const std::string& what);

}  // namespace armbench
