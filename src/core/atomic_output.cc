// SPDX-License-Identifier: MIT
#include "core/atomic_output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/temp_paths.h"
#include "core/temp_registry.h"
#include "core/write_file.h"

namespace armbench {
namespace {

[[noreturn]] void CannotWrite(const std::string& path, const std::string& reason) {
  throw InputError(path + ": cannot write: " + reason);
}

}  // namespace

AtomicOutput::AtomicOutput(const std::string& path, Temporary temporary) : path_(path) {
  if (path.empty()) CannotWrite("<output>", "empty path");
  const std::string name = std::filesystem::path(path).filename().string();
  if (name.empty() || name == "." || name == "..") CannotWrite(path, "is a directory");
  struct stat st;
  if (lstat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) CannotWrite(path, "is a directory");
    if (!S_ISREG(st.st_mode)) CannotWrite(path, "exists and is not a regular file");
  }
  RemoveStaleTemporaries(path);
  beside_ = temporary == Temporary::kBesidePath;
  temp_dir_ = beside_ ? CreateTemporaryFile(path) : CreateTemporaryDir(path);
  temp_path_ = beside_ ? temp_dir_ : temp_dir_ + "/" + name;
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove_all(temp_dir_, ec);
  ReleaseTemporary(temp_dir_);
}

void AtomicOutput::Commit() {
  int err = 0;
  ReleaseTemporary(temp_dir_, [&] {
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) err = errno;
  });
  if (err != 0) {
    RegisterTemporary(temp_dir_);
    throw WriteFailed(path_ + ": cannot write: " + std::strerror(err));
  }
  committed_ = true;
  if (!beside_) rmdir(temp_dir_.c_str());
}

void AtomicOutput::Write(const std::string& content) const {
  if (beside_)
    WriteCreatedFile(temp_path_, path_, content);
  else
    WriteNewFile(temp_path_, path_, content);
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicOutput output(path);
  output.Write(content);
  output.Commit();
}

}  // namespace armbench
