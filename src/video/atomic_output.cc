#include "video/atomic_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace armbench::video {
namespace {

[[noreturn]] void CannotWrite(const std::string& path, const std::string& reason) {
  throw InputError(path + ": cannot write: " + reason);
}

}  // namespace

AtomicOutput::AtomicOutput(const std::string& path)
    : path_(path), temp_path_(path + ".tmp-" + std::to_string(getpid())) {
  if (path.empty()) CannotWrite("<output>", "empty path");
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) CannotWrite(path, "is a directory");
  const int fd = open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) CannotWrite(path, std::strerror(errno));
  close(fd);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicOutput::Commit() {
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) CannotWrite(path_, std::strerror(errno));
  committed_ = true;
}

}  // namespace armbench::video
