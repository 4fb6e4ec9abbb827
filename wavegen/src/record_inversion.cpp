#include <wavegen/record_inversion.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include <wavegen/bound_waves.hpp>
#include <wavegen/dispersion.hpp>
#include <wavegen/fourier.hpp>
#include <wavegen/irregular_wave.hpp>
#include <wavegen/ramp.hpp>
#include <wavegen/spectral_analysis.hpp>
#include <wavegen/transfer_function.hpp>
#include <wavegen/validate.hpp>

namespace sphflume::wavegen {
namespace {

// Beds steeper than 1:10 are past where linear shoaling without reflection holds to a few per cent.
constexpr double mild_slope_limit = 0.1;
constexpr int path_panels = 400;
// Fixed-point iterations for the free part of a second-order record: the bound part is O(ka) of the free one,
// so each iteration gains a factor ka (4 leave ~1e-4 for ka = 0.1).
constexpr int bound_iterations = 4;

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

// The integral from the paddle to the gauge of a quantity of the local still-water depth: D q(depth) on a flat
// bed, the trapezoidal rule over path_panels panels on a sloping one.
template <class OfDepth>
double along_path(const InversionSpec& spec, OfDepth q) {
  if (!spec.depth_at) return spec.distance * q(spec.depth);
  const double dx = spec.distance / path_panels;
  double sum = 0.5 * (q(spec.depth_at(0.0)) + q(spec.depth_at(spec.distance)));
  for (int i = 1; i < path_panels; ++i) sum += q(spec.depth_at(i * dx));
  return sum * dx;
}

// Group speed of the angular frequency omega at depth d (Rayleigh 1877).
double group_speed_of(double omega, double d, double g) {
  const double k = wavenumber(omega, d, g);
  return group_velocity_ratio(k * d) * omega / k;
}

// Travel time from the paddle to the gauge of the frequency f at its group speed.
double travel_time(double f, const InversionSpec& spec) {
  const double omega = 2.0 * pi * f;
  return along_path(spec, [&](double d) {
    const double k = wavenumber(omega, d, spec.gravity);
    return k / (group_velocity_ratio(k * d) * omega);
  });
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
  const double phase = along_path(spec, [&](double d) { return wavenumber(omega, d, g); });
  if (!spec.depth_at) return {phase, 1.0};
  const double cg_gauge = group_speed_of(omega, spec.depth_at(spec.distance), g);
  return {phase, std::sqrt(cg_gauge / group_speed_of(omega, spec.depth_at(0.0), g))};
}

namespace {

using cd = std::complex<double>;

// The record made ready for the FFT: mean removed, checked (errors leave `out` with issues and return an empty
// series), ends tapered, padded in front and behind by the slowest band component's travel time plus the ramp.
std::vector<double> padded_record(const UniformRecord& record, const InversionSpec& spec, InvertedMotion& out) {
  const int n_rec = static_cast<int>(record.eta.size());
  const double dt = record.dt;
  out.dt = dt;
  if (n_rec < 8 || !(dt > 0.0)) {
    out.issues.push_back({"paddle.wave.file", static_cast<double>(n_rec), "a record of 8 or more uniform samples", true});
    return {};
  }
  std::vector<double> eta = record.eta;
  for (double v : eta) out.mean += v / n_rec;
  for (double& v : eta) v -= out.mean;
  out.peak_period = record_peak_period(eta, dt);
  const double duration = n_rec * dt, Tp = out.peak_period;
  if (!(Tp > 0.0) || duration < 3.0 * Tp) {
    out.issues.push_back({"paddle.wave.file", duration,
                          "a record of at least 3 peak periods (3 Tp = " + num(3.0 * Tp) + " s)", true});
    return {};
  }
  out.f_lo = spec.f_lo > 0.0 ? spec.f_lo : 0.5 / Tp;
  out.f_hi = spec.f_hi > 0.0 ? spec.f_hi : 3.0 / Tp;
  if (!(out.f_lo < out.f_hi)) {
    out.issues.push_back({"paddle.wave.f_min", out.f_lo, "< f_max = " + num(out.f_hi) + " Hz", true});
    return {};
  }
  const double f_top = out.f_hi * (1.0 + spec.taper), f_bottom = out.f_lo * (1.0 - spec.taper);
  // A band the tank cannot carry is refused: past kd = 4 pi (as any wave input), or past the record's Nyquist.
  const double kd_top = wavenumber(2.0 * pi * f_top, spec.depth, spec.gravity) * spec.depth;
  if (kd_top > kd_max || f_top > 0.5 / dt) {
    const double f_kd = angular_frequency(kd_max / spec.depth, spec.depth, spec.gravity) / (2.0 * pi);
    out.issues.push_back({"paddle.wave.f_max", out.f_hi,
                          "a band top f_max (1 + taper) = " + num(f_top) + " Hz under " + num(std::min(f_kd, 0.5 / dt)) +
                              " Hz: kd <= 4 pi at the paddle's depth (here " + num(kd_top) +
                              ") and the record's Nyquist frequency " + num(0.5 / dt) + " Hz",
                          true});
    return {};
  }
  warn_bed(spec, out.issues);
  double ramp = spec.ramp > 0.0 ? spec.ramp : Tp;
  if (2.0 * ramp > duration) ramp = 0.5 * duration;
  for (int j = 0; j < n_rec; ++j) eta[j] *= ramp_factor(j * dt, ramp) * ramp_factor(duration - dt - j * dt, ramp);
  double slowest = 0.0;
  for (int i = 0; i <= 50; ++i) slowest = std::max(slowest, travel_time(f_bottom + (f_top - f_bottom) * i / 50.0, spec));
  const int n_lead = static_cast<int>(std::ceil((slowest + ramp) / dt));
  out.lead = n_lead * dt;
  std::vector<double> y(static_cast<std::size_t>(fft_friendly_size(2 * n_lead + n_rec)), 0.0);
  std::copy(eta.begin(), eta.end(), y.begin() + n_lead);
  return y;
}

// The band applied to the record's coefficients; the share of the variance it leaves out, warned about over 5%.
std::vector<cd> band_limited(const std::vector<cd>& c, int n, const InversionSpec& spec, InvertedMotion& out) {
  std::vector<cd> b(c.size(), 0.0);
  double total = 0.0, kept = 0.0;
  for (int k = 1; 2 * k < n; ++k) {
    const double w = band_weight(k / (n * out.dt), out.f_lo, out.f_hi, spec.taper);
    total += std::norm(c[k]);
    kept += w * w * std::norm(c[k]);
    b[k] = w * c[k];
  }
  out.variance_outside = total > 0.0 ? 1.0 - kept / total : 0.0;
  if (out.variance_outside > 0.05)
    out.issues.push_back({"paddle.wave.f_min", out.f_lo,
                          "a band [" + num(out.f_lo) + ", " + num(out.f_hi) + "] Hz that carries the record: " +
                              num(100.0 * out.variance_outside) + "% of its variance lies outside and is not made",
                          false});
  return b;
}

// The FFT bins of a free first-order elevation as components at x = 0 (amplitude 2|c|/n); bins under 1e-4 of
// the largest are left out.
std::vector<WaveComponent> components_of(const std::vector<cd>& c, int n, double dt, double depth, double g) {
  double largest = 0.0;
  for (const cd& z : c) largest = std::max(largest, std::abs(z));
  std::vector<WaveComponent> out;
  for (int k = 1; 2 * k < n; ++k) {
    if (!(std::abs(c[k]) > 1e-4 * largest)) continue;
    WaveComponent w;
    w.f = k / (n * dt);
    w.omega = 2.0 * pi * w.f;
    w.k = wavenumber(w.omega, depth, g);
    w.amplitude = 2.0 * std::abs(c[k]) / n;
    w.phase = std::arg(c[k]);
    w.df = 1.0 / (n * dt);
    out.push_back(w);
  }
  return out;
}

double depth_at_gauge(const InversionSpec& spec) { return spec.depth_at ? spec.depth_at(spec.distance) : spec.depth; }

// The record's free first-order part: the band-limited record less the bound second-order elevation its own
// free part makes at the gauge (Sharma & Dean 1981), by fixed-point iteration (bound_iterations times).
std::vector<cd> free_first_order(const std::vector<double>& y, const std::vector<cd>& c_band, const InversionSpec& spec,
                                 InvertedMotion& out, std::vector<double>& bound) {
  const int n = static_cast<int>(y.size());
  std::vector<cd> c1 = c_band;
  for (int it = 0; it < bound_iterations; ++it) {
    bound = bound_elevation(components_of(c1, n, out.dt, depth_at_gauge(spec), spec.gravity), depth_at_gauge(spec), 0.0,
                            n, out.dt);
    std::vector<double> free = y;
    for (int j = 0; j < n; ++j) free[j] -= bound[j];
    const std::vector<cd> c = real_fft(free);
    for (int k = 1; 2 * k < n; ++k) c1[k] = band_weight(k / (n * out.dt), out.f_lo, out.f_hi, spec.taper) * c[k];
  }
  return c1;
}

// The free elevation at the gauge carried back to the paddle, per bin (x = 0 values).
std::vector<cd> at_the_paddle(const std::vector<cd>& c1, int n, double dt, const InversionSpec& spec) {
  std::vector<cd> a(c1.size(), 0.0);
  for (int k = 1; 2 * k < n; ++k) {
    if (c1[k] == cd(0.0)) continue;
    const Propagation p = propagate_to_paddle(2.0 * pi * k / (n * dt), spec);
    a[k] = c1[k] * std::polar(p.amplitude_ratio, p.phase);
  }
  return a;
}

// First order: X = -i A / (H/S), U = i omega X per bin (Biesel & Suquet 1951).
void linear_motion(const std::vector<cd>& a, int n, const InversionSpec& spec, InvertedMotion& out) {
  std::vector<cd> X(a.size(), 0.0), U(a.size(), 0.0);
  const cd i1(0.0, 1.0);
  for (int k = 1; 2 * k < n; ++k) {
    if (a[k] == cd(0.0)) continue;
    const double omega = 2.0 * pi * k / (n * out.dt);
    X[k] = -i1 * a[k] / piston_height_to_stroke(wavenumber(omega, spec.depth, spec.gravity) * spec.depth);
    U[k] = i1 * omega * X[k];
  }
  out.motion.X = inverse_real_fft(X, n);
  out.motion.U = inverse_real_fft(U, n);
}

// Second order: the first-order motion of the free components plus the sub- and super-harmonic paddle motion
// that keeps the paddle from making spurious free second-order waves (Schaffer 1996), in the time domain.
void second_order_motion(const std::vector<cd>& a, int n, const InversionSpec& spec, InvertedMotion& out) {
  const IrregularPaddleMotion paddle(components_of(a, n, out.dt, spec.depth, spec.gravity), spec.depth, spec.gravity, 2,
                                     SecondOrderProjection::progressive_mode, spec.subharmonic_cut);
  out.motion.X.resize(static_cast<std::size_t>(n));
  out.motion.U.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const Kinematics k = paddle.evaluate(j * out.dt);
    out.motion.X[j] = k.X, out.motion.U[j] = k.U;
  }
}

}  // namespace

InvertedMotion invert_record(const UniformRecord& record, const InversionSpec& spec) {
  InvertedMotion out;
  const std::vector<double> y = padded_record(record, spec, out);
  if (y.empty()) return out;
  const int n = static_cast<int>(y.size());
  const std::vector<cd> c_band = band_limited(real_fft(y), n, spec, out);
  std::vector<double> bound(static_cast<std::size_t>(n), 0.0);
  const std::vector<cd> c1 = spec.order >= 2 ? free_first_order(y, c_band, spec, out, bound) : c_band;
  const std::vector<cd> a = at_the_paddle(c1, n, out.dt, spec);
  if (spec.order >= 2) second_order_motion(a, n, spec, out);
  else linear_motion(a, n, spec, out);
  out.predicted = inverse_real_fft(c1, n);
  for (int j = 0; j < n; ++j) out.predicted[j] += bound[j];
  out.target = y;
  out.motion.t.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) out.motion.t[j] = j * out.dt;
  return out;
}

}  // namespace sphflume::wavegen
