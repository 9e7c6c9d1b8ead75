// SPDX-License-Identifier: MIT
#include "runner/output_dir.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <system_error>

#include "build_info.h"
#include "core/directory_commit.h"
#include "core/error.h"
#include "core/temp_paths.h"
#include "core/temp_registry.h"
#include "core/write_file.h"

namespace armbench {
namespace fs = std::filesystem;
namespace {

std::string Errno() { return std::strerror(errno); }

// True when `a` is `b` or one of its ancestors (both absolute and normalised).
bool IsSameOrAncestor(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib) {
    if (ia->empty()) continue;  // a trailing separator
    if (ib == b.end() || *ia != *ib) return false;
  }
  return true;
}

fs::path Resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p, ec).lexically_normal() : r;
}

bool Exists(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0;
}

// Creates each component of `rel` below the existing directory `root` (never `root` itself,
// which an interrupt may have removed).
void MakeSubdirs(const std::string& root, const fs::path& rel, const std::string& shown) {
  std::string dir = root;
  for (const auto& part : rel) {
    dir += "/" + part.string();
    if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
      throw WriteFailed(shown + ": cannot create directory: " + Errno());
  }
}

std::string MarkerLine() {
  char time[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(time, sizeof(time), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string("{\"armbench_result\": 1, \"version\": \"") + ARMBENCH_VERSION +
         "\", \"pid\": " + std::to_string(getpid()) + ", \"time\": \"" + time + "\"}\n";
}

}  // namespace

void CheckPathComponent(const std::string& name, const std::string& what) {
  bool ok = !name.empty() && name != "." && name != ".." && name.size() <= 255;
  for (char c : name)
    ok = ok && ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                std::strchr("._+=-", c));
  if (!ok)
    throw InputError(what + ": expected a single path component of [A-Za-z0-9._+=-], got '" + name +
                     "'");
}

OutputDir::OutputDir(const std::string& final_dir, const OutputPolicy& policy) {
  if (final_dir.empty()) throw InputError("--out: expected a directory path, got ''");
  std::string raw = final_dir;
  while (raw.size() > 1 && raw.back() == '/') raw.pop_back();
  const std::string last = fs::path(raw).filename().string();
  if (raw == "/" || last == "." || last == ".." || last.empty())
    throw InputError(final_dir + ": expected a directory to create, not '/', '.' or '..'");
  final_ = fs::path(raw).lexically_normal().string();
  force_ = policy.force;
  CheckDestination(policy);
  const fs::path parent = fs::path(final_).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw InputError(final_ + ": cannot create the output: " + ec.message());
  RemoveStaleTemporaries(final_);
  tmp_ = CreateTemporaryDir(final_);
}

OutputDir::OutputDir(const OutputDir& parent, const std::string& subdir)
    : final_(parent.final_ + "/" + subdir), tmp_(parent.tmp_ + "/" + subdir), owner_(false) {
  if (mkdir(tmp_.c_str(), 0777) != 0 && errno != EEXIST)
    throw WriteFailed(final_ + ": cannot create directory: " + Errno());
}

void OutputDir::CheckDestination(const OutputPolicy& policy) const {
  const fs::path target = Resolved(final_);
  std::error_code ec;
  const auto refuse = [&](const std::string& what) {
    throw InputError(final_ + ": refusing to write the results over " + what +
                     "; choose another --out");
  };
  if (target == target.root_path()) refuse("'/'");
  const fs::path cwd = Resolved(fs::current_path(ec));
  if (IsSameOrAncestor(target, cwd)) refuse("the current directory or one of its ancestors");
  if (const char* home = std::getenv("HOME"); home && *home && target == Resolved(home))
    refuse("$HOME");
  for (const std::string& input : policy.inputs)
    if (!input.empty() && IsSameOrAncestor(target, Resolved(input)))
      refuse("'" + input + "', an input of this run");
  for (fs::path up = target.parent_path(); up != up.root_path() && !up.empty();
       up = up.parent_path())
    if (IsArmbenchResult(up.string()) && !policy.force)
      throw InputError(final_ + ": is inside the armbench result '" + up.string() +
                       "'; choose another --out (or pass --force)");
  if (Exists(final_) && !IsArmbenchResult(final_) && !policy.force)
    throw InputError(final_ + ": exists and is not an armbench result (no " + ResultMarkerName() +
                     "); choose another --out or pass --force to replace it");
}

OutputDir::~OutputDir() {
  if (!owner_ || committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  ReleaseTemporary(tmp_);
}

std::unique_ptr<OutputDir> OutputDir::Subdir(const std::string& name) const {
  CheckPathComponent(name, final_ + ": subdirectory");
  return std::unique_ptr<OutputDir>(new OutputDir(*this, name));
}

std::string OutputDir::Path(const std::string& name) const {
  const fs::path rel = fs::path(name).lexically_normal();
  bool inside = !rel.empty() && rel.is_relative();
  for (const auto& part : rel) inside = inside && part != ".." && part != ".";
  if (!inside) throw InputError(final_ + ": '" + name + "' is not a path inside the output");
  MakeSubdirs(tmp_, rel.parent_path(), final_ + "/" + rel.parent_path().string());
  return tmp_ + "/" + rel.string();
}

void OutputDir::WriteText(const std::string& name, const std::string& content) const {
  WriteNewFile(Path(name), final_ + "/" + name, content);
}

std::string OutputDir::NameOutputs(std::string message) const {
  for (size_t p; (p = message.find(tmp_)) != std::string::npos;)
    message.replace(p, tmp_.size(), final_);
  return message;
}

void OutputDir::Commit() {
  ARMBENCH_DEMAND(owner_ && !committed_);
  WriteText(ResultMarkerName(), MarkerLine());
  // The destination may have changed during the run: the same rule as at the start.
  const bool replace = Exists(final_);
  if (replace && !IsArmbenchResult(final_) && !force_)
    throw RunFailed(final_ +
                    ": appeared during the run and is not an armbench result; results "
                    "not written");
  CommitDirectory(tmp_, final_);
  committed_ = true;
}

}  // namespace armbench
