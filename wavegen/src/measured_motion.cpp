#include <wavegen/measured_motion.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <wavegen/dispersion.hpp>
#include <wavegen/fourier.hpp>
#include <wavegen/ramp.hpp>
#include <wavegen/spectral_analysis.hpp>
#include <wavegen/transfer_function.hpp>

namespace sphflume::wavegen {

std::vector<double> clamped_spline_slopes(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = t.size();
  std::vector<double> d(n, 0.0);
  if (n < 3) return d;
  // Row i (1 <= i <= n-2): h_i d_{i-1} + 2 (h_{i-1} + h_i) d_i + h_{i-1} d_{i+1}
  //                        = 3 (h_i delta_{i-1} + h_{i-1} delta_i), with d_0 = d_{n-1} = 0.
  std::vector<double> diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double lower = h1;
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h0;
    rhs[i] = 3.0 * (h1 * (x[i] - x[i - 1]) / h0 + h0 * (x[i + 1] - x[i]) / h1);
    // Forward elimination against row i-1 (row 0 is d_0 = 0: nothing to eliminate).
    if (i > 1) {
      const double w = lower / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) d[i] = (rhs[i] - upper[i] * d[i + 1]) / diag[i];
  return d;
}

MotionSpline::MotionSpline(const MeasuredMotion& m, double ramp) : t_(m.t), x_(m.X), ramp_(ramp) {
  if (t_.size() < 2 || x_.size() != t_.size())
    throw std::invalid_argument("MotionSpline: need two or more (t, X) samples of equal count");
  if (!m.U.empty() && m.U.size() != t_.size())
    throw std::invalid_argument("MotionSpline: the velocity samples must be as many as the times");
  slope_ = m.U.empty() ? clamped_spline_slopes(t_, x_) : m.U;
}

Kinematics MotionSpline::unramped(double t) const {
  if (t <= t_.front()) return {x_.front(), 0.0, 0.0};
  if (t >= t_.back()) return {x_.back(), 0.0, 0.0};
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i], s = (t - t_[i]) / h;
  const double x0 = x_[i], x1 = x_[i + 1], m0 = slope_[i] * h, m1 = slope_[i + 1] * h;
  // Cubic Hermite basis in s on [0, 1] (values x0, x1; slopes m0, m1 per unit s).
  const double s2 = s * s, s3 = s2 * s;
  const double X = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * x1 + (s3 - s2) * m1;
  const double dX = (6 * s2 - 6 * s) * x0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * x1 + (3 * s2 - 2 * s) * m1;
  const double ddX = (12 * s - 6) * x0 + (6 * s - 4) * m0 + (-12 * s + 6) * x1 + (6 * s - 2) * m1;
  return {X, dX / h, ddX / (h * h)};
}

Kinematics MotionSpline::operator()(double t) const {
  const Kinematics k = unramped(t);
  if (!(ramp_ > 0.0)) return k;
  const double a = t - t_.front(), b = t_.back() - t;
  // r(t) = r_s(a) r_e(b): r' = r_s' r_e - r_s r_e', r'' = r_s'' r_e - 2 r_s' r_e' + r_s r_e''.
  const double rs = ramp_factor(a, ramp_), rs1 = ramp_rate(a, ramp_), rs2 = ramp_curvature(a, ramp_);
  const double re = ramp_factor(b, ramp_), re1 = ramp_rate(b, ramp_), re2 = ramp_curvature(b, ramp_);
  const double r = rs * re, r1 = rs1 * re - rs * re1, r2 = rs2 * re - 2.0 * rs1 * re1 + rs * re2;
  return {r * k.X, r1 * k.X + r * k.U, r2 * k.X + 2.0 * r1 * k.U + r * k.A};
}

double median_step(const std::vector<double>& t) {
  std::vector<double> h(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) h[i] = t[i + 1] - t[i];
  std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
  return h[h.size() / 2];
}

std::vector<WaveComponent> motion_components(const MeasuredMotion& m, double ramp, double depth, double g) {
  const MotionSpline spline(m, ramp);
  const double dt = median_step(m.t);
  const double t_end = spline.last_time();
  const int samples = static_cast<int>(std::ceil(t_end / dt)) + 1;
  const int n = fft_friendly_size(2 * samples);
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  for (int j = 0; j < samples; ++j) x[j] = spline(j * dt).X;
  // After the last sample the paddle stands at its last displacement; over the window's last quarter it returns
  // smoothly to the first, so that the periodic signal the FFT sees has no step (a steady offset is no wave).
  const double rest = spline(t_end).X, start = x[0];
  const int back = (n - samples) / 4;
  for (int j = samples; j < n; ++j) {
    const double r = ramp_factor(static_cast<double>(j - (n - back)), static_cast<double>(back));
    x[j] = rest + (start - rest) * r;
  }
  const std::vector<std::complex<double>> c = real_fft(x);
  const double df = 1.0 / (n * dt);
  double a_max = 0.0;
  std::vector<WaveComponent> all;
  for (int k = 1; k < (n + 1) / 2; ++k) {
    WaveComponent w;
    w.f = k * df;
    w.omega = 2.0 * pi * w.f;
    w.k = wavenumber(w.omega, depth, g);
    w.df = df;
    const std::complex<double> Xc = 2.0 / n * c[k];
    const std::complex<double> A = std::complex<double>(0.0, piston_height_to_stroke(w.k * depth)) * Xc;
    w.amplitude = std::abs(A);
    w.phase = std::arg(A);
    a_max = std::max(a_max, w.amplitude);
    all.push_back(w);
  }
  std::erase_if(all, [a_max](const WaveComponent& w) { return !(w.amplitude >= 1e-4 * a_max && a_max > 0.0); });
  return all;
}

MeasuredMotion describe_motion(MeasuredMotion m, double ramp, double depth, double g) {
  const std::vector<WaveComponent> c = motion_components(m, ramp, depth, g);
  m.peak_period = m.height = m.f_top = 0.0;
  if (c.empty()) return m;
  double a_max = 0.0, m0 = 0.0;
  for (const WaveComponent& w : c) a_max = std::max(a_max, w.amplitude), m0 += 0.5 * w.amplitude * w.amplitude;
  for (const WaveComponent& w : c)
    if (w.amplitude >= 1e-3 * a_max) m.f_top = std::max(m.f_top, w.f);
  // The FFT window is twice the motion: its variance is spread over the window, the wave lasts the motion.
  const double window = 1.0 / c.front().df, duration = m.t.back();
  m.height = 4.0 * std::sqrt(m0 * window / duration);
  SpectrumEstimate e;
  e.df = c.front().df;
  const int bins = static_cast<int>(std::lround(m.f_top / e.df));
  e.f.resize(static_cast<std::size_t>(bins) + 1);
  e.S.assign(e.f.size(), 0.0);
  for (int k = 0; k <= bins; ++k) e.f[k] = k * e.df;
  for (const WaveComponent& w : c) {
    const int k = static_cast<int>(std::lround(w.f / e.df));
    if (k <= bins) e.S[k] = w.amplitude * w.amplitude;
  }
  m.peak_period = 1.0 / smoothed_peak_frequency(e, 0.02 * m.f_top);
  return m;
}

}  // namespace sphflume::wavegen
