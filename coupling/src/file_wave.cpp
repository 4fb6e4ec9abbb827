// The file behind [paddle.wave] kind = "motion" or "record", and `sphflume invert`: read and checked row by
// row, then turned into the MeasuredMotion the paddle follows; a record through wavegen's linear inversion.
#include "sphflume/coupling/file_wave.hpp"

#include <algorithm>
#include <cmath>

#include <wavegen/measured_motion.hpp>
#include <wavegen/periodic_record.hpp>
#include <wavegen/record_inversion.hpp>
#include <wavegen/record_statistics.hpp>
#include <wavegen/spectral_analysis.hpp>

#include "sphflume/io/number_table.hpp"
#include "sphflume/io/scene_keys.hpp"

namespace sphflume {
namespace {

struct Samples {
  std::vector<double> t, v, u;
  std::vector<int> lines;
};

// Finite values at strictly increasing times, no step longer than max_gap: else an error naming the line.
void check_rows(const std::string& file, const Samples& s, double max_gap) {
  auto row_fail = [&](std::size_t i, const std::string& what) {
    throw FileWaveError("paddle.wave.file", file + ":" + std::to_string(s.lines[i]) + ": " + what);
  };
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!std::isfinite(s.t[i])) row_fail(i, "the time is not a number");
    if (!std::isfinite(s.v[i]) || (!s.u.empty() && !std::isfinite(s.u[i])))
      row_fail(i, "a value is not a number (NaN or an empty cell)");
    if (i > 0 && !(s.t[i] > s.t[i - 1]))
      row_fail(i, "time " + fmt_num(s.t[i]) + " s is not after the previous row's " + fmt_num(s.t[i - 1]) +
                      " s: allowed strictly increasing times (a duplicate or a decreasing time)");
  }
  if (s.t.size() < 4)
    throw FileWaveError("paddle.wave.file", file + ": " + std::to_string(s.t.size()) + " rows: allowed 4 or more");
  const double gap = max_gap > 0.0 ? max_gap : 3.0 * wavegen::median_step(s.t);
  for (std::size_t i = 1; i < s.t.size(); ++i)
    if (s.t[i] - s.t[i - 1] > gap * (1.0 + 1e-9))
      throw FileWaveError("paddle.wave.max_gap", file + ":" + std::to_string(s.lines[i]) + ": a gap of " +
                                                     fmt_num(s.t[i] - s.t[i - 1]) + " s after line " +
                                                     std::to_string(s.lines[i - 1]) + ": allowed steps up to " +
                                                     fmt_num(gap) + " s (paddle.wave.max_gap)");
}

Samples read_samples(const FileWaveRequest& q, PaddleFileWave& fw) {
  fw.file = q.file;
  fw.column = q.column;
  Samples s;
  try {
    const NumberTable tab = read_number_table(q.file, q.file);
    s.t = tab.columns[column_index(tab, q.time_column, "paddle.wave.time_column")];
    s.v = tab.columns[column_index(tab, q.column, "paddle.wave.column")];
    if (q.velocity_column) s.u = tab.columns[column_index(tab, *q.velocity_column, "paddle.wave.velocity_column")];
    s.lines = tab.lines;
  } catch (const TableError& e) {
    throw FileWaveError("paddle.wave.file", e.what());
  }
  fw.rows = s.t.size();
  check_rows(q.file, s, q.max_gap);
  for (double& v : s.v) v *= q.scale;
  for (double& u : s.u) u *= q.scale;
  return s;
}

void warn(PaddleFileWave& fw, const std::string& key, double value, const std::string& text) {
  fw.issues.push_back({key, value, text, false});
}

void warn_centimetres(PaddleFileWave& fw, const std::vector<double>& v, double depth) {
  double largest = 0.0;
  for (double x : v) largest = std::max(largest, std::abs(x));
  if (largest > depth)
    warn(fw, "paddle.wave.scale", largest,
         "values in metres: the largest is " + fmt_num(largest) + " m, more than the depth " + fmt_num(depth) +
             " m (centimetres? paddle.wave.scale = 0.01)");
}

// A logged velocity should be the displacement's slope (else: another unit, sign or time base).
void warn_inconsistent_velocity(PaddleFileWave& fw, const wavegen::MeasuredMotion& m) {
  if (m.U.empty()) return;
  const std::vector<double> slope = wavegen::clamped_spline_slopes(m.t, m.X);
  double d2 = 0.0, u2 = 0.0;
  // The end slopes are clamped to zero: the interior knots only.
  for (std::size_t i = 1; i + 1 < m.U.size(); ++i) d2 += std::pow(m.U[i] - slope[i], 2), u2 += m.U[i] * m.U[i];
  if (u2 > 0.0 && std::sqrt(d2 / u2) > 0.1)
    warn(fw, "paddle.wave.velocity_column", std::sqrt(d2 / u2),
         "a velocity consistent with the displacement: its RMS difference from the displacement's slope is " +
             fmt_num(100.0 * std::sqrt(d2 / u2)) + "% of its RMS (another unit, sign or time base?)");
}

// Uniform steps for the FFT: an irregular record resampled at its median step by the cubic spline.
wavegen::UniformRecord uniform_record(const Samples& s, PaddleFileWave& fw) {
  wavegen::UniformRecord u;
  u.t0 = s.t.front();
  u.dt = wavegen::median_step(s.t);
  bool irregular = false;
  for (std::size_t i = 1; i < s.t.size(); ++i) irregular |= std::abs(s.t[i] - s.t[i - 1] - u.dt) > 1e-6 * u.dt;
  if (!irregular) {
    u.eta = s.v;
    return u;
  }
  const wavegen::MotionSpline spline({s.t, s.v, {}}, 0.0);
  const auto n = static_cast<std::size_t>(std::floor((s.t.back() - u.t0) / u.dt + 1e-9)) + 1;
  for (std::size_t j = 0; j < n; ++j) u.eta.push_back(spline(u.t0 + static_cast<double>(j) * u.dt).X);
  warn(fw, "paddle.wave.file", u.dt,
       "uniform sampling: the record was resampled at its median step " + fmt_num(u.dt) + " s by a cubic spline");
  return u;
}

// The samples' harmonics of 1 / record_period repeated over whole periods covering the duration.
wavegen::UniformRecord repeated_record(const FileWaveRequest& q, const Samples& s, PaddleFileWave& fw) {
  const double span = s.t.back() - s.t.front();
  if (span < q.record_period)
    throw FileWaveError("paddle.wave.record_period", q.file + ": its samples span " + fmt_num(span) + " s: allowed a " +
                                                         "record_period up to that (at least one period of samples), got " +
                                                         fmt_num(q.record_period) + " s");
  if (static_cast<int>(s.t.size()) < 2 * q.harmonics + 1)
    throw FileWaveError("paddle.wave.harmonics", q.file + ": " + std::to_string(s.t.size()) + " samples fit at most " +
                                                     std::to_string((s.t.size() - 1) / 2) + " harmonics, got " +
                                                     std::to_string(q.harmonics));
  // 64 samples a period carry the 8th harmonic at 8 points a wavelength in time.
  const int per_period = std::max(64, 8 * q.harmonics);
  const double whole = std::ceil(std::max(q.duration, span) / q.record_period);
  if (whole * per_period > 5e7)
    throw FileWaveError("paddle.wave.record_period", q.file + ": " + fmt_num(whole * per_period) +
                                                         " samples to play the record over time.end: allowed up to 5e7 "
                                                         "(a shorter time.end or a longer record_period)");
  const int periods = static_cast<int>(whole);
  // The search stretches the samples' times: a record of barely one period can end under one (invalid_argument).
  const wavegen::PeriodicRecord p = [&] {
    try {
      return wavegen::periodic_record(s.t, s.v, q.record_period, q.harmonics, periods, per_period, q.period_search);
    } catch (const std::invalid_argument& e) {
      throw FileWaveError("paddle.wave.record_period", q.file + ": " + e.what() +
                                                           ": allowed a record of more than one period of samples");
    }
  }();
  fw.samples_period = p.samples_period;
  if (std::abs(p.samples_period / q.record_period - 1.0) > 0.002)
    warn(fw, "paddle.wave.period_search", p.samples_period,
         "samples repeating with record_period: they repeat best every " + fmt_num(p.samples_period) + " s, " +
             fmt_num(100.0 * (p.samples_period / q.record_period - 1.0)) + "% off " + fmt_num(q.record_period) +
             " s, and were stretched to it (a digitised figure's time axis? else set paddle.wave.period_search = 0)");
  const double left = p.sample_std > 0.0 ? p.fit.residual_rms / p.sample_std : 0.0;
  fw.record_period = q.record_period;
  fw.harmonics = q.harmonics;
  fw.repeated_periods = periods;
  fw.harmonic_residual = left;
  if (left > 0.1)
    warn(fw, "paddle.wave.harmonics", left,
         "a record of a regular wave of period " + fmt_num(q.record_period) + " s: " + std::to_string(q.harmonics) +
             " harmonics leave " + fmt_num(100.0 * left) + "% of its standard deviation unexplained (another period, "
             "more harmonics, or not a regular wave?)");
  return p.record;
}

void warn_mean(PaddleFileWave& fw, const wavegen::MomentStats& m) {
  if (std::abs(m.mean) > 0.1 * m.std)
    warn(fw, "paddle.wave.file", m.mean,
         "a record about still water: its mean " + fmt_num(m.mean) + " m is over a tenth of its standard deviation " +
             fmt_num(m.std) + " m (removed before the inversion)");
}

}  // namespace

wavegen::MeasuredMotion read_motion_file(const FileWaveRequest& q, const wavegen::WaveInput& in, PaddleFileWave& fw) {
  const Samples s = read_samples(q, fw);
  fw.time_offset = q.time_offset.value_or(s.t.front());
  wavegen::MeasuredMotion m;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < fw.time_offset) continue;
    m.t.push_back(s.t[i] - fw.time_offset);
    m.X.push_back(s.v[i]);
    if (!s.u.empty()) m.U.push_back(s.u[i]);
  }
  if (m.t.size() < 4)
    throw FileWaveError("paddle.wave.time_offset", "= " + fmt_num(fw.time_offset) + " s leaves " + std::to_string(m.t.size()) +
                                                       " samples of " + q.file + ": allowed up to its 4th last time " +
                                                       fmt_num(s.t[s.t.size() - 4]) + " s");
  // The paddle stands at rest at x = 0 before the motion: displacements from the first sample.
  const double x0 = m.X.front();
  for (double& x : m.X) x -= x0;
  warn_centimetres(fw, m.X, in.depth);
  double u_max = 0.0;
  for (std::size_t i = 1; i < m.t.size(); ++i) u_max = std::max(u_max, std::abs(m.X[i] - m.X[i - 1]) / (m.t[i] - m.t[i - 1]));
  const double u_start = std::abs(m.X[1] - m.X[0]) / (m.t[1] - m.t[0]);
  if (in.ramp_duration == 0.0 && u_start > 0.05 * u_max)
    warn(fw, "paddle.wave.ramp", 0.0,
         "> 0 s: the motion starts moving (" + fmt_num(u_start) + " m/s at its first sample) and the paddle would jump to it");
  warn_inconsistent_velocity(fw, m);
  return wavegen::describe_motion(std::move(m), in.ramp_duration, in.depth, in.gravity);
}

wavegen::MeasuredMotion read_record_file(const FileWaveRequest& q, const wavegen::WaveInput& in, PaddleFileWave& fw) {
  const Samples s = read_samples(q, fw);
  fw.is_record = true;
  fw.order = q.order;
  fw.subharmonic_cut = q.subharmonic_cut;
  fw.gauge_x = q.gauge_x;
  const wavegen::UniformRecord rec = q.record_period > 0.0 ? repeated_record(q, s, fw) : uniform_record(s, fw);
  warn_centimetres(fw, rec.eta, in.depth);
  const wavegen::MomentStats stats = wavegen::moments(rec.eta);
  warn_mean(fw, stats);
  if (q.gauge_x < 3.0 * in.depth * (1.0 - 1e-9))
    warn(fw, "paddle.wave.gauge_x", q.gauge_x,
         ">= 3 depths (" + fmt_num(3.0 * in.depth) + " m): closer, the paddle's evanescent near field reaches the gauge");
  wavegen::InversionSpec spec;
  spec.depth = in.depth;
  spec.distance = q.gauge_x;
  spec.gravity = in.gravity;
  spec.f_lo = q.f_lo;
  spec.f_hi = q.f_hi;
  spec.taper = q.taper;
  spec.ramp = in.ramp_duration;
  spec.depth_at = q.depth_at;
  spec.order = q.order;
  spec.subharmonic_cut = q.subharmonic_cut;
  wavegen::InvertedMotion inv = wavegen::invert_record(rec, spec);
  for (const wavegen::Issue& i : inv.issues) {
    if (i.is_error) throw FileWaveError(i.key, q.file + ": " + fmt_num(i.value) + ": allowed " + i.allowed);
    fw.issues.push_back(i);
  }
  fw.lead = inv.lead;
  fw.record_duration = static_cast<double>(rec.eta.size()) * rec.dt;
  fw.dt = inv.dt;
  fw.target = std::move(inv.target);
  fw.predicted = std::move(inv.predicted);
  fw.f_lo = inv.f_lo;
  fw.f_hi = inv.f_hi;
  fw.record_peak_period = inv.peak_period;
  fw.variance_outside = inv.variance_outside;
  wavegen::MeasuredMotion m = wavegen::describe_motion(std::move(inv.motion), in.ramp_duration, in.depth, in.gravity);
  // The motion's span holds the lead and the tail at rest: the record says better what wave it is.
  m.height = wavegen::significant_height_m0(stats.std * stats.std);
  m.peak_period = inv.peak_period;
  return m;
}

const GaugeScene* driving_gauge(const Scene& s) {
  if (!s.paddle || !s.paddle->from_file || !s.paddle->from_file->is_record) return nullptr;
  for (const GaugeScene& g : s.gauges)
    if (std::abs(g.x - s.paddle->from_file->gauge_x) <= 0.5 * s.numerics.dx) return &g;
  return nullptr;
}

}  // namespace sphflume
