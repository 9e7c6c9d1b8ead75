// A results directory written atomically: files go into "<dir>.tmp-<pid>" and the whole
// directory is renamed to <dir> by Commit(). Destroyed without Commit (a failed or interrupted
// run), the temporary directory is removed and an existing <dir> is left as it was.
#pragma once

#include <string>

namespace armbench {

class OutputDir {
 public:
  // Throws InputError when the directory cannot be created.
  explicit OutputDir(const std::string& final_dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Path of a file inside the (temporary) directory; subdirectories are created.
  std::string Path(const std::string& name) const;
  void WriteText(const std::string& name, const std::string& content) const;
  void Commit();
  const std::string& final_dir() const { return final_; }

 private:
  std::string final_, tmp_;
  bool committed_ = false;
};

}  // namespace armbench
