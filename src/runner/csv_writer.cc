// SPDX-License-Identifier: MIT
#include "runner/csv_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace armbench {
namespace {

// Longest shortest-round-trip double: sign, 17 digits, point, "e-308" = 24 characters.
constexpr size_t kMaxNumberChars = 24;
constexpr size_t kBufferBytes = size_t{1} << 20;  // one write(2) per MiB

// A file written through one large buffer with write(2); every write and the close checked.
class BufferedFile {
 public:
  explicit BufferedFile(const std::string& path)
      : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)) {
    if (fd_ < 0) Fail();
    buffer_.resize(kBufferBytes);
  }
  ~BufferedFile() {
    if (fd_ >= 0) ::close(fd_);  // only after a failure: Close() has not run
  }
  BufferedFile(const BufferedFile&) = delete;
  BufferedFile& operator=(const BufferedFile&) = delete;

  // Room for at least `bytes` more characters at Cursor(), flushing first when needed.
  char* Reserve(size_t bytes) {
    if (buffer_.size() - used_ < bytes) Flush();
    if (buffer_.size() < bytes) buffer_.resize(bytes);
    return buffer_.data() + used_;
  }
  void Commit(char* end) { used_ = static_cast<size_t>(end - buffer_.data()); }

  void Close() {
    Flush();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) Fail();
  }

 private:
  void Flush() {
    const char* p = buffer_.data();
    size_t left = used_;
    while (left > 0) {
      const ssize_t w = ::write(fd_, p, left);
      if (w < 0 && errno == EINTR) continue;
      if (w < 0) Fail();
      if (w == 0) {
        errno = ENOSPC;
        Fail();
      }
      p += w;
      left -= static_cast<size_t>(w);
    }
    used_ = 0;
  }
  // A write error (disk full) means the run's results cannot be kept: exit 3 (WriteFailed).
  [[noreturn]] void Fail() const {
    throw WriteFailed(path_ + ": cannot write: " + std::strerror(errno));
  }

  std::string path_;
  int fd_;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

}  // namespace

void WriteTimeseriesCsv(const Record& r, int every, const std::string& path) {
  BufferedFile f(path);
  std::string header;
  for (int c = 0; c < r.layout.cols; ++c) header += (c ? "," : "") + r.layout.names[c];
  header += '\n';
  char* out = f.Reserve(header.size());
  f.Commit(std::copy(header.begin(), header.end(), out));
  const int cols = r.layout.cols;
  const size_t max_row = static_cast<size_t>(cols) * (kMaxNumberChars + 1) + 1;
  for (long k = 0; k < r.rows; k += every) {
    const double* row = r.Row(k);
    char* p = f.Reserve(max_row);
    char* const end = p + max_row;
    for (int c = 0; c < cols; ++c) {
      if (c) *p++ = ',';
      p = std::to_chars(p, end, row[c]).ptr;  // shortest form that round-trips exactly
    }
    *p++ = '\n';
    f.Commit(p);
  }
  f.Close();
}

}  // namespace armbench
