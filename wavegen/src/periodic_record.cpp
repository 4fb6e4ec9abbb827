#include "wavegen/periodic_record.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include <wavegen/record_statistics.hpp>

namespace sphflume::wavegen {

double best_repeat_period(const std::vector<double>& t, const std::vector<double>& eta, double period, int harmonics,
                          double search) {
  auto residual = [&](double T) { return fit_harmonics(t, eta, 2.0 * std::numbers::pi / T, harmonics).residual_rms; };
  const int steps = 200;
  double lo = period * (1.0 - search), best = period, best_r = residual(period);
  const double step = 2.0 * search * period / steps;
  for (int i = 0; i <= steps; ++i)
    if (const double r = residual(lo + i * step); r < best_r) best = lo + i * step, best_r = r;
  // Golden section on the scan's bracket.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = best - step, b = best + step;
  double c = b - g * (b - a), d = a + g * (b - a), rc = residual(c), rd = residual(d);
  for (int i = 0; i < 40; ++i) {
    if (rc < rd) b = d, d = c, rd = rc, c = b - g * (b - a), rc = residual(c);
    else a = c, c = d, rc = rd, d = a + g * (b - a), rd = residual(d);
  }
  const double refined = 0.5 * (a + b);
  return residual(refined) < best_r ? refined : best;
}

PeriodicRecord periodic_record(const std::vector<double>& t_in, const std::vector<double>& eta, double period, int harmonics,
                               int periods, int samples_per_period, double search) {
  if (!(period > 0.0)) throw std::invalid_argument("periodic_record: the period must be > 0 s");
  if (periods < 1 || samples_per_period < 1) throw std::invalid_argument("periodic_record: at least one period and one sample per period");
  if (t_in.empty() || t_in.size() != eta.size()) throw std::invalid_argument("periodic_record: t and eta empty or of different lengths");
  PeriodicRecord p;
  std::vector<double> t = t_in;
  p.samples_period = period;
  if (search > 0.0) {
    p.samples_period = best_repeat_period(t, eta, period, harmonics, search);
    for (double& ti : t) ti = t.front() + (ti - t_in.front()) * period / p.samples_period;
  }
  p.span_in_periods = (t.back() - t.front()) / period;
  // Under one period the harmonics are not determined by the samples (the fit extrapolates a guess).
  if (p.span_in_periods < 1.0)
    throw std::invalid_argument("periodic_record: the samples span " + std::to_string(t.back() - t.front()) +
                                " s, under one period of " + std::to_string(period) + " s");
  const double omega = 2.0 * std::numbers::pi / period;
  p.fit = fit_harmonics(t, eta, omega, harmonics);
  p.sample_std = moments(eta).std;
  UniformRecord& r = p.record;
  r.t0 = t.front();
  r.dt = period / samples_per_period;
  const int n = periods * samples_per_period;
  r.eta.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const double tj = r.t0 + j * r.dt;
    double v = p.fit.mean;
    for (int h = 1; h <= harmonics; ++h)
      v += std::real(p.fit.amplitude[static_cast<std::size_t>(h - 1)] * std::polar(1.0, h * omega * tj));
    r.eta[static_cast<std::size_t>(j)] = v;
  }
  return p;
}

}  // namespace sphflume::wavegen
