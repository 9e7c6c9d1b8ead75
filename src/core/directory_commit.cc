// SPDX-License-Identifier: MIT
#include "core/directory_commit.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/temp_paths.h"
#include "core/temp_registry.h"

namespace armbench {
namespace fs = std::filesystem;
namespace {

bool NotSupported(int err) { return err == EINVAL || err == ENOSYS || err == ENOTSUP; }

// Removes a replaced directory, its marker first (see the header).
void RemoveReplaced(const std::string& dir) {
  unlink((dir + "/" + ResultMarkerName()).c_str());
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// No atomic exchange on this file system: two renames, with a short window without the
// directory.
void ReplaceByTwoRenames(const std::string& tmp, const std::string& final_dir,
                         const std::string& moved) {
  RegisterTemporary(tmp);
  const std::string old = tmp + "-old";
  RegisterTemporary(old);
  if (rename(final_dir.c_str(), old.c_str()) != 0) throw RunFailed(moved + std::strerror(errno));
  int err = 0;
  ReleaseTemporary(tmp, [&] { err = rename(tmp.c_str(), final_dir.c_str()) != 0 ? errno : 0; });
  if (err != 0) throw RunFailed(moved + std::strerror(err));
  RemoveReplaced(old);
  ReleaseTemporary(old);
}

void Replace(const std::string& tmp, const std::string& final_dir, const std::string& moved) {
  int err = 0;
  ReleaseTemporary(tmp, [&] {
    if (renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, final_dir.c_str(), RENAME_EXCHANGE) != 0)
      err = errno;
  });
  if (err != 0 && NotSupported(err)) return ReplaceByTwoRenames(tmp, final_dir, moved);
  if (err != 0) {
    RegisterTemporary(tmp);
    throw RunFailed(moved + std::strerror(err));
  }
  RemoveReplaced(tmp);  // tmp now holds the old content
}

void PutNew(const std::string& tmp, const std::string& final_dir, const std::string& moved) {
  int err = 0;
  ReleaseTemporary(tmp, [&] {
    if (renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, final_dir.c_str(), RENAME_NOREPLACE) != 0)
      err = errno;
    if (err != 0 && NotSupported(err)) err = rename(tmp.c_str(), final_dir.c_str()) ? errno : 0;
  });
  if (err != 0) {
    RegisterTemporary(tmp);
    throw RunFailed(moved + std::strerror(err));
  }
}

}  // namespace

void CommitDirectory(const std::string& tmp, const std::string& final_dir) {
  const std::string moved = final_dir + ": cannot move the results into place: ";
  struct stat st;
  if (lstat(final_dir.c_str(), &st) == 0)
    Replace(tmp, final_dir, moved);
  else
    PutNew(tmp, final_dir, moved);
}

}  // namespace armbench
