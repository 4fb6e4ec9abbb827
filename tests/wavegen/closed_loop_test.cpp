#include <wavegen/closed_loop.hpp>

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>
#include <wavegen/harmonic_analysis.hpp>

using namespace sphflume::wavegen;

namespace {
// A tank that makes 0.8 of the target height, 20 degrees late, at every frequency: the correction must give
// the paddle 1/0.8 more stroke, 20 degrees earlier.
std::vector<double> series(double gain, double lag, double dt, int n) {
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    x[i] = gain * (0.02 * std::cos(2 * pi * 0.6 * t - lag) + 0.01 * std::cos(2 * pi * 0.9 * t + 1.0 - lag));
  }
  return x;
}

// A paddle moving as a sin(2 pi 0.6 t), n samples at dt.
MeasuredMotion sine_motion(double a, int n, double dt) {
  MeasuredMotion m;
  for (int i = 0; i < n; ++i) m.t.push_back(i * dt), m.X.push_back(a * std::sin(2 * pi * 0.6 * i * dt));
  return m;
}

// The correction over 0.4-1.2 Hz, the band the two series' components lie in.
LoopCorrection band_correction() {
  LoopCorrection spec;
  spec.f_lo = 0.4;
  spec.f_hi = 1.2;
  return spec;
}
}  // namespace

TEST(ClosedLoop, ATankThatMakesTooLittleTooLateGetsMoreStrokeEarlier) {
  const double dt = 0.02, lag = 20.0 * pi / 180.0;
  const int n = 3000;
  const MeasuredMotion motion = sine_motion(0.03, 4000, dt);
  const LoopCorrection spec = band_correction();
  CorrectionReport report;
  const MeasuredMotion next = corrected_motion(motion, series(0.8, lag, dt, n), series(1.0, 0.0, dt, n), dt, spec, &report);
  ASSERT_FALSE(report.f.empty());
  for (std::size_t b = 0; b < report.f.size(); ++b) {
    if (std::abs(report.f[b] - 0.6) > 0.03 && std::abs(report.f[b] - 0.9) > 0.03) continue;
    EXPECT_NEAR(report.gain[b], 1.25, 0.01) << report.f[b];
    EXPECT_NEAR(report.phase[b], lag, 0.01) << report.f[b];
  }
  std::vector<double> t(next.t.begin() + 500, next.t.end() - 500), x(next.X.begin() + 500, next.X.end() - 500);
  const auto a = fit_harmonics(t, x, 2 * pi * 0.6, 1).amplitude[0];
  // sin(w t) = Re(-i e^{i w t}); advanced by `lag`: Re(-i e^{i lag} e^{i w t}).
  EXPECT_NEAR(std::abs(a), 0.03 * 1.25, 0.0005);
  EXPECT_NEAR(std::remainder(std::arg(a) - (lag - pi / 2), 2 * pi), 0.0, 0.01);
  EXPECT_EQ(report.clipped, 0);
}

TEST(ClosedLoop, TheGainIsHeldWithinItsLimit) {
  const double dt = 0.02;
  const MeasuredMotion motion = sine_motion(0.01, 3000, dt);
  LoopCorrection spec = band_correction();
  spec.gain_limit = 1.5;
  CorrectionReport report;
  corrected_motion(motion, series(0.2, 0.0, dt, 3000), series(1.0, 0.0, dt, 3000), dt, spec, &report);
  EXPECT_GT(report.clipped, 0);
  for (double g : report.gain) EXPECT_LE(g, 1.5 + 1e-12);
}

// Half the correction: the gain's square root and half the phase, and a stroke between the old and the whole
// correction's.
TEST(ClosedLoop, AnUnderRelaxedCorrectionAppliesAFractionOfTheLogTransfer) {
  const double dt = 0.02, lag = 20.0 * pi / 180.0;
  const MeasuredMotion motion = sine_motion(0.03, 4000, dt);
  LoopCorrection spec = band_correction();
  spec.relaxation = 0.5;
  CorrectionReport report;
  const MeasuredMotion next =
      corrected_motion(motion, series(0.64, lag, dt, 3000), series(1.0, 0.0, dt, 3000), dt, spec, &report);
  for (std::size_t b = 0; b < report.f.size(); ++b) {
    if (std::abs(report.f[b] - 0.6) > 0.03) continue;
    EXPECT_NEAR(report.gain[b], 1.25, 0.01) << report.f[b];  // sqrt(1 / 0.64)
    EXPECT_NEAR(report.phase[b], 0.5 * lag, 0.01) << report.f[b];
  }
  std::vector<double> t(next.t.begin() + 500, next.t.end() - 500), x(next.X.begin() + 500, next.X.end() - 500);
  EXPECT_NEAR(std::abs(fit_harmonics(t, x, 2 * pi * 0.6, 1).amplitude[0]), 0.03 * 1.25, 0.0005);
  spec.relaxation = 0.0;
  EXPECT_THROW(corrected_motion(motion, series(0.64, lag, dt, 3000), series(1.0, 0.0, dt, 3000), dt, spec),
               std::invalid_argument);
}
