#include <wavegen/record_inversion.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include <wavegen/dispersion.hpp>
#include <wavegen/fourier.hpp>
#include <wavegen/ramp.hpp>
#include <wavegen/spectral_analysis.hpp>
#include <wavegen/transfer_function.hpp>
#include <wavegen/validate.hpp>

namespace sphflume::wavegen {
namespace {

// Beds steeper than 1:10 are past where linear shoaling without reflection holds to a few per cent.
constexpr double mild_slope_limit = 0.1;
constexpr int path_panels = 400;

std::string num(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

// The periodogram's peak smoothed over +-0.05 Hz (a laboratory sea's peak is wider; a tone stays put).
double record_peak_period(const std::vector<double>& eta, double dt) {
  const double fp = smoothed_peak_frequency(periodogram(eta, dt), 0.05);
  return fp > 0.0 ? 1.0 / fp : 0.0;
}

// Travel time from the paddle to the gauge of the frequency f at its group speed.
double travel_time(double f, const InversionSpec& spec) {
  const double omega = 2.0 * pi * f;
  auto slowness = [&](double d) {
    const double k = wavenumber(omega, d, spec.gravity);
    return k / (group_velocity_ratio(k * d) * omega);
  };
  if (!spec.depth_at) return spec.distance * slowness(spec.depth);
  const double dx = spec.distance / path_panels;
  double t = 0.5 * (slowness(spec.depth_at(0.0)) + slowness(spec.depth_at(spec.distance)));
  for (int i = 1; i < path_panels; ++i) t += slowness(spec.depth_at(i * dx));
  return t * dx;
}

void warn_bed(const InversionSpec& spec, std::vector<Issue>& issues) {
  if (!spec.depth_at) return;
  const double dx = spec.distance / path_panels;
  double steepest = 0.0;
  for (int i = 0; i < path_panels; ++i)
    steepest = std::max(steepest, std::abs(spec.depth_at((i + 1) * dx) - spec.depth_at(i * dx)) / dx);
  if (steepest > mild_slope_limit)
    issues.push_back({"tank.bed", steepest,
                      "a bed between the paddle and the gauge no steeper than 1:10 for linear shoaling (here 1:" +
                          num(1.0 / steepest) + "): the inversion's amplitudes are uncertain",
                      false});
}

}  // namespace

double band_weight(double f, double f_lo, double f_hi, double taper) {
  if (f >= f_lo && f <= f_hi) return 1.0;
  const double lo = f_lo * (1.0 - taper), hi = f_hi * (1.0 + taper);
  if (f <= lo || f >= hi || !(taper > 0.0)) return 0.0;
  const double s = f < f_lo ? (f - lo) / (f_lo - lo) : (hi - f) / (hi - f_hi);
  return 0.5 * (1.0 - std::cos(pi * s));
}

Propagation propagate_to_paddle(double omega, const InversionSpec& spec) {
  const double g = spec.gravity;
  if (!spec.depth_at) return {wavenumber(omega, spec.depth, g) * spec.distance, 1.0};
  const double dx = spec.distance / path_panels;
  auto k_at = [&](double x) { return wavenumber(omega, spec.depth_at(x), g); };
  double phase = 0.5 * (k_at(0.0) + k_at(spec.distance));
  for (int i = 1; i < path_panels; ++i) phase += k_at(i * dx);
  auto cg = [&](double d) {
    const double k = wavenumber(omega, d, g);
    return group_velocity_ratio(k * d) * omega / k;
  };
  return {phase * dx, std::sqrt(cg(spec.depth_at(spec.distance)) / cg(spec.depth_at(0.0)))};
}

InvertedMotion invert_linear(const UniformRecord& record, const InversionSpec& spec) {
  InvertedMotion out;
  const int n_rec = static_cast<int>(record.eta.size());
  const double dt = record.dt;
  out.dt = dt;
  if (n_rec < 8 || !(dt > 0.0)) {
    out.issues.push_back({"paddle.wave.file", static_cast<double>(n_rec), "a record of 8 or more uniform samples", true});
    return out;
  }
  std::vector<double> eta = record.eta;
  for (double v : eta) out.mean += v / n_rec;
  for (double& v : eta) v -= out.mean;
  out.peak_period = record_peak_period(eta, dt);
  const double duration = n_rec * dt, Tp = out.peak_period;
  if (!(Tp > 0.0) || duration < 3.0 * Tp) {
    out.issues.push_back({"paddle.wave.file", duration,
                          "a record of at least 3 peak periods (3 Tp = " + num(3.0 * Tp) + " s)", true});
    return out;
  }
  out.f_lo = spec.f_lo > 0.0 ? spec.f_lo : 0.5 / Tp;
  out.f_hi = spec.f_hi > 0.0 ? spec.f_hi : 3.0 / Tp;
  if (!(out.f_lo < out.f_hi)) {
    out.issues.push_back({"paddle.wave.f_min", out.f_lo, "< f_max = " + num(out.f_hi) + " Hz", true});
    return out;
  }
  const double f_top = out.f_hi * (1.0 + spec.taper), f_bottom = out.f_lo * (1.0 - spec.taper);
  const double kd_top = wavenumber(2.0 * pi * f_top, spec.depth, spec.gravity) * spec.depth;
  if (kd_top > kd_max)
    out.issues.push_back({"paddle.wave.f_max", f_top,
                          "kd <= " + num(kd_max) + " at the top of the band (here " + num(kd_top) + ")", false});
  warn_bed(spec, out.issues);

  double ramp = spec.ramp > 0.0 ? spec.ramp : Tp;
  if (2.0 * ramp > duration) ramp = 0.5 * duration;
  for (int j = 0; j < n_rec; ++j) {
    const double t = j * dt;
    eta[j] *= ramp_factor(t, ramp) * ramp_factor(duration - dt - t, ramp);
  }
  double slowest = 0.0;
  for (int i = 0; i <= 50; ++i) slowest = std::max(slowest, travel_time(f_bottom + (f_top - f_bottom) * i / 50.0, spec));
  const int n_lead = static_cast<int>(std::ceil((slowest + ramp) / dt));
  const int n = fft_friendly_size(2 * n_lead + n_rec);
  out.lead = n_lead * dt;
  std::vector<double> y(static_cast<std::size_t>(n), 0.0);
  std::copy(eta.begin(), eta.end(), y.begin() + n_lead);

  const std::vector<std::complex<double>> c = real_fft(y);
  std::vector<std::complex<double>> X(c.size()), U(c.size()), P(c.size());
  double total = 0.0, kept = 0.0;
  const std::complex<double> i1(0.0, 1.0);
  for (int k = 1; 2 * k < n; ++k) {
    const double f = k / (n * dt), w = band_weight(f, out.f_lo, out.f_hi, spec.taper);
    total += std::norm(c[k]);
    kept += w * w * std::norm(c[k]);
    if (w == 0.0) continue;
    const double omega = 2.0 * pi * f;
    const double kd = wavenumber(omega, spec.depth, spec.gravity) * spec.depth;
    const Propagation p = propagate_to_paddle(omega, spec);
    const std::complex<double> a_paddle = c[k] * std::polar(p.amplitude_ratio, p.phase);
    X[k] = -i1 * a_paddle / piston_height_to_stroke(kd) * w;
    U[k] = i1 * omega * X[k];
    P[k] = w * c[k];
  }
  out.variance_outside = total > 0.0 ? 1.0 - kept / total : 0.0;
  if (out.variance_outside > 0.05)
    out.issues.push_back({"paddle.wave.f_min", out.f_lo,
                          "a band [" + num(out.f_lo) + ", " + num(out.f_hi) + "] Hz that carries the record: " +
                              num(100.0 * out.variance_outside) + "% of its variance lies outside and is not made",
                          false});
  out.motion.X = inverse_real_fft(X, n);
  out.motion.U = inverse_real_fft(U, n);
  out.predicted = inverse_real_fft(P, n);
  out.target = y;
  out.motion.t.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) out.motion.t[j] = j * dt;
  return out;
}

}  // namespace sphflume::wavegen
