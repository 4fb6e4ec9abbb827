#include <wavegen/record_statistics.hpp>

#include <cmath>

#include <gtest/gtest.h>

using namespace sphflume::wavegen;

TEST(ZeroCrossing, PureSineGivesTwoAmplitudeAndPeriod) {
  const double a = 0.3, T = 2.5, dt = T / 1000;
  std::vector<double> x;
  for (int i = 0; i < 20 * 1000 + 137; ++i) x.push_back(0.05 + a * std::sin(2 * 3.14159265358979323846 * i * dt / T + 0.2));
  for (Crossing c : {Crossing::down, Crossing::up}) {
    const auto z = zero_crossing(x, dt, c);
    EXPECT_EQ(z.n_waves, 19);
    EXPECT_NEAR(z.H13, 2 * a, 1e-5);
    EXPECT_NEAR(z.Hmax, 2 * a, 1e-5);
    EXPECT_NEAR(z.Hmean, 2 * a, 1e-5);
    EXPECT_NEAR(z.Tz, T, 1e-7);
  }
}

TEST(ZeroCrossing, HighestThirdOfKnownWaves) {
  // six waves of heights 1..6 (sine periods of unit length): H1/3 = (6+5)/2, Hmax = 6, Hmean = 3.5
  std::vector<double> x;
  const double dt = 1e-3;
  for (int h = 1; h <= 6; ++h)
    for (int i = 0; i < 1000; ++i) x.push_back(0.5 * h * std::sin(2 * 3.14159265358979323846 * (i + 0.5) * dt));
  x.push_back(0.01);
  const auto z = zero_crossing(x, dt, Crossing::up);
  // up-crossings at the start of each sine: 6 crossings -> 5 complete waves (first sample starts above zero)
  ASSERT_GE(z.n_waves, 5);
  EXPECT_NEAR(z.Hmax, 6.0, 1e-4);
}

TEST(Moments, HandComputedSample) {
  // {1,2,3,4,10}: mean 4, m2 = 10, m3 = 36, m4 = 278.8
  const auto m = moments({1, 2, 3, 4, 10});
  EXPECT_DOUBLE_EQ(m.mean, 4.0);
  EXPECT_NEAR(m.std, std::sqrt(10.0), 1e-15);
  EXPECT_NEAR(m.skewness, 36.0 / std::pow(10.0, 1.5), 1e-15);
  EXPECT_NEAR(m.kurtosis, 2.788, 1e-14);
}

TEST(Moments, UniformAndSineDistributions) {
  std::vector<double> u, s;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    u.push_back((i + 0.5) / n);  // uniform on (0,1): std 1/sqrt 12, skew 0, kurtosis 9/5
    s.push_back(2.0 * std::sin(2 * 3.14159265358979323846 * i / n));  // sine: std a/sqrt 2, kurtosis 3/2
  }
  const auto mu = moments(u), ms = moments(s);
  EXPECT_NEAR(mu.mean, 0.5, 1e-12);
  EXPECT_NEAR(mu.std, 1 / std::sqrt(12.0), 1e-9);
  EXPECT_NEAR(mu.skewness, 0.0, 1e-9);
  EXPECT_NEAR(mu.kurtosis, 1.8, 1e-8);
  EXPECT_NEAR(ms.std, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(ms.skewness, 0.0, 1e-9);
  EXPECT_NEAR(ms.kurtosis, 1.5, 1e-12);
}

TEST(PeriodHeight, IgnoresTroughWigglesThatFoolTheZeroCrossingHeight) {
  // A peaked wave (a 0.035 m crest over a long, flat trough) with a ripple that crosses the mean level in
  // the trough: zero crossings see extra small waves.
  const double T = 2.0, dt = 0.01, pi = 3.14159265358979323846;
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) {
    const double ph = 2 * pi * i * dt / T;
    x.push_back(0.035 * std::pow(std::cos(ph / 2), 40) + 0.006 * std::sin(4 * ph));
  }
  const auto p = period_height(x, dt, T);
  EXPECT_EQ(p.periods, 5);
  double lo = 1e9, hi = -1e9;
  for (double v : x) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_NEAR(p.H, hi - lo, 1e-4);  // every period holds the same wave
  const auto z = zero_crossing(x, dt);
  EXPECT_GT(z.n_waves, 10);         // the ripple adds crossings ...
  EXPECT_LT(z.Hmean, 0.5 * p.H);    // ... and the small waves pull the mean zero-crossing height down
}

TEST(PeriodHeight, ShortRecordGivesNoPeriodAndBadInputThrows) {
  EXPECT_EQ(period_height({0.0, 1.0, 0.0}, 0.1, 2.0).periods, 0);
  EXPECT_THROW(period_height({0.0, 1.0}, 0.0, 2.0), std::invalid_argument);
  EXPECT_THROW(period_height({0.0, 1.0}, 0.1, -1.0), std::invalid_argument);
}
