// SPDX-License-Identifier: MIT
// Headless clips of finished runs. A track takes, from the run's record, one Frame every 1/fps
// s of simulated time (joint angles and the numbers for the overlay; video/run_track.h); this
// module renders those frames offscreen (OSMesa) with its own mjData,
// posing the arm with mj_kinematics (never mj_forward, which would call the controller), and
// encodes them to H.264 MP4. Rendering therefore cannot change the run's results.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace armbench::video {

struct Frame {
  double t = 0;                // simulated time [s]
  std::vector<double> qpos;    // model qpos at t (size nq)
  std::vector<double> values;  // overlay table, row-major: n_joints rows x columns.size()
};

struct Track {
  const mjModel* model = nullptr;  // read-only; must outlive the call (or be held below)
  std::shared_ptr<const mjModel> model_holder;  // keeps `model` alive when the track owns it
  std::string label;                 // viewport label, e.g. "sofpd_s" or the scenario name
  std::string subtitle;              // second line, e.g. "controller sofpd_s" / "observers ..."
  std::vector<double> ghost_qpos;    // empty: no ghost; else a translucent arm drawn at this qpos
  std::vector<std::string> columns;  // overlay column headers, e.g. {"e [rad]"} or {"tau", "stsmo"}
  std::vector<Frame> frames;         // in time order, one per 1/fps s of simulated time
  // Torque-limit marking: the table column holding a joint torque (-1: none) and each joint's
  // limit; a value beyond it is drawn red (e.g. LOPD+S exceeding tau_max, claim C2).
  int limit_column = -1;
  std::vector<double> limits;
};

// Plot strip under each tile (plot_strip.h): none, tracking/estimation error, or torque.
enum class StripKind { kNone, kError, kTorque };

// --camera shared: one camera framing all runs, the same in every tile.
inline constexpr const char* kSharedCamera = "shared";

struct ClipOptions {
  int width = 640;     // whole clip width [px], even
  int height = 480;    // whole clip height [px], even
  double fps = 30;     // frames per simulated second
  // "" = per tile a free camera following its own arm; kSharedCamera = one free camera for
  // every tile, framing every arm over the whole clip (tiles compare by eye); else an MJCF
  // camera name.
  std::string camera;
  double t_from = 0;   // clip covers recorded frames with t_from <= t <= t_to [s]
  double t_to = 1e300;
  bool overlays = true;  // caption and table in the panel under each tile (off: panel empty)
  StripKind strip = StripKind::kNone;  // --strip error|torque
  bool progress = false;  // progress bar with ETA on stderr (the CLI sets it when stderr is a tty)
};

// Where each checked option came from, prefixed to its error: "--size 641x480",
// "scenarios/x.json: video.fps", ... (empty: no prefix).
struct ClipOrigins {
  std::string size, fps, camera;
};

// Validates options for these models: even sizes > 0, fps > 0, camera exists in every model.
// Each message names the option's origin. Throws armbench::InputError.
void ValidateClipOptions(const ClipOptions& options, const std::vector<const mjModel*>& models,
                         const ClipOrigins& origins);
// The same with one origin for all three ("--video").
void ValidateClipOptions(const ClipOptions& options, const std::vector<const mjModel*>& models,
                         const std::string& origin);

// Renders the tracks side by side (one viewport each, with its label) into an H.264 MP4 at
// `path`. Written to a temporary name in the same directory and renamed when complete: a
// failure leaves no file under `path`. Throws armbench::InputError (e.g. unwritable path,
// size above the GL limit) or std::runtime_error.
void WriteClip(const std::vector<Track>& tracks, const ClipOptions& options,
               const std::string& path);

// Renders one still at simulated time t (the nearest recorded frame) as PNG, same layout.
void WriteStill(const std::vector<Track>& tracks, const ClipOptions& options, double t,
                const std::string& path);

}  // namespace armbench::video
