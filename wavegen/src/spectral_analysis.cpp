#include <wavegen/spectral_analysis.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <stdexcept>

#include <fftw3.h>

#include <wavegen/dispersion.hpp>

namespace sphflume::wavegen {

namespace {
// Owns one FFTW real-to-complex plan and its buffers.
class RealFft {
 public:
  explicit RealFft(int n)
      : n_(n),
        in_(fftw_alloc_real(static_cast<std::size_t>(n))),
        out_(fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1))) {
    if (!in_ || !out_) throw std::bad_alloc();
    plan_ = fftw_plan_dft_r2c_1d(n, in_, out_, FFTW_ESTIMATE);
    if (!plan_) throw std::runtime_error("FFTW: plan creation failed");
  }
  ~RealFft() {
    fftw_destroy_plan(plan_);
    fftw_free(out_);
    fftw_free(in_);
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;
  double* in() { return in_; }
  void execute() { fftw_execute(plan_); }
  double power(int k) const { return out_[k][0] * out_[k][0] + out_[k][1] * out_[k][1]; }
  int size() const { return n_; }

 private:
  int n_;
  double* in_;
  fftw_complex* out_;
  fftw_plan plan_;
};

// One-sided factor: 1 at DC and (even n) Nyquist, 2 elsewhere.
double one_sided(int k, int n) { return (k == 0 || (n % 2 == 0 && k == n / 2)) ? 1.0 : 2.0; }
}  // namespace

SpectrumEstimate periodogram(const std::vector<double>& x, double dt) {
  const int n = static_cast<int>(x.size());
  if (n < 2 || !(dt > 0.0)) throw std::invalid_argument("periodogram: need >= 2 samples and dt > 0");
  RealFft fft(n);
  for (int i = 0; i < n; ++i) fft.in()[i] = x[i];
  fft.execute();
  SpectrumEstimate s;
  s.df = 1.0 / (n * dt);
  s.segments = 1;
  for (int k = 0; k <= n / 2; ++k) {
    s.f.push_back(k * s.df);
    s.S.push_back(one_sided(k, n) * dt / n * fft.power(k));
  }
  return s;
}

SpectrumEstimate welch(const std::vector<double>& x, double dt, int m, double overlap) {
  const int n = static_cast<int>(x.size());
  if (m < 4 || m > n) throw std::invalid_argument("welch: segment length must be in [4, record length]");
  if (!(overlap >= 0.0 && overlap < 1.0)) throw std::invalid_argument("welch: overlap must be in [0, 1)");
  if (!(dt > 0.0)) throw std::invalid_argument("welch: dt must be > 0");
  const int step = std::max(1, static_cast<int>(std::lround(m * (1.0 - overlap))));
  std::vector<double> w(static_cast<std::size_t>(m));
  double w2 = 0.0;
  for (int i = 0; i < m; ++i) {
    w[i] = 0.5 * (1.0 - std::cos(2.0 * pi * i / m));  // periodic Hann (Blackman & Tukey 1958)
    w2 += w[i] * w[i];
  }
  RealFft fft(m);
  SpectrumEstimate s;
  s.df = 1.0 / (m * dt);
  s.S.assign(static_cast<std::size_t>(m / 2 + 1), 0.0);
  for (int start = 0; start + m <= n; start += step) {
    double mean = 0.0;
    for (int i = 0; i < m; ++i) mean += x[start + i];
    mean /= m;
    for (int i = 0; i < m; ++i) fft.in()[i] = (x[start + i] - mean) * w[i];
    fft.execute();
    for (int k = 0; k <= m / 2; ++k) s.S[k] += one_sided(k, m) * dt / w2 * fft.power(k);
    ++s.segments;
  }
  for (int k = 0; k <= m / 2; ++k) {
    s.S[k] /= s.segments;
    s.f.push_back(k * s.df);
  }
  return s;
}

double spectral_moment(const SpectrumEstimate& s, int n, double f_lo, double f_hi) {
  double m = 0.0;
  for (std::size_t k = 0; k < s.f.size(); ++k) {
    const double f = s.f[k];
    if (f < f_lo || f > f_hi) continue;
    if (n < 0 && f == 0.0) continue;
    m += std::pow(f, n) * s.S[k] * s.df;
  }
  return m;
}

double peak_frequency(const SpectrumEstimate& s, double f_lo, double f_hi) {
  std::size_t kp = 0;
  double smax = -1.0;
  for (std::size_t k = 1; k < s.f.size(); ++k) {
    if (s.f[k] < f_lo || s.f[k] > f_hi) continue;
    if (s.S[k] > smax) smax = s.S[k], kp = k;
  }
  if (kp == 0) throw std::invalid_argument("peak_frequency: empty band");
  if (kp + 1 >= s.f.size()) return s.f[kp];
  const double a = s.S[kp - 1], b = s.S[kp], c = s.S[kp + 1];
  const double den = a - 2.0 * b + c;
  const double delta = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
  return s.f[kp] + delta * s.df;
}

double significant_height_m0(double m0) { return 4.0 * std::sqrt(m0); }

SpectralStats spectral_stats(const SpectrumEstimate& s, double f_lo, double f_hi) {
  SpectralStats r;
  r.m_1 = spectral_moment(s, -1, f_lo, f_hi);
  r.m0 = spectral_moment(s, 0, f_lo, f_hi);
  r.m1 = spectral_moment(s, 1, f_lo, f_hi);
  r.m2 = spectral_moment(s, 2, f_lo, f_hi);
  r.Hm0 = significant_height_m0(r.m0);
  r.Tp = 1.0 / peak_frequency(s, f_lo, f_hi);
  r.Tm01 = r.m0 / r.m1;
  r.Tm02 = std::sqrt(r.m0 / r.m2);
  r.Tm_10 = r.m_1 / r.m0;
  return r;
}

double smoothed_peak_frequency(const SpectrumEstimate& s, double half_width) {
  const int n = static_cast<int>(s.S.size());
  const int half = s.df > 0.0 ? static_cast<int>(std::lround(half_width / s.df)) : 0;
  double best = -1.0, f_peak = 0.0;
  for (int k = 1; k < n; ++k) {
    double sum = 0.0;
    for (int j = std::max(1, k - half); j <= std::min(n - 1, k + half); ++j)
      sum += (1.0 - std::abs(j - k) / (half + 1.0)) * s.S[j];
    if (sum > best) best = sum, f_peak = s.f[k];
  }
  return f_peak;
}

}  // namespace sphflume::wavegen
