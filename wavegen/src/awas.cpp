#include <wavegen/awas.hpp>

#include <cmath>

#include <wavegen/transfer_function.hpp>

namespace sphflume::wavegen {

double shallow_water_absorption_velocity(double eta_measured, double eta_target, double depth, double g,
                                         double gain) {
  return -gain * std::sqrt(g / depth) * (eta_measured - eta_target);
}

double awas_shallow_water_reflection(double kd) {
  const double r = std::sqrt(kd * std::tanh(kd)) / piston_height_to_stroke(kd);
  return std::abs(r - 1.0) / (r + 1.0);
}

double awas_kd_limit(double tolerance) {
  double lo = 1e-4, hi = 10.0;  // R grows monotonically with kd on this range
  if (awas_shallow_water_reflection(hi) <= tolerance) return hi;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (awas_shallow_water_reflection(mid) <= tolerance ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace sphflume::wavegen
