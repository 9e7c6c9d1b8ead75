#include "runner/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.h"

namespace armbench {
namespace {

// A write error (disk full) means the run's results cannot be kept: exit 3.
[[noreturn]] void CannotWrite(const std::string& path) {
  throw WriteFailed(path + ": cannot write: " + std::strerror(errno));
}

}  // namespace

void WriteTimeseriesCsv(const Record& r, int every, const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) CannotWrite(path);
  std::string line;
  for (int c = 0; c < r.layout.cols; ++c) line += (c ? "," : "") + r.layout.names[c];
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), f.get()) != line.size()) CannotWrite(path);
  char buf[32];
  for (long k = 0; k < r.rows; k += every) {
    line.clear();
    const double* row = r.Row(k);
    for (int c = 0; c < r.layout.cols; ++c) {
      if (c) line += ',';
      auto res = std::to_chars(buf, buf + sizeof(buf), row[c]);
      line.append(buf, res.ptr);
    }
    line += '\n';
    if (std::fwrite(line.data(), 1, line.size(), f.get()) != line.size()) CannotWrite(path);
  }
  if (std::fclose(f.release()) != 0) CannotWrite(path);
}

}  // namespace armbench
