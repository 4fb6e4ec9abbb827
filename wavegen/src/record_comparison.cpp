#include <wavegen/record_comparison.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <wavegen/spectral_analysis.hpp>

namespace sphflume::wavegen {
namespace {

double mean_of(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

// sum over the overlap of (a_i - ma)(b_{i+shift} - mb)
double lagged_covariance(const std::vector<double>& a, double ma, const std::vector<double>& b, double mb, int shift) {
  double s = 0.0;
  const int n = static_cast<int>(a.size());
  for (int i = std::max(0, -shift); i < std::min(n, n - shift); ++i) s += (a[i] - ma) * (b[i + shift] - mb);
  return s;
}

double peak_period(const std::vector<double>& x, double dt) {
  const double f = smoothed_peak_frequency(periodogram(x, dt), 0.05);
  return f > 0.0 ? 1.0 / f : 0.0;
}

}  // namespace

RecordComparison compare_records(const std::vector<double>& model, const std::vector<double>& ref, double dt,
                                 double max_lag) {
  if (model.size() != ref.size() || model.size() < 8 || !(dt > 0.0))
    throw std::invalid_argument("compare_records: need two records of equal length (8 or more samples) and dt > 0");
  RecordComparison c;
  c.samples = static_cast<int>(ref.size());
  const double mm = mean_of(model), mr = mean_of(ref);
  double smm = 0.0, srr = 0.0, smr = 0.0, se = 0.0, sw = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double dm = model[i] - mm, dr = ref[i] - mr, e = model[i] - ref[i];
    smm += dm * dm, srr += dr * dr, smr += dm * dr, se += e * e;
    const double w = std::abs(model[i] - mr) + std::abs(ref[i] - mr);
    sw += w * w;
  }
  const double n = static_cast<double>(ref.size());
  c.correlation = smm > 0.0 && srr > 0.0 ? smr / std::sqrt(smm * srr) : 0.0;
  c.rms_error = std::sqrt(se / n);
  c.relative_rms = srr > 0.0 ? c.rms_error / std::sqrt(srr / n) : 0.0;
  c.willmott_skill = sw > 0.0 ? 1.0 - se / sw : 1.0;
  c.Hm0_model = 4.0 * std::sqrt(smm / n);
  c.Hm0_reference = 4.0 * std::sqrt(srr / n);
  c.Tp_model = peak_period(model, dt);
  c.Tp_reference = peak_period(ref, dt);
  // The model lags by tau when model(t) = ref(t - tau): the covariance of ref_i with model_{i+s} peaks at s = tau/dt.
  const int span = std::max(1, static_cast<int>(std::lround(max_lag / dt)));
  int best = 0;
  double best_c = -1e300;
  for (int s = -span; s <= span; ++s) {
    const double v = lagged_covariance(ref, mr, model, mm, s);
    if (v > best_c) best_c = v, best = s;
  }
  double shift = best;
  if (best > -span && best < span) {
    const double a = lagged_covariance(ref, mr, model, mm, best - 1), b = lagged_covariance(ref, mr, model, mm, best + 1);
    const double curvature = a - 2.0 * best_c + b;
    if (curvature < 0.0) shift += 0.5 * (a - b) / curvature;
  }
  c.lag = shift * dt;
  return c;
}

}  // namespace sphflume::wavegen
