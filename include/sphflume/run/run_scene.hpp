#pragma once
// One run of a scene: build, time loop (step, stability watch, snapshots, gauges, checkpoints, progress),
// and the run.json summary (run_summary.hpp), the one place a run's figures are written.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sphflume/io/checkpoint.hpp"
#include "sphflume/io/gauge_recorder.hpp"
#include "sphflume/solver/integrator.hpp"
#include "sphflume/io/scene.hpp"
#include "sphflume/run/breaking_record.hpp"
#include "sphflume/run/run_status.hpp"

namespace sphflume {

struct RunOptions {
  std::string out_dir;          // empty: no files (tests)
  int threads = 0;              // 0: OpenMP default
  bool progress = true;         // progress lines on stderr
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop cleanly after the current step
  // Called after every step with the integrator (tests and in-run probes).
  std::function<void(const Integrator&)> on_step;
  // Builds the paddle's motion for a scene with [paddle] (the app wires wavegen here; the core knows only
  // BoundaryMotion). Required when the scene has a paddle.
  std::function<std::unique_ptr<BoundaryMotion>(const Scene&)> make_paddle;
  // Go on from out_dir/checkpoint.h5 (written by a run of the same resolved scene): particles.h5 and
  // gauges.csv are cut back to what the checkpoint had seen and continued; the result is the one the
  // uninterrupted run would have given, bit for bit.
  bool resume = false;
  // Wall-clock seconds between checkpoints (0: none); one is also written when the run is stopped by the
  // user. A run that finishes removes its checkpoint.
  double checkpoint_every = 600.0;
};

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string cause;              // unstable or failed in a step: what, step, time, particle
  // The one line run.json's "stability" and the app print: "ok", "stopped by user", or the cause.
  std::string stability() const;
  long steps = 0;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;       // over all segments of a resumed run
  double particle_steps_per_second = 0.0;
  double dt_min = 0.0, dt_mean = 0.0, dt_max = 0.0;
  std::size_t fluid = 0, boundary = 0;
  int threads = 1;                // OpenMP threads of each process
  int processes = 1;              // MPI processes sharing the run (docs/parallel.md)
  int snapshots = 0;
  int segments = 1;               // runs that made this result (a resumed run counts its earlier ones)
  std::string fingerprint;        // scene_fingerprint() of the scene run
  std::vector<GaugeStatistics> gauges;  // over the scene's analysis window
  std::vector<RemovedParticle> removed;  // in the order they were taken out
  DensityExtremes density;        // the largest abs(rho - rho0) / rho0 of fluid and walls over the run
  std::optional<BreakingSummary> breaking;  // with [breaking]: what it did over the analysis window
};

// Throws std::runtime_error naming the checkpoint when opt.resume finds none, or one of another scene.
RunResult run_scene(const Scene& scene, const RunOptions& opt);

// Version and build type as run.json and checkpoints record them.
const char* sphflume_version();
std::string build_description();

}  // namespace sphflume
