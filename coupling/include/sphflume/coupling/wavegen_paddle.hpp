#pragma once
// The paddle's BoundaryMotion for `sphflume run`: wavegen's CVODE-integrated piston, advanced step by step.
// With active absorption, the elevation it needs comes from the SPH tank, measured `gauge_offset` in front of
// the paddle's current face by the same free-surface definition the gauges use.
#include <limits>
#include <vector>

#include <wavegen/paddle_ode.hpp>

#include "sphflume/solver/boundary_motion.hpp"
#include "sphflume/io/paddle_scene.hpp"

namespace sphflume::app {

class WavegenPaddle : public BoundaryMotion {
 public:
  explicit WavegenPaddle(const PaddleScene& ps);
  MotionState advance_to(double t) override;
  void attach_elevation_probe(ElevationProbe probe) override { probe_ = std::move(probe); }
  wavegen::CvodeStats stats() const { return ode_.stats(); }
  // Every (t, measured elevation) the ODE was advanced with: replayed by restore(), CVODE's multistep
  // history and the AWAS feedback come back bit for bit (a re-initialised CVODE would not).
  std::vector<double> restart_record() const override { return calls_; }
  void restore(const std::vector<double>& record) override;

 private:
  MotionState advance_ode(double t, double eta);
  PaddleScene scene_;
  wavegen::PaddleIntegrator ode_;
  std::vector<double> calls_;
  ElevationProbe probe_;
  double x_ = 0.0;  // the paddle's displacement at the last call
};

}  // namespace sphflume::app
