#include "runner/csv_writer.h"

#include <charconv>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace armbench {

void WriteTimeseriesCsv(const Record& r, int every, const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  std::string line;
  for (int c = 0; c < r.layout.cols; ++c) line += (c ? "," : "") + r.layout.names[c];
  line += '\n';
  std::fwrite(line.data(), 1, line.size(), f.get());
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
    if (std::fwrite(line.data(), 1, line.size(), f.get()) != line.size())
      throw std::runtime_error(path + ": write failed");
  }
  if (std::fflush(f.get()) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace armbench
