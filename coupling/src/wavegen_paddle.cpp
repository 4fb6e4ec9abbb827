#include "sphflume/coupling/wavegen_paddle.hpp"

#include <stdexcept>
#include <string>

namespace sphflume::app {

WavegenPaddle::WavegenPaddle(const PaddleScene& ps)
    : scene_(ps), ode_(ps.wave, ps.spec) {}

MotionState WavegenPaddle::advance_ode(double t, double eta) {
  calls_.push_back(t);
  calls_.push_back(eta);
  const wavegen::PaddleState s = ode_.advance_to(t, eta);
  x_ = s.X;
  MotionState m;
  m.x = s.X;
  m.u = s.U;
  m.ax = s.A;
  return m;
}

MotionState WavegenPaddle::advance_to(double t) {
  double eta = std::numeric_limits<double>::quiet_NaN();
  if (scene_.spec.awas.enabled && probe_) eta = probe_(x_ + scene_.spec.awas.gauge_offset);
  return advance_ode(t, eta);
}

void WavegenPaddle::restore(const std::vector<double>& record) {
  if (record.size() % 2 != 0)
    throw std::runtime_error("paddle restart record: " + std::to_string(record.size()) +
                             " values, allowed pairs of (t, elevation)");
  ode_ = wavegen::PaddleIntegrator(scene_.wave, scene_.spec);
  calls_.clear();
  calls_.reserve(record.size());
  for (std::size_t k = 0; k < record.size(); k += 2) advance_ode(record[k], record[k + 1]);
}

}  // namespace sphflume::app
