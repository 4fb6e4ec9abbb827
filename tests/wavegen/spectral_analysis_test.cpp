#include <wavegen/spectral_analysis.hpp>

#include <cmath>
#include <complex>
#include <random>

#include <gtest/gtest.h>

#include <wavegen/spectrum.hpp>

using namespace sphflume::wavegen;

namespace {
std::vector<double> noisy(int n) {
  std::mt19937_64 g(3);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) x[i] = 0.3 + std::sin(0.05 * i) + static_cast<double>(g() % 1000) / 1000.0;
  return x;
}
}  // namespace

TEST(SpectralAnalysis, ParsevalHoldsForThePeriodogram) {
  for (int n : {1000, 1001}) {
    const auto x = noisy(n);
    const double dt = 0.02;
    const auto s = periodogram(x, dt);
    double ms = 0;
    for (double v : x) ms += v * v;
    ms /= n;
    double sum = 0;
    for (double v : s.S) sum += v * s.df;
    EXPECT_NEAR(sum / ms, 1.0, 1e-10) << n;
    EXPECT_NEAR(s.df, 1.0 / (n * dt), 1e-15);
  }
}

TEST(SpectralAnalysis, PureSineOnABinGivesAmplitudeAndFrequency) {
  const int n = 4096;
  const double dt = 0.05, a = 0.37, f0 = 100.0 / (n * dt);
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = a * std::sin(2 * pi * f0 * i * dt + 0.4);
  const auto st = spectral_stats(periodogram(x, dt));
  EXPECT_NEAR(std::sqrt(2 * st.m0), a, 1e-12);
  EXPECT_NEAR(1.0 / st.Tp, f0, 1e-12);
  EXPECT_NEAR(st.Tm01, 1 / f0, 1e-9);
  EXPECT_NEAR(st.Tm02, 1 / f0, 1e-9);
  EXPECT_NEAR(st.Tm_10, 1 / f0, 1e-9);
}

TEST(SpectralAnalysis, PureSineOffBinWithWelch) {
  const int n = 60000;
  const double dt = 0.02, a = 0.2, f0 = 0.7331;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = a * std::cos(2 * pi * f0 * i * dt);
  const auto s = welch(x, dt, 4096, 0.5);
  EXPECT_EQ(s.segments, 28);
  const auto st = spectral_stats(s);
  EXPECT_NEAR(std::sqrt(2 * st.m0) / a, 1.0, 2e-3);
  EXPECT_NEAR(1.0 / st.Tp, f0, 0.1 * s.df);  // parabolic interpolation: a tenth of a bin
}

TEST(SpectralAnalysis, MomentsOfTwoSines) {
  const int n = 2000;
  const double dt = 0.1, df = 1.0 / (n * dt), f1 = 40 * df, f2 = 90 * df, a1 = 1.0, a2 = 0.5;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = a1 * std::cos(2 * pi * f1 * i * dt) + a2 * std::sin(2 * pi * f2 * i * dt);
  const auto st = spectral_stats(periodogram(x, dt));
  const double v1 = a1 * a1 / 2, v2 = a2 * a2 / 2;
  EXPECT_NEAR(st.m0, v1 + v2, 1e-12);
  EXPECT_NEAR(st.m1, v1 * f1 + v2 * f2, 1e-12);
  EXPECT_NEAR(st.m2, v1 * f1 * f1 + v2 * f2 * f2, 1e-12);
  EXPECT_NEAR(st.m_1, v1 / f1 + v2 / f2, 1e-10);
  EXPECT_NEAR(st.Hm0, 4 * std::sqrt(v1 + v2), 1e-12);
  EXPECT_NEAR(st.Tp, 1 / f1, 1e-9);
}

TEST(SpectralAnalysis, ThirtyMinuteJonswapRecoversHm0AndTp) {
  WaveInput in;
  JonswapWave j;
  j.Hs = 0.1;
  j.Tp = 2.0;
  j.band.n_components = 500;
  j.band.f_min = 0.25;
  j.band.f_max = 2.0;
  j.band.seed = 11;
  in.wave = j;
  in.depth = 1.0;
  const auto comps = wave_components(in);
  const double dt = 0.05;
  const int n = static_cast<int>(1800.0 / dt);
  std::vector<double> eta(n, 0.0);
  for (const auto& c : comps) {
    // rotate a phasor instead of calling cos n times
    const std::complex<double> step = std::polar(1.0, c.omega * dt);
    std::complex<double> z = std::polar(c.amplitude, c.phase);
    for (int i = 0; i < n; ++i, z *= step) eta[i] += z.real();
  }
  const auto st = spectral_stats(welch(eta, dt, 2560, 0.5));  // 128 s segments, 27 of them
  EXPECT_NEAR(st.Hm0 / j.Hs, 1.0, 0.02) << st.Hm0;
  EXPECT_NEAR(st.Tp / j.Tp, 1.0, 0.03) << st.Tp;
  RecordProperty("Hm0", std::to_string(st.Hm0));
  RecordProperty("Tp", std::to_string(st.Tp));
}

TEST(SpectralAnalysis, BadArgumentsThrow) {
  EXPECT_THROW(welch(std::vector<double>(10, 0.0), 0.1, 20), std::invalid_argument);
  EXPECT_THROW(welch(std::vector<double>(100, 0.0), 0.1, 20, 1.0), std::invalid_argument);
  EXPECT_THROW(periodogram(std::vector<double>(1, 0.0), 0.1), std::invalid_argument);
}
