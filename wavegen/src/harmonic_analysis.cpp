#include "wavegen/harmonic_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace sphflume::wavegen {

HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& x, double omega, int harmonics) {
  if (!(omega > 0.0)) throw std::invalid_argument("fit_harmonics: omega must be > 0, got " + std::to_string(omega));
  if (harmonics < 1) throw std::invalid_argument("fit_harmonics: at least one harmonic");
  if (t.size() != x.size()) throw std::invalid_argument("fit_harmonics: t and x differ in length");
  const Eigen::Index n = static_cast<Eigen::Index>(t.size()), m = 1 + 2 * harmonics;
  if (n < m) throw std::invalid_argument("fit_harmonics: " + std::to_string(n) + " samples for " + std::to_string(m) + " unknowns");
  Eigen::MatrixXd a(n, m);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(t[i]))
      throw std::invalid_argument("fit_harmonics: non-finite sample at index " + std::to_string(i));
    a(i, 0) = 1.0;
    for (int h = 1; h <= harmonics; ++h) {
      a(i, 2 * h - 1) = std::cos(h * omega * t[i]);
      a(i, 2 * h) = std::sin(h * omega * t[i]);
    }
    b(i) = x[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  HarmonicFit f;
  f.mean = c(0);
  // Re(A e^{i w t}) = Re(A) cos wt - Im(A) sin wt.
  for (int h = 1; h <= harmonics; ++h) f.amplitude.emplace_back(c(2 * h - 1), -c(2 * h));
  f.residual_rms = std::sqrt((a * c - b).squaredNorm() / static_cast<double>(n));
  return f;
}

double second_harmonic_beat_length(double k1, double k2) { return 2.0 * std::numbers::pi / std::abs(k2 - 2.0 * k1); }

SecondHarmonicSplit split_second_harmonic(const std::vector<double>& x, const std::vector<std::complex<double>>& a2,
                                          double k1, double k2) {
  if (x.size() != a2.size()) throw std::invalid_argument("split_second_harmonic: x and a2 differ in length");
  if (x.size() < 3) throw std::invalid_argument("split_second_harmonic: needs at least 3 gauges");
  double lo = x.front(), hi = x.front();
  for (double xi : x) lo = std::min(lo, xi), hi = std::max(hi, xi);
  const double beat = second_harmonic_beat_length(k1, k2);
  if (hi - lo < min_split_span_in_beats * beat)
    throw std::invalid_argument("split_second_harmonic: the gauges span " + std::to_string(hi - lo) +
                                " m, under a tenth of the beat length " + std::to_string(beat) + " m");
  using C = std::complex<double>;
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXcd a(n, 2);
  Eigen::VectorXcd b(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    a(j, 0) = std::exp(C(0.0, -2.0 * k1 * x[j]));
    a(j, 1) = std::exp(C(0.0, -k2 * x[j]));
    b(j) = a2[j];
  }
  const Eigen::VectorXcd c = a.colPivHouseholderQr().solve(b);
  return {c(0), c(1), std::sqrt((a * c - b).squaredNorm() / static_cast<double>(n))};
}

namespace {

// Least-squares I and R of the row at one decay rate.
IncidentReflectedSplit incident_reflected_at(const std::vector<double>& x, const std::vector<std::complex<double>>& a1,
                                             double k, double beta) {
  using C = std::complex<double>;
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXcd a(n, 2);
  Eigen::VectorXcd b(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    a(j, 0) = incident_reflected_amplitude({C(1.0), C(0.0), beta}, k, x[j]);
    a(j, 1) = incident_reflected_amplitude({C(0.0), C(1.0), beta}, k, x[j]);
    b(j) = a1[j];
  }
  const Eigen::VectorXcd c = a.colPivHouseholderQr().solve(b);
  return {c(0), c(1), beta, std::sqrt((a * c - b).squaredNorm() / static_cast<double>(n))};
}

}  // namespace

std::complex<double> incident_reflected_amplitude(const IncidentReflectedSplit& s, double k, double x) {
  using C = std::complex<double>;
  return s.incident * std::exp(C(-s.decay * x, -k * x)) + s.reflected * std::exp(C(s.decay * x, k * x));
}

IncidentReflectedSplit split_incident_reflected(const std::vector<double>& x, const std::vector<std::complex<double>>& a1,
                                                double k, double beta_min, double beta_max) {
  if (x.size() != a1.size()) throw std::invalid_argument("split_incident_reflected: x and a1 differ in length");
  if (x.size() < 3) throw std::invalid_argument("split_incident_reflected: needs at least 3 gauges");
  double lo = x.front(), hi = x.front();
  for (double xi : x) lo = std::min(lo, xi), hi = std::max(hi, xi);
  if (hi - lo < 0.1 * 2.0 * std::numbers::pi / k)
    throw std::invalid_argument("split_incident_reflected: the gauges span " + std::to_string(hi - lo) +
                                " m, under a tenth of the wavelength");
  // scan, then refine the best bracket (the misfit is smooth in beta)
  const int n = 140;
  const double step = (beta_max - beta_min) / n;
  int best = 0;
  double best_r = 1e300;
  for (int i = 0; i <= n; ++i) {
    const double r = incident_reflected_at(x, a1, k, beta_min + i * step).residual_rms;
    if (r < best_r) best_r = r, best = i;
  }
  double a = beta_min + std::max(best - 1, 0) * step, b = beta_min + std::min(best + 1, n) * step;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  auto misfit = [&](double beta) { return incident_reflected_at(x, a1, k, beta).residual_rms; };
  double c = b - g * (b - a), d = a + g * (b - a), fc = misfit(c), fd = misfit(d);
  for (int it = 0; it < 60; ++it) {
    if (fc < fd) { b = d; d = c; fd = fc; c = b - g * (b - a); fc = misfit(c); }
    else { a = c; c = d; fc = fd; d = a + g * (b - a); fd = misfit(d); }
  }
  return incident_reflected_at(x, a1, k, 0.5 * (a + b));
}

double stokes_second_harmonic_amplitude(double a, double k, double depth) {
  const double kd = k * depth, s = std::sinh(kd);
  return k * a * a * std::cosh(kd) * (2.0 + std::cosh(2.0 * kd)) / (4.0 * s * s * s);
}

}  // namespace sphflume::wavegen
