#include <wavegen/ramp.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>

using namespace sphflume::wavegen;

TEST(Ramp, QuinticValuesAndDerivatives) {
  const double T = 4.0;
  EXPECT_EQ(ramp_factor(0.0, T), 0.0);
  EXPECT_EQ(ramp_factor(-1.0, T), 0.0);
  EXPECT_EQ(ramp_factor(T, T), 1.0);
  EXPECT_DOUBLE_EQ(ramp_factor(2.0, T), 0.5);
  EXPECT_EQ(ramp_factor(1.0, 0.0), 1.0);  // no ramp
  const double t = 1.3, h = 1e-6;
  EXPECT_NEAR((ramp_factor(t + h, T) - ramp_factor(t - h, T)) / (2 * h), ramp_rate(t, T), 1e-9);
  EXPECT_NEAR((ramp_rate(t + h, T) - ramp_rate(t - h, T)) / (2 * h), ramp_curvature(t, T), 1e-8);
  EXPECT_NEAR(ramp_rate(1e-9, T), 0.0, 1e-15);
  EXPECT_NEAR(ramp_curvature(1e-9, T), 0.0, 1e-8);
}

TEST(Ramp, OffsetIntegralMatchesClosedForm) {
  // X = 1: integral of r' over (0, t) is r(t)
  EXPECT_NEAR(ramp_offset_integral([](double) { return 1.0; }, 1.7, 3.0, 1.0), ramp_factor(1.7, 3.0), 1e-14);
  // X = sin(w t): compare with a fine midpoint rule
  const double w = 2 * pi * 0.7, T = 5.0;
  auto X = [&](double t) { return std::sin(w * t); };
  const int n = 200000;
  double ref = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * T / n;
    ref += ramp_rate(t, T) * X(t) * T / n;
  }
  EXPECT_NEAR(ramp_offset_integral(X, T, T, 0.7), ref, 1e-10);
  EXPECT_GT(std::abs(ref), 1e-4);  // the drift is real
}
