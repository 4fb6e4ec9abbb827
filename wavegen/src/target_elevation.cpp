#include <wavegen/target_elevation.hpp>

#include <cmath>
#include <vector>

#include <wavegen/dispersion.hpp>
#include <wavegen/ramp.hpp>
#include <wavegen/spectrum.hpp>

namespace sphflume::wavegen {

// A measured motion carries its own ramp (MotionSpline), so its components need none.
TargetElevation::TargetElevation(const WaveInput& input)
    : ramp_(std::holds_alternative<MeasuredMotion>(input.wave) ? 0.0 : input.ramp_duration) {
  for (const auto& c : wave_components(input)) {
    const double cg = group_velocity_ratio(c.k * input.depth) * c.omega / c.k;
    terms_.push_back({c.amplitude, c.omega, c.k, c.phase, cg});
  }
}

double TargetElevation::operator()(double x, double t) const {
  double eta = 0.0;
  for (const auto& c : terms_) {
    const double r = ramp_ > 0.0 ? ramp_factor(t - x / c.cg, ramp_) : 1.0;
    if (r == 0.0) continue;
    eta += r * c.a * std::cos(c.omega * t - c.k * x + c.phase);
  }
  return eta;
}

double target_eta(const WaveInput& input, double x, double t) { return TargetElevation(input)(x, t); }

}  // namespace sphflume::wavegen
