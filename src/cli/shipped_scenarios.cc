// SPDX-License-Identifier: MIT
#include "cli/shipped_scenarios.h"

#include <filesystem>
#include <vector>

#include "build_info.h"

namespace armbench {
namespace {

namespace fs = std::filesystem;

// The data directories in the order searched: the installed tree next to this program, then
// the source tree of a build that was not installed.
std::vector<fs::path> DataDirs() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "armbench");
  dirs.push_back(ARMBENCH_SOURCE_DIR);
  return dirs;
}

}  // namespace

std::string ShippedScenarioPath(const std::string& arg) {
  std::error_code ec;
  if (arg.empty() || fs::exists(arg, ec) || arg.find('/') != std::string::npos ||
      fs::path(arg).extension() == ".json")
    return arg;
  for (const fs::path& dir : DataDirs()) {
    const fs::path candidate = dir / "scenarios" / (arg + ".json");
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return arg;
}

}  // namespace armbench
