#include <wavegen/ramp.hpp>

#include <algorithm>
#include <cmath>

namespace sphflume::wavegen {

double ramp_factor(double t, double T) {
  if (T <= 0.0 || t >= T) return 1.0;
  if (t <= 0.0) return 0.0;
  const double s = t / T;
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

double ramp_rate(double t, double T) {
  if (T <= 0.0 || t <= 0.0 || t >= T) return 0.0;
  const double s = t / T;
  return 30.0 * s * s * (1.0 - s) * (1.0 - s) / T;
}

double ramp_curvature(double t, double T) {
  if (T <= 0.0 || t <= 0.0 || t >= T) return 0.0;
  const double s = t / T;
  return 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (T * T);
}

double ramp_offset_integral(const std::function<double(double)>& X, double t, double T, double f_top) {
  if (T <= 0.0 || t <= 0.0) return 0.0;
  const double b = std::min(t, T);
  static constexpr double xg[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                   0.9061798459386640};
  static constexpr double wg[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                   0.2369268850561891, 0.2369268850561891};
  const double panel = f_top > 0.0 ? 1.0 / (8.0 * f_top) : b;
  const int n = std::max(1, static_cast<int>(std::ceil(b / panel)));
  const double h = b / n;
  double sum = 0.0;
  for (int p = 0; p < n; ++p) {
    const double mid = (p + 0.5) * h;
    for (int j = 0; j < 5; ++j) {
      const double tau = mid + 0.5 * h * xg[j];
      sum += wg[j] * ramp_rate(tau, T) * X(tau);
    }
  }
  return 0.5 * h * sum;
}

}  // namespace sphflume::wavegen
