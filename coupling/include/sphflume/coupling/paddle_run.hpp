#pragma once
// `sphflume paddle`: the scene's paddle motion without SPH, integrated with CVODE over [0, time.end], and
// the elevation it should make at the paddle and at each gauge (linear theory over a flat bed).
#include <cstddef>
#include <string>

#include <wavegen/paddle_ode.hpp>

#include "sphflume/io/scene.hpp"

namespace sphflume::app {

struct PaddleRunSummary {
  std::size_t samples = 0;
  double dt = 0.0;                        // sampling step, paddle.output_interval [s]
  double max_X = 0.0, t_max_X = 0.0;      // largest |X| [m] and when [s]
  double max_U = 0.0, t_max_U = 0.0;      // [m/s]
  double max_A = 0.0, t_max_A = 0.0;      // [m/s^2]
  wavegen::CvodeStats stats;
};

// Writes out_dir/paddle.csv (t,X,U,A,X_cmd) and out_dir/target.csv (t,eta_paddle,eta_<gauge>...), row by
// row, so that a run stopped by wavegen::PaddleLimitError leaves the motion up to the violation on disk.
// Needs scene.paddle.
PaddleRunSummary run_paddle(const Scene& scene, const std::string& out_dir);

}  // namespace sphflume::app
