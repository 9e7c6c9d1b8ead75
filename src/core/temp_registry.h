// SPDX-License-Identifier: MIT
// Cleanup of temporary outputs on SIGINT/SIGTERM/SIGHUP.
//
// Every temporary file or directory armbench creates for an output (OutputDir, AtomicOutput) is
// registered here while it exists. InstallSignalCleanup() blocks those signals in the calling
// thread (and so in every thread created afterwards) and starts one thread that waits for them
// with sigwait(); on a signal it removes every registered temporary and ends the process with
// 128 + signal (130, 143, 129). Removal runs on an ordinary thread, not in a signal handler, so
// it may take the mutex and use std::filesystem.
//
// The registry is the one piece of process-wide mutable state besides the mjcb_control
// trampoline: a signal is delivered to the process, not to the object that owns a temporary,
// so the set of live temporaries must be reachable from the one thread that receives it.
#pragma once

#include <functional>
#include <string>

namespace armbench {

// Call once, from the main thread, before any other thread is started (threads inherit the
// blocked signal mask). Later calls do nothing.
void InstallSignalCleanup();

// A temporary path removed (recursively, never following symlinks) if the process is
// interrupted while registered.
void RegisterTemporary(const std::string& path);
// Unregisters `path`, running `move_into_place` (a rename) first under the registry's lock, so
// an interrupt either removes the temporary before the rename or finds it already in place.
void ReleaseTemporary(const std::string& path, const std::function<void()>& move_into_place = {});

// True once an interrupt is being handled: new temporaries must not be created.
bool CleanupInProgress();

}  // namespace armbench
