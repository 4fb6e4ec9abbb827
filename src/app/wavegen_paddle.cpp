#include "wavegen_paddle.hpp"

namespace sphflume::app {

WavegenPaddle::WavegenPaddle(const PaddleScene& ps)
    : ode_(ps.wave, ps.spec), awas_(ps.spec.awas.enabled), gauge_offset_(ps.spec.awas.gauge_offset) {}

MotionState WavegenPaddle::advance_to(double t) {
  double eta = std::numeric_limits<double>::quiet_NaN();
  if (awas_ && probe_) eta = probe_(x_ + gauge_offset_);
  const wavegen::PaddleState s = ode_.advance_to(t, eta);
  x_ = s.X;
  MotionState m;
  m.x = s.X;
  m.u = s.U;
  m.ax = s.A;
  return m;
}

}  // namespace sphflume::app
