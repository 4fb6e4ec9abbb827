#include <wavegen/closed_loop.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <wavegen/dispersion.hpp>
#include <wavegen/fourier.hpp>

namespace sphflume::wavegen {
namespace {

using cd = std::complex<double>;

std::vector<cd> hann_fft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) w[i] = x[i] * 0.5 * (1.0 - std::cos(2.0 * pi * i / n));
  return real_fft(w);
}

// R between band centres, linear in f; 1 outside the corrected band.
cd ratio_at(double f, const CorrectionReport& r, const LoopCorrection& s) {
  if (f < s.f_lo || f > s.f_hi || r.f.empty()) return 1.0;
  const auto it = std::lower_bound(r.f.begin(), r.f.end(), f);
  const std::size_t j = static_cast<std::size_t>(it - r.f.begin());
  auto at = [&](std::size_t i) { return std::polar(r.gain[i], r.phase[i]); };
  if (j == 0) return at(0);
  if (j == r.f.size()) return at(r.f.size() - 1);
  const double u = (f - r.f[j - 1]) / (r.f[j] - r.f[j - 1]);
  return (1.0 - u) * at(j - 1) + u * at(j);
}

}  // namespace

MeasuredMotion corrected_motion(const MeasuredMotion& motion, const std::vector<double>& measured,
                                const std::vector<double>& target, double dt, const LoopCorrection& s,
                                CorrectionReport* out_report) {
  if (measured.size() != target.size() || measured.size() < 16 || !(dt > 0.0) || !(s.f_lo < s.f_hi) ||
      !(s.relaxation > 0.0 && s.relaxation <= 1.0))
    throw std::invalid_argument("corrected_motion: two records of equal length (16 or more), dt > 0, f_lo < f_hi, "
                                "relaxation in (0, 1]");
  const int n = static_cast<int>(measured.size());
  const std::vector<cd> M = hann_fft(measured), T = hann_fft(target);
  const double df = 1.0 / (n * dt);
  struct Band {
    double f;
    cd cross;
    double power;
  };
  std::vector<Band> bands;
  double strongest = 0.0;
  for (double f0 = s.f_lo; f0 < s.f_hi - 1e-12; f0 += s.band_width) {
    const double f1 = std::min(f0 + s.band_width, s.f_hi);
    Band b{0.5 * (f0 + f1), 0.0, 0.0};
    for (int k = static_cast<int>(std::ceil(f0 / df)); k * df < f1 && 2 * k < n; ++k)
      b.cross += T[k] * std::conj(M[k]), b.power += std::norm(M[k]);
    strongest = std::max(strongest, b.power);
    bands.push_back(b);
  }
  CorrectionReport r;
  for (const Band& b : bands) {
    // A band the tank barely made anything in says nothing of its transfer: the neighbours' ratio stands in.
    if (!(b.power > 1e-3 * strongest)) continue;
    cd R = b.cross / b.power;
    double g = std::abs(R);
    if (g > s.gain_limit || g < 1.0 / s.gain_limit) ++r.clipped;
    g = std::clamp(g, 1.0 / s.gain_limit, s.gain_limit);
    r.f.push_back(b.f);
    r.gain.push_back(std::pow(g, s.relaxation));
    r.phase.push_back(s.relaxation * std::arg(R));
  }
  // The motion's own uniform samples (the inversion's grid).
  const int m = static_cast<int>(motion.X.size());
  const double dtm = (motion.t.back() - motion.t.front()) / (m - 1);
  std::vector<cd> X = real_fft(motion.X);
  std::vector<cd> U(X.size(), 0.0);
  X[0] = 0.0;
  for (std::size_t k = 1; k < X.size(); ++k) {
    const double f = static_cast<double>(k) / (m * dtm);
    X[k] *= ratio_at(f, r, s);
    U[k] = cd(0.0, 2.0 * pi * f) * X[k];
  }
  if (m % 2 == 0) X.back() = U.back() = 0.0;
  MeasuredMotion next;
  next.t = motion.t;
  next.X = inverse_real_fft(X, m);
  next.U = inverse_real_fft(U, m);
  if (out_report) *out_report = r;
  return next;
}

}  // namespace sphflume::wavegen
