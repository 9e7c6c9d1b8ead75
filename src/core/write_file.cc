// SPDX-License-Identifier: MIT
#include "core/write_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace armbench {

namespace {

// Opens `path` with `flags` and writes all of `content`, every write and the close checked.
void WriteWhole(const std::string& path, int flags, const std::string& shown,
                const std::string& content) {
  const auto fail = [&shown](const std::string& why) {
    throw WriteFailed(shown + ": cannot write: " + why);
  };
  const int fd = open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC | flags, 0666);
  if (fd < 0) fail(std::strerror(errno));
  for (size_t done = 0; done < content.size();) {
    const ssize_t n = write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "short write";
      close(fd);
      fail(why);
    }
    done += static_cast<size_t>(n);
  }
  if (close(fd) != 0) fail(std::strerror(errno));
}

}  // namespace

void WriteNewFile(const std::string& path, const std::string& shown, const std::string& content) {
  WriteWhole(path, O_CREAT | O_EXCL, shown, content);
}

void WriteCreatedFile(const std::string& path, const std::string& shown,
                      const std::string& content) {
  WriteWhole(path, O_TRUNC, shown, content);
}

}  // namespace armbench
