#include <wavegen/record_comparison.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>

using namespace sphflume::wavegen;

namespace {
// 45 s: whole periods of both components (30 and 50), so the records have zero mean and their exact variance.
std::vector<double> bichromatic(double shift, double gain, double dt, int n) {
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i * dt - shift;
    x[i] = gain * (0.03 * std::cos(2.0 * pi * t / 1.5) + 0.01 * std::sin(2.0 * pi * t / 0.9 + 0.3));
  }
  return x;
}
}  // namespace

TEST(RecordComparison, ARecordAgreesWithItselfPerfectly) {
  const auto r = bichromatic(0.0, 1.0, 0.02, 2250);
  const RecordComparison c = compare_records(r, r, 0.02, 1.0);
  EXPECT_NEAR(c.correlation, 1.0, 1e-12);
  EXPECT_EQ(c.rms_error, 0.0);
  EXPECT_EQ(c.willmott_skill, 1.0);
  EXPECT_NEAR(c.lag, 0.0, 1e-12);
  EXPECT_NEAR(c.Hm0_model, 4.0 * std::sqrt((0.03 * 0.03 + 0.01 * 0.01) / 2.0), 1e-4);
  EXPECT_NEAR(c.Tp_reference, 1.5, 0.02);
}

TEST(RecordComparison, ADelayedRecordShowsItsLagBetweenSamples) {
  // 0.13 s late, sampled at 0.02 s: the parabola finds the lag to a fraction of a sample.
  const auto ref = bichromatic(0.0, 1.0, 0.02, 2250), late = bichromatic(0.13, 1.0, 0.02, 2250);
  const RecordComparison c = compare_records(late, ref, 0.02, 0.5);
  EXPECT_NEAR(c.lag, 0.13, 0.004);
  EXPECT_LT(c.correlation, 0.9);  // at zero lag the two differ by a phase of 31 degrees at the peak
}

TEST(RecordComparison, AScaledRecordHasFullCorrelationAndItsRelativeError) {
  const auto ref = bichromatic(0.0, 1.0, 0.02, 2250), low = bichromatic(0.0, 0.8, 0.02, 2250);
  const RecordComparison c = compare_records(low, ref, 0.02, 0.5);
  EXPECT_NEAR(c.correlation, 1.0, 1e-12);
  EXPECT_NEAR(c.relative_rms, 0.2, 1e-9);
  EXPECT_NEAR(c.Hm0_model / c.Hm0_reference, 0.8, 1e-9);
  EXPECT_LT(c.willmott_skill, 1.0);
  EXPECT_GT(c.willmott_skill, 0.9);
  EXPECT_THROW(compare_records(low, std::vector<double>(10), 0.02, 0.5), std::invalid_argument);
}
