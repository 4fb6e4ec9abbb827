#pragma once
// Run options for a test run of a scene with a paddle: the wavegen paddle wired in, no progress lines.
#include <memory>

#include "sphflume/coupling/wavegen_paddle.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume::testing {

inline RunOptions quiet_paddle_run() {
  RunOptions opt;
  opt.progress = false;
  opt.make_paddle = [](const Scene& sc) -> std::unique_ptr<BoundaryMotion> {
    return std::make_unique<app::WavegenPaddle>(*sc.paddle);
  };
  return opt;
}

}  // namespace sphflume::testing
