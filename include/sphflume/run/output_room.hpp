#pragma once
// Before a run writes anything: its output folder made and writable, and room on that disk for what the
// run will write (the snapshots, gauges.csv, a checkpoint), so that a run does not fail hours in on a full
// disk or a folder it cannot write.
#include <cstddef>
#include <string>

#include "sphflume/io/scene.hpp"

namespace sphflume {

struct OutputEstimate {
  double snapshots = 0.0;   // particles.h5 [bytes]: every output.interval, 77 bytes a particle
  double gauges = 0.0;      // gauges.csv [bytes]: every gauges.interval, about 16 bytes a column
  double checkpoint = 0.0;  // checkpoint.h5 [bytes]
  double total() const { return snapshots + gauges + checkpoint; }
};
OutputEstimate estimate_output(const Scene& s, std::size_t particles);

// Makes `dir` and writes a file in it; throws SceneError naming the folder when it cannot, or when the disk
// it is on has less room than the estimate.
void prepare_output_folder(const std::string& dir, const Scene& s, std::size_t particles);

}  // namespace sphflume
