#include "wavegen/periodic_record.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wavegen/fourier.hpp"

namespace sphflume::wavegen {
namespace {

constexpr double pi = std::numbers::pi;

// A regular wave with a crest sharper than its trough: three harmonics of 1 / T.
double three_harmonics(double t, double period) {
  const double w = 2.0 * pi / period;
  return 0.001 + 0.02 * std::cos(w * t + 0.4) + 0.004 * std::cos(2.0 * w * t - 0.7) + 0.001 * std::cos(3.0 * w * t + 2.0);
}

// Points at uneven times over 2.1 periods, as digitised from a figure.
void digitised(double period, int points, std::vector<double>& t, std::vector<double>& eta) {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  for (int i = 0; i < points; ++i) {
    t.push_back(0.03 + (i + jitter(gen)) * 2.1 * period / points);
    eta.push_back(three_harmonics(t.back(), period));
  }
}

TEST(PeriodicRecord, RepeatsAWaveDigitisedOverTwoPeriodsOnAUniformGridOfWholePeriods) {
  const double period = 2.02;
  std::vector<double> t, eta;
  digitised(period, 40, t, eta);
  const PeriodicRecord p = periodic_record(t, eta, period, 4, 20, 64);
  EXPECT_NEAR(p.span_in_periods, 2.1, 0.05);
  EXPECT_LT(p.fit.residual_rms, 1e-12);
  ASSERT_EQ(p.record.eta.size(), 20u * 64u);
  EXPECT_DOUBLE_EQ(p.record.t0, t.front());
  EXPECT_DOUBLE_EQ(p.record.dt, period / 64);
  // The wave itself at times far past the samples (the 19th period).
  for (std::size_t j = 1200; j < 1280; j += 7)
    EXPECT_NEAR(p.record.eta[j], three_harmonics(p.record.t0 + j * p.record.dt, period), 1e-12);
  // Whole periods: the FFT holds the wave at the bins of its harmonics (k = 20, 40, 60) and nothing between.
  const auto c = real_fft(p.record.eta);
  const double n = static_cast<double>(p.record.eta.size());
  EXPECT_NEAR(2.0 * std::abs(c[20]) / n, 0.02, 1e-12);
  EXPECT_NEAR(2.0 * std::abs(c[40]) / n, 0.004, 1e-12);
  EXPECT_NEAR(2.0 * std::abs(c[60]) / n, 0.001, 1e-12);
  for (int k : {1, 7, 19, 21, 33, 59, 61, 100}) EXPECT_LT(std::abs(c[static_cast<std::size_t>(k)]) / n, 1e-13) << k;
}

TEST(PeriodicRecord, ReportsWhatTheHarmonicsLeaveOfNoisyPoints) {
  const double period = 1.01;
  std::vector<double> t, eta;
  digitised(period, 55, t, eta);
  std::mt19937_64 gen(9);
  std::normal_distribution<double> noise(0.0, 0.0005);
  for (double& e : eta) e += noise(gen);
  const PeriodicRecord p = periodic_record(t, eta, period, 4, 10, 50);
  EXPECT_GT(p.fit.residual_rms, 0.0002);  // the noise is left out, not fitted
  EXPECT_LT(p.fit.residual_rms, 0.0006);
  EXPECT_NEAR(p.sample_std, std::sqrt((0.02 * 0.02 + 0.004 * 0.004 + 0.001 * 0.001) / 2.0), 0.002);
  EXPECT_NEAR(std::abs(p.fit.amplitude[0]), 0.02, 0.0005);
}

// A figure's time axis 1.3% short: the points repeat every 0.997 s of a 1.01 s wave.
TEST(PeriodicRecord, UndoesAFiguresTimeAxisScaleByTheSamplesOwnPeriod) {
  const double period = 1.01, squeeze = 0.987;
  std::vector<double> t, eta;
  digitised(period, 55, t, eta);
  const double t0 = t.front();
  for (double& ti : t) ti = t0 + (ti - t0) * squeeze;
  EXPECT_NEAR(best_repeat_period(t, eta, period, 4, 0.03), period * squeeze, 1e-6);
  const PeriodicRecord as_given = periodic_record(t, eta, period, 4, 10, 64);
  const PeriodicRecord stretched = periodic_record(t, eta, period, 4, 10, 64, 0.03);
  EXPECT_NEAR(stretched.samples_period, period * squeeze, 1e-6);
  EXPECT_LT(stretched.fit.residual_rms, 1e-8);
  EXPECT_GT(as_given.fit.residual_rms, 0.03 * as_given.sample_std);  // the smeared fit
  EXPECT_NEAR(std::abs(stretched.fit.amplitude[0]), 0.02, 1e-8);
  EXPECT_NEAR(std::abs(stretched.fit.amplitude[1]), 0.004, 1e-8);
}

TEST(PeriodicRecord, RefusesSamplesSpanningUnderOnePeriod) {
  std::vector<double> t, eta;
  digitised(2.02, 40, t, eta);  // 4.2 s
  EXPECT_THROW(periodic_record(t, eta, 4.5, 4, 10, 64), std::invalid_argument);
  EXPECT_THROW(periodic_record(t, eta, 0.0, 4, 10, 64), std::invalid_argument);
  EXPECT_THROW(periodic_record(t, eta, 2.02, 30, 10, 64), std::invalid_argument);  // 61 unknowns, 40 samples
}

}  // namespace
}  // namespace sphflume::wavegen
