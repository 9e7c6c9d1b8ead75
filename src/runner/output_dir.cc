#include "runner/output_dir.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace armbench {
namespace fs = std::filesystem;

OutputDir::OutputDir(const std::string& final_dir)
    : final_(fs::path(final_dir).lexically_normal().string()) {
  while (final_.size() > 1 && final_.back() == '/') final_.pop_back();
  tmp_ = final_ + ".tmp-" + std::to_string(getpid());
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  fs::create_directories(tmp_, ec);
  if (ec) throw InputError(final_ + ": cannot create output directory: " + ec.message());
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

std::string OutputDir::Path(const std::string& name) const {
  fs::path p = fs::path(tmp_) / name;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  return p.string();
}

void OutputDir::WriteText(const std::string& name, const std::string& content) const {
  const std::string path = Path(name);
  std::ofstream out(path, std::ios::binary);
  out << content;
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void OutputDir::Commit() {
  std::error_code ec;
  const std::string old = final_ + ".old-" + std::to_string(getpid());
  if (fs::exists(final_)) {
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error(final_ + ": cannot replace previous results: " + ec.message());
  }
  fs::rename(tmp_, final_, ec);
  if (ec) throw std::runtime_error(final_ + ": cannot move results into place: " + ec.message());
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace armbench
