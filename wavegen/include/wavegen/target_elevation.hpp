#pragma once
// The elevation a perfect paddle would make: linear theory over a flat bed.
#include <vector>

#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

// eta(x, t) = sum_i r(t - x / cg_i) a_i cos(omega_i t - k_i x + phase_i), r the start-up ramp
// travelling with each component's group speed (linear theory, Airy 1845; slowly varying envelope).
// Second-order bound terms are not included.
double target_eta(const WaveInput& input, double x, double t);

// The same, with the components built once (use it in loops).
class TargetElevation {
 public:
  explicit TargetElevation(const WaveInput& input);
  double operator()(double x, double t) const;

 private:
  struct Term {
    double a, omega, k, phase, cg;
  };
  std::vector<Term> terms_;
  double ramp_ = 0.0;
};

}  // namespace sphflume::wavegen
