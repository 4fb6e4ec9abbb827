#pragma once
// Checkpoints: everything a stopped run needs to go on bit for bit, in one HDF5 file (checkpoint.h5 in the
// run directory), written to a temporary name and renamed so that a checkpoint on disk is always whole, and
// ending in a checksum of its bytes that the reader checks before the HDF5 library sees the file.
#include <string>
#include <vector>

#include "sphflume/solver/integrator.hpp"
#include "sphflume/solver/stability.hpp"

namespace sphflume {

// A fluid particle that `stability.leaked = "remove"` took out of the run.
struct RemovedParticle {
  int id = 0;
  double t = 0.0, x = 0.0, z = 0.0;
  std::string where;  // "outside the tank" or "inside the bed"
};

struct RunCheckpoint {
  std::string fingerprint;  // of the resolved scene (run_scene refuses to resume another scene)
  IntegratorState state;
  // the time loop's own state
  double next_gauge = 0.0, next_output = 0.0;
  int snapshots = 0;       // particles.h5 snapshots written so far (later ones are dropped on resume)
  double dt_sum = 0.0, dt_min = 0.0, dt_max = 0.0;
  double wall_seconds = 0.0;  // spent before this checkpoint, over all segments
  int segments = 1;           // runs that made this state (1: no resume yet)
  int threads = 1;            // the pair sweep's blocks follow the thread count: another count is not bit for bit
  std::string build;          // version and build type of the program that wrote it
  std::vector<RemovedParticle> removed;
  DensityExtremes density;    // the largest density deviations so far (absent from older files: zero)
  // the breaking record so far (run/breaking_record.hpp's saved()): empty without [breaking] or in older files
  std::vector<double> breaking_record;
  // the gauge samples so far (gauges.csv keeps its first gauge_t.size() rows on resume)
  std::vector<double> gauge_t;
  std::vector<std::vector<double>> gauge_eta;  // per gauge, one value per sample
};

// Throws std::runtime_error naming the file when it cannot be written (the previous checkpoint stays whole).
void write_checkpoint(const std::string& path, const RunCheckpoint& c);
// Throws std::runtime_error naming the file and what is missing or inconsistent.
RunCheckpoint read_checkpoint(const std::string& path);

}  // namespace sphflume
