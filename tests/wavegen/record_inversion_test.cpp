#include <wavegen/record_inversion.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/bound_waves.hpp>
#include <wavegen/dispersion.hpp>
#include <wavegen/harmonic_analysis.hpp>
#include <wavegen/measured_motion.hpp>
#include <wavegen/target_elevation.hpp>
#include <wavegen/transfer_function.hpp>
#include <wavegen/wavemaker.hpp>

using namespace sphflume::wavegen;

namespace {
struct Component {
  double a, T, phase;
};

// eta(D, t) of linear components that the paddle made (eta(x, t) = a cos(w t - k x + phase)), sampled at the gauge.
UniformRecord record_at(const std::vector<Component>& cs, double depth, double D, double dt, double duration) {
  UniformRecord r;
  r.dt = dt;
  for (double t = 0.0; t < duration; t += dt) {
    double eta = 0.0;
    for (const Component& c : cs) {
      const double w = 2.0 * pi / c.T;
      eta += c.a * std::cos(w * t - wavenumber(w, depth) * D + c.phase);
    }
    r.eta.push_back(eta);
  }
  return r;
}

// The displacement's complex amplitude at w over [t0, t1] of the inverted motion, by least squares.
std::complex<double> displacement_amplitude(const InvertedMotion& inv, double w, double t0, double t1) {
  std::vector<double> t, x;
  for (std::size_t j = 0; j < inv.motion.t.size(); ++j)
    if (inv.motion.t[j] >= t0 && inv.motion.t[j] <= t1) t.push_back(inv.motion.t[j]), x.push_back(inv.motion.X[j]);
  return fit_harmonics(t, x, w, 1).amplitude[0];
}
}  // namespace

TEST(BandWeight, OneInsideRaisedCosineOutsideZeroBeyond) {
  EXPECT_EQ(band_weight(0.5, 0.4, 1.2, 0.2), 1.0);
  EXPECT_EQ(band_weight(0.4 * 0.8, 0.4, 1.2, 0.2), 0.0);
  EXPECT_NEAR(band_weight(0.4 * 0.9, 0.4, 1.2, 0.2), 0.5, 1e-12);
  EXPECT_NEAR(band_weight(1.2 * 1.1, 0.4, 1.2, 0.2), 0.5, 1e-12);
  EXPECT_EQ(band_weight(2.0, 0.4, 1.2, 0.2), 0.0);
}

TEST(Propagation, FlatBedIsKDAndAMildSlopeShoals) {
  InversionSpec flat;
  flat.depth = 0.5;
  flat.distance = 2.0;
  const double w = 2.0 * pi / 1.5;
  EXPECT_NEAR(propagate_to_paddle(w, flat).phase, wavenumber(w, 0.5) * 2.0, 1e-12);
  EXPECT_EQ(propagate_to_paddle(w, flat).amplitude_ratio, 1.0);
  // 1:20 from 0.5 m to 0.4 m: the gauge sees the shoaled wave, so the paddle's is smaller by sqrt(cg_g / cg_p).
  InversionSpec slope = flat;
  slope.depth_at = [](double x) { return 0.5 - x / 20.0; };
  const Propagation p = propagate_to_paddle(w, slope);
  auto cg = [&](double d) { return group_velocity_ratio(wavenumber(w, d) * d) * w / wavenumber(w, d); };
  EXPECT_NEAR(p.amplitude_ratio, std::sqrt(cg(0.4) / cg(0.5)), 1e-12);
  EXPECT_LT(p.amplitude_ratio, 1.0);
  // The phase lies between the flat beds at either depth.
  EXPECT_GT(p.phase, wavenumber(w, 0.5) * 2.0);
  EXPECT_LT(p.phase, wavenumber(w, 0.4) * 2.0);
}

TEST(LinearInversion, BichromaticRecordGivesTheBieselStrokeAndPhaseAtEachFrequency) {
  // Two components at the gauge 2 m from the paddle in 0.5 m of water: the inverted paddle must move as linear
  // wavemaker theory says, X = (a / (H/S)) sin(w t + phase) at each frequency (within 3 % and 5 degrees).
  const double d = 0.5, D = 2.0;
  const std::vector<Component> cs = {{0.02, 1.6, 0.3}, {0.012, 1.1, -1.0}};
  InversionSpec spec;
  spec.depth = d;
  spec.distance = D;
  spec.f_lo = 0.4;
  spec.f_hi = 1.2;
  const InvertedMotion inv = invert_record(record_at(cs, d, D, 0.02, 80.0), spec);
  ASSERT_FALSE(inv.motion.X.empty());
  EXPECT_FALSE(has_errors(inv.issues));
  for (const Component& c : cs) {
    const double w = 2.0 * pi / c.T, kd = wavenumber(w, d) * d;
    // Record time t is simulation time t + lead; fit away from the tapered ends.
    const std::complex<double> X = displacement_amplitude(inv, w, inv.lead + 10.0, inv.lead + 60.0);
    const std::complex<double> expected =
        std::polar(c.a / piston_height_to_stroke(kd), c.phase - w * inv.lead - pi / 2.0);
    EXPECT_NEAR(std::abs(X) / std::abs(expected), 1.0, 0.03) << c.T;
    EXPECT_NEAR(std::remainder(std::arg(X) - std::arg(expected), 2.0 * pi) * 180.0 / pi, 0.0, 5.0) << c.T;
  }
}

TEST(LinearInversion, ForwardLinearTheoryFromTheMotionReproducesTheRecord) {
  // Round trip through two independent paths: the inversion (FFT, divided by H/S, advanced by k D) and the
  // forward prediction (the motion's spline resampled, FFT, times H/S, delayed by k x). Within 2 % RMS of the
  // record's standard deviation, away from the tapered ends.
  const double d = 0.6, D = 1.8;
  std::vector<Component> cs;
  for (int i = 0; i < 12; ++i) cs.push_back({0.004 + 0.001 * (i % 4), 1.0 + 0.07 * i, 0.9 * i});
  InversionSpec spec;
  spec.depth = d;
  spec.distance = D;
  spec.f_lo = 0.4;
  spec.f_hi = 1.5;
  const UniformRecord rec = record_at(cs, d, D, 0.025, 120.0);
  const InvertedMotion inv = invert_record(rec, spec);
  ASSERT_FALSE(inv.motion.X.empty());
  WaveInput in;
  in.depth = d;
  in.wave = describe_motion(inv.motion, 0.0, d, in.gravity);
  const TargetElevation eta(in);
  double err2 = 0.0, var = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < rec.eta.size(); j += 4) {
    const double t = j * rec.dt;
    if (t < 10.0 || t > 110.0) continue;
    err2 += std::pow(eta(D, t + inv.lead) - rec.eta[j], 2);
    var += rec.eta[j] * rec.eta[j];
    ++n;
  }
  EXPECT_LT(std::sqrt(err2 / var), 0.02);
  EXPECT_GT(n, 900);
}

TEST(LinearInversion, ARecordShorterThanThreePeakPeriodsIsRefused) {
  // Two periods: the periodogram resolves the peak only to 1 / duration, so the test stays clear of 3.
  const UniformRecord rec = record_at({{0.02, 2.0, 0.0}}, 0.5, 2.0, 0.02, 4.0);
  InversionSpec spec;
  spec.depth = 0.5;
  spec.distance = 2.0;
  const InvertedMotion inv = invert_record(rec, spec);
  EXPECT_TRUE(inv.motion.X.empty());
  ASSERT_TRUE(has_errors(inv.issues));
  EXPECT_EQ(inv.issues.front().key, "paddle.wave.file");
}

TEST(LinearInversion, VarianceOutsideTheBandIsReported) {
  // A long wave (T = 8 s) the default band (from 0.5 fp) leaves out: named in a warning, with its share.
  const UniformRecord rec = record_at({{0.02, 1.5, 0.0}, {0.015, 8.0, 0.0}}, 0.5, 2.0, 0.02, 120.0);
  InversionSpec spec;
  spec.depth = 0.5;
  spec.distance = 2.0;
  const InvertedMotion inv = invert_record(rec, spec);
  EXPECT_NEAR(inv.variance_outside, 0.015 * 0.015 / (0.02 * 0.02 + 0.015 * 0.015), 0.05);
  bool warned = false;
  for (const Issue& i : inv.issues) warned |= !i.is_error && i.key == "paddle.wave.f_min";
  EXPECT_TRUE(warned);
}

TEST(LinearInversion, TheElevationOfAJonswapPaddleIsInvertedBackToItsMotion) {
  // wavegen's own irregular paddle (200 components, X_n = -i A_n / (H/S)_n) makes eta at x = 2 m by linear
  // theory (TargetElevation); the inversion of that record must give the paddle's motion back, shifted by the
  // lead: within 2 % RMS of its standard deviation over the record's interior.
  WaveInput in;
  JonswapWave j;
  j.Hs = 0.05;
  j.Tp = 1.5;
  j.band.seed = 7;
  in.wave = j;
  in.depth = 0.5;
  in.ramp_duration = 3.0;
  const double D = 2.0, dt = 0.02, duration = 80.0;
  const TargetElevation eta(in);
  UniformRecord rec;
  rec.dt = dt;
  for (double t = 0.0; t < duration; t += dt) rec.eta.push_back(eta(D, t));
  InversionSpec spec;
  spec.depth = in.depth;
  spec.distance = D;
  // The paddle's band, so the inversion carries what the paddle made (and no more).
  spec.f_lo = 0.5 / j.Tp;
  spec.f_hi = 3.0 / j.Tp;
  spec.taper = 0.05;
  spec.ramp = 3.0;
  const InvertedMotion inv = invert_record(rec, spec);
  ASSERT_FALSE(inv.motion.X.empty());
  const WavemakerCommand paddle(in);
  const MotionSpline inverted(inv.motion, 0.0);
  double err2 = 0.0, var = 0.0;
  for (double t = 15.0; t < duration - 15.0; t += 0.05) {
    const double X = paddle.displacement(t);
    err2 += std::pow(inverted(t + inv.lead).X - X, 2);
    var += X * X;
  }
  EXPECT_LT(std::sqrt(err2 / var), 0.02);
}

namespace {
// A second-order JONSWAP record at the gauge (synthesise_record): Hs 0.1 m, Tp 1.5 s in 0.5 m of water
// (Hs / d = 0.2).
UniformRecord second_order_record(int n, double dt, double depth) {
  WaveInput in;
  JonswapWave j;
  j.Hs = 0.1;
  j.Tp = 1.5;
  j.band.seed = 3;
  in.wave = j;
  in.depth = depth;
  UniformRecord r;
  r.dt = dt;
  r.eta = synthesise_record(in, 0.0, n, dt, 2);
  return r;
}

// The inversion of that record 2 m in front of the paddle, second order, the band 0.5-3 fp.
InversionSpec second_order_spec(double depth) {
  InversionSpec spec;
  spec.depth = depth;
  spec.distance = 2.0;
  spec.f_lo = 0.5 / 1.5;
  spec.f_hi = 3.0 / 1.5;
  spec.taper = 0.05;
  spec.ramp = 3.0;
  spec.order = 2;
  return spec;
}

// RMS(predicted - record) / std(record) over the record's interior (away from the tapered ends).
double round_trip_error(const InvertedMotion& inv, const UniformRecord& rec) {
  const auto lead = static_cast<std::size_t>(std::lround(inv.lead / rec.dt));
  double e2 = 0.0, v2 = 0.0;
  for (std::size_t j = 500; j + 500 < rec.eta.size(); ++j) {
    e2 += std::pow(inv.predicted[lead + j] - rec.eta[j], 2);
    v2 += rec.eta[j] * rec.eta[j];
  }
  return std::sqrt(e2 / v2);
}
}  // namespace

TEST(SecondOrderInversion, ASecondOrderRecordReproducesItselfWithinTwoPercentAndTheLinearPathDoesNot) {
  // 120 s at 0.02 s. Order 2 finds the free part, whose first and second order together make the record again;
  // the linear path makes the band-limited record as if it were free, losing the bound long waves and harmonics.
  const double d = 0.5;
  const UniformRecord rec = second_order_record(6000, 0.02, d);
  InversionSpec spec = second_order_spec(d);
  const InvertedMotion second = invert_record(rec, spec);
  spec.order = 1;
  const InvertedMotion first = invert_record(rec, spec);
  const double e2 = round_trip_error(second, rec), e1 = round_trip_error(first, rec);
  EXPECT_LT(e2, 0.02);
  EXPECT_GT(e1, 2.0 * e2);
  RecordProperty("order2_rms_over_std", std::to_string(e2));
  RecordProperty("order1_rms_over_std", std::to_string(e1));
}

namespace {
// The paddle's mean position while the waves pass, from rest as the SPH paddle integrates U (the inverted X
// itself has its mean removed over the padded record), over the record's interior.
double mean_position(const InvertedMotion& inv, double dt) {
  double x = 0.0, sum = 0.0;
  int count = 0;
  const auto from = static_cast<std::size_t>(std::lround((inv.lead + 10.0) / dt));
  const auto to = inv.motion.U.size() - static_cast<std::size_t>(std::lround((inv.lead + 10.0) / dt));
  for (std::size_t j = 1; j < inv.motion.U.size(); ++j) {
    x += 0.5 * (inv.motion.U[j - 1] + inv.motion.U[j]) * dt;
    if (j >= from && j < to) sum += x, ++count;
  }
  return sum / count;
}
}  // namespace

TEST(SecondOrderInversion, TheSubharmonicCutKeepsThePaddleAtItsRestPositionWhileTheWavesPass) {
  // Schaffer's difference-frequency displacement goes as 1 / (f_n - f_m): over a 120 s record the nearest pairs
  // move the paddle back for as long as the waves last (in a closed tank, water taken out of it). Cut below
  // 0.06 Hz (about a 16 s tank's first seiche), the paddle oscillates about its rest position, and the record
  // is still made within 2% away from the lowest frequencies.
  const double d = 0.5;
  const UniformRecord rec = second_order_record(6000, 0.02, d);
  InversionSpec spec = second_order_spec(d);
  const InvertedMotion uncut = invert_record(rec, spec);
  spec.subharmonic_cut = 0.06;
  const InvertedMotion cut = invert_record(rec, spec);
  const double drift_uncut = mean_position(uncut, rec.dt), drift_cut = mean_position(cut, rec.dt);
  RecordProperty("mean_position_uncut", std::to_string(drift_uncut));
  RecordProperty("mean_position_cut", std::to_string(drift_cut));
  // 2.0 cm back in the Release build, 1.0 cm under the sanitizers, whose numbers differ (the round trip above
  // reads 0.0093 and 0.0090): the drift is the difference of large terms of nearly equal frequency.
  EXPECT_LT(drift_uncut, -0.005);
  EXPECT_LT(std::abs(drift_cut), 0.25 * std::abs(drift_uncut));
  EXPECT_LT(round_trip_error(cut, rec), 0.02);  // the prediction keeps the whole bound part: the record
}

TEST(LinearInversion, ABandPastWhatTheTankOrTheRecordCanCarryIsRefusedNamingTheFrequency) {
  const UniformRecord rec = record_at({{0.02, 1.5, 0.0}}, 0.5, 2.0, 0.02, 60.0);
  InversionSpec spec;
  spec.depth = 0.5;
  spec.distance = 2.0;
  spec.f_hi = 4.0;  // kd = 32 at 4.8 Hz (with the taper): past 4 pi
  InvertedMotion inv = invert_record(rec, spec);
  ASSERT_TRUE(has_errors(inv.issues));
  EXPECT_EQ(inv.issues.back().key, "paddle.wave.f_max");
  EXPECT_NE(inv.issues.back().allowed.find("4.8 Hz"), std::string::npos) << inv.issues.back().allowed;
  EXPECT_TRUE(inv.motion.X.empty());
  // Sampled at 0.2 s, the record's Nyquist is 2.5 Hz: a band to 2.4 Hz (2.88 with the taper) is past it.
  UniformRecord coarse;
  coarse.dt = 0.2;
  for (std::size_t j = 0; j < rec.eta.size(); j += 10) coarse.eta.push_back(rec.eta[j]);
  spec.f_hi = 2.4;
  inv = invert_record(coarse, spec);
  ASSERT_TRUE(has_errors(inv.issues));
  EXPECT_NE(inv.issues.back().allowed.find("Nyquist frequency 2.5 Hz"), std::string::npos) << inv.issues.back().allowed;
}
