// Writing an output file atomically: everything goes to "<path>.tmp-<pid>" in the same
// directory, which is renamed to <path> only when complete; on failure (the object is destroyed
// without Commit) the temporary is removed, so <path> is either the old file or the new one.
#pragma once

#include <string>

namespace armbench::video {

class AtomicOutput {
 public:
  // Creates the (empty) temporary now, so an unwritable destination is reported before any
  // work: throws armbench::InputError "<path>: cannot write: <reason>".
  explicit AtomicOutput(const std::string& path);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  // Renames the finished temporary to path(). Throws InputError "<path>: cannot write: ...".
  void Commit();

 private:
  std::string path_, temp_path_;
  bool committed_ = false;
};

}  // namespace armbench::video
