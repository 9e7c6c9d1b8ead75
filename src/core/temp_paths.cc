// SPDX-License-Identifier: MIT
#include "core/temp_paths.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <random>

#include "core/error.h"
#include "core/temp_registry.h"

namespace armbench {
namespace fs = std::filesystem;
namespace {

std::string RandomSuffix() {
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device device;  // a local source: no shared generator state
  std::uniform_int_distribution<int> pick(0, sizeof(kAlphabet) - 2);
  std::string s;
  for (int i = 0; i < 8; ++i) s += kAlphabet[pick(device)];
  return s;
}

bool ProcessAlive(long pid) {
  if (pid <= 0) return true;  // not ours to judge
  if (pid == getpid()) return true;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// The pid in "<base><tag><digits>[-...]", or -1 when `name` is not such a temporary.
long TemporaryPid(const std::string& name, const std::string& base, const std::string& tag) {
  const std::string prefix = base + tag;
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  size_t i = prefix.size();
  long pid = 0;
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) {
    if (pid > 100000000) return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  if (i == prefix.size()) return -1;
  if (i != name.size() && name[i] != '-') return -1;
  return pid;
}

}  // namespace

bool IsArmbenchResult(const std::string& dir) {
  struct stat st;
  if (lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return false;
  const std::string marker = dir + "/" + ResultMarkerName();
  return lstat(marker.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

namespace {

// Creates a fresh "P.tmp-<pid>-<random>" with `create` (0 or -1 with errno, EEXIST for a name
// taken) and registers it.
std::string CreateTemporary(const std::string& final_path,
                            const std::function<int(const std::string&)>& create) {
  if (CleanupInProgress()) throw InputError(final_path + ": interrupted");
  const std::string prefix = final_path + ".tmp-" + std::to_string(getpid()) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string tmp = prefix + RandomSuffix();
    if (create(tmp) == 0) {
      RegisterTemporary(tmp);
      return tmp;
    }
    if (errno == ENOSPC || errno == EDQUOT || errno == EIO)  // a write error, not bad input
      throw WriteFailed(final_path + ": cannot write: " + std::strerror(errno));
    if (errno != EEXIST) throw InputError(final_path + ": cannot write: " + std::strerror(errno));
  }
  throw InputError(final_path + ": cannot write: no free temporary name");
}

}  // namespace

std::string CreateTemporaryDir(const std::string& final_path) {
  return CreateTemporary(final_path, [](const std::string& p) { return mkdir(p.c_str(), 0777); });
}

std::string CreateTemporaryFile(const std::string& final_path) {
  return CreateTemporary(final_path, [](const std::string& p) {
    const int fd = open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    return fd < 0 ? -1 : close(fd);
  });
}

void RemoveStaleTemporaries(const std::string& final_path) {
  const fs::path p(final_path);
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string base = p.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long pid = TemporaryPid(name, base, ".tmp-");
    if (pid < 0) pid = TemporaryPid(name, base, ".old-");
    if (pid < 0 || ProcessAlive(pid)) continue;
    struct stat st;
    const std::string path = it->path().string();
    if (lstat(path.c_str(), &st) != 0 || st.st_uid != geteuid()) continue;
    if (IsArmbenchResult(path)) continue;  // a result someone named like a temporary
    std::error_code remove_ec;
    fs::remove_all(path, remove_ec);  // never follows symlinks
  }
}

}  // namespace armbench
