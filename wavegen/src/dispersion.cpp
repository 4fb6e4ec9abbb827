#include <wavegen/dispersion.hpp>

#include <cmath>
#include <stdexcept>

namespace sphflume::wavegen {

namespace {
// Explicit approximation kd ~ x^2 (1 - exp(-x^beta))^(-1/beta), x = omega sqrt(d/g) (Guo 2002).
double guo_start(double x) {
  constexpr double beta = 2.4908;
  return x * x * std::pow(1.0 - std::exp(-std::pow(x, beta)), -1.0 / beta);
}
}  // namespace

double wavenumber(double omega, double depth, double g) {
  if (!(omega > 0.0) || !(depth > 0.0) || !(g > 0.0)) {
    throw std::invalid_argument("wavenumber: omega, depth and g must be > 0");
  }
  const double x2 = omega * omega * depth / g;  // y tanh y = x2, y = k d
  double y = guo_start(std::sqrt(x2));
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(y);
    const double f = y * t - x2;
    const double sech2 = 1.0 - t * t;
    const double df = t + y * sech2;
    const double dy = f / df;
    y -= dy;
    if (std::abs(dy) <= 1e-15 * y) break;
  }
  return y / depth;
}

double angular_frequency(double k, double depth, double g) {
  return std::sqrt(g * k * std::tanh(k * depth));
}

double dispersion_residual(double omega, double k, double depth, double g) {
  const double w2 = omega * omega;
  return std::abs(w2 - g * k * std::tanh(k * depth)) / w2;
}

double wavelength(double period, double depth, double g) {
  return 2.0 * pi / wavenumber(2.0 * pi / period, depth, g);
}

double phase_speed(double period, double depth, double g) {
  const double omega = 2.0 * pi / period;
  return omega / wavenumber(omega, depth, g);
}

double group_velocity_ratio(double kd) {
  if (kd > 20.0) return 0.5;  // 2kd/sinh 2kd < 1e-15
  if (kd < 1e-8) return 1.0;
  return 0.5 * (1.0 + 2.0 * kd / std::sinh(2.0 * kd));
}

double group_speed(double period, double depth, double g) {
  const double omega = 2.0 * pi / period;
  const double k = wavenumber(omega, depth, g);
  return group_velocity_ratio(k * depth) * omega / k;
}

}  // namespace sphflume::wavegen
