// SPDX-License-Identifier: MIT
#include "core/temp_registry.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <system_error>
#include <thread>

namespace armbench {
namespace {

struct Registry {
  std::mutex mutex;
  std::set<std::string> paths;
  std::atomic<bool> cleaning{false};
};

// The one justified global (see the header): reachable from the signal-waiting thread.
Registry& TheRegistry() {
  static Registry* registry = new Registry;  // never destroyed: the waiter may outlive main()
  return *registry;
}

sigset_t CleanupSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

// Removes `path`; retried because a worker thread may still create a file inside it between
// listing and rmdir. Nothing can recreate the root (temporaries are made with mkdir/O_EXCL
// once, and CleanupInProgress() stops new ones), so the loop ends.
void RemoveTree(const std::string& path) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return;
  }
}

void WaitAndClean() {
  const sigset_t set = CleanupSignals();
  int sig = 0;
  while (sigwait(&set, &sig) != 0) {
  }
  Registry& r = TheRegistry();
  r.cleaning = true;
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const std::string& p : r.paths) RemoveTree(p);
  _exit(128 + sig);  // not exit(): other threads are still running, no static destructors
}

}  // namespace

void InstallSignalCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    const sigset_t set = CleanupSignals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(WaitAndClean).detach();
  });
}

void RegisterTemporary(const std::string& path) {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.paths.insert(path);
}

void ReleaseTemporary(const std::string& path, const std::function<void()>& move_into_place) {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (move_into_place) move_into_place();
  r.paths.erase(path);
}

bool CleanupInProgress() { return TheRegistry().cleaning; }

}  // namespace armbench
