#include <wavegen/bound_waves.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>
#include <wavegen/harmonic_analysis.hpp>

using namespace sphflume::wavegen;

TEST(SharmaDean, OnePairWithItselfIsStokesSecondOrder) {
  for (double kd : {0.5, 1.0, 2.0, 6.0}) {
    const double d = 0.5, k = kd / d;
    const BoundKernels K = sharma_dean_kernels(k, k, d);
    EXPECT_NEAR(K.sum, stokes_second_harmonic_amplitude(1.0, k, d), 1e-9 * K.sum) << kd;
    EXPECT_NEAR(K.difference, -k / (2.0 * std::sinh(2.0 * kd)), 1e-12) << kd;
  }
}

TEST(SharmaDean, DeepWaterSumKernelIsHalfTheSumOfWavenumbersAndTheKernelsAreSymmetric) {
  // Deep water: K+ = (k_m + k_n) / 4 (Longuet-Higgins 1963); K- -> -|k_m - k_n| / 4.
  const double d = 50.0, km = 3.0, kn = 5.0;
  const BoundKernels K = sharma_dean_kernels(km, kn, d);
  EXPECT_NEAR(K.sum, (km + kn) / 4.0, 1e-9);
  EXPECT_NEAR(K.difference, -std::abs(km - kn) / 4.0, 1e-9);
  const BoundKernels L = sharma_dean_kernels(kn, km, d);
  EXPECT_NEAR(L.sum, K.sum, 1e-12);
  EXPECT_NEAR(L.difference, K.difference, 1e-12);
}

TEST(BoundElevation, ARegularWaveGetsItsStokesHarmonicAndSetDown) {
  // One component on the FFT grid: eta2 = a^2 (K+ cos 2 psi + K-), at x = 1.3 m.
  const int n = 2000;
  const double dt = 0.01, T = 1.0;  // 20 s: 20 whole periods
  WaveComponent c;
  c.f = 1.0 / T;
  c.omega = 2.0 * pi * c.f;
  c.k = wavenumber(c.omega, 0.5);
  c.amplitude = 0.03;
  c.phase = 0.4;
  const auto eta2 = bound_elevation({c}, 0.5, 1.3, n, dt);
  const BoundKernels K = sharma_dean_kernels(c.k, c.k, 0.5);
  for (int j : {0, 17, 333, 1999}) {
    const double psi = c.omega * j * dt - c.k * 1.3 + 0.4;
    EXPECT_NEAR(eta2[j], 0.03 * 0.03 * (K.sum * std::cos(2 * psi) + K.difference), 1e-12) << j;
  }
}

TEST(BoundElevation, ABichromaticPairHasItsSumAndDifferenceTerms) {
  const int n = 4000;
  const double dt = 0.01;  // 40 s: df = 0.025 Hz
  WaveComponent a, b;
  a.f = 0.6, b.f = 0.75;
  for (WaveComponent* c : {&a, &b}) c->omega = 2 * pi * c->f, c->k = wavenumber(c->omega, 0.4);
  a.amplitude = 0.02, a.phase = 0.1, b.amplitude = 0.015, b.phase = -0.7;
  const auto eta2 = bound_elevation({a, b}, 0.4, 0.0, n, dt);
  const BoundKernels Kab = sharma_dean_kernels(a.k, b.k, 0.4), Kaa = sharma_dean_kernels(a.k, a.k, 0.4),
                     Kbb = sharma_dean_kernels(b.k, b.k, 0.4);
  for (int j : {5, 1234, 3999}) {
    const double t = j * dt, pa = a.omega * t + a.phase, pb = b.omega * t + b.phase;
    const double expected = a.amplitude * a.amplitude * (Kaa.sum * std::cos(2 * pa) + Kaa.difference) +
                            b.amplitude * b.amplitude * (Kbb.sum * std::cos(2 * pb) + Kbb.difference) +
                            2 * a.amplitude * b.amplitude * (Kab.sum * std::cos(pa + pb) + Kab.difference * std::cos(pa - pb));
    EXPECT_NEAR(eta2[j], expected, 1e-12) << j;
  }
}

TEST(SynthesiseRecord, ARegularWaveToSecondOrderHasItsStokesHarmonicAtTheGauge) {
  // H = 0.06 m, T = 1.25 s (32 whole periods in 40 s) in 0.4 m of water, at x = 2 m: the first harmonic is the
  // input's, the second Stokes's, the mean the set-down.
  WaveInput in;
  in.wave = RegularWave{0.06, 1.25, 1, 0.0};
  in.depth = 0.4;
  const int n = 4000;
  const double dt = 0.01, w = 2.0 * pi / 1.25, k = wavenumber(w, 0.4);
  const auto eta1 = synthesise_record(in, 2.0, n, dt, 1), eta2 = synthesise_record(in, 2.0, n, dt, 2);
  std::vector<double> t(n);
  for (int j = 0; j < n; ++j) t[j] = j * dt;
  const HarmonicFit f1 = fit_harmonics(t, eta1, w, 2), f2 = fit_harmonics(t, eta2, w, 2);
  EXPECT_NEAR(std::abs(f1.amplitude[0]), 0.03, 1e-9);
  EXPECT_NEAR(std::abs(f1.amplitude[1]), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(f2.amplitude[0]), 0.03, 1e-9);
  EXPECT_NEAR(std::abs(f2.amplitude[1]), stokes_second_harmonic_amplitude(0.03, k, 0.4), 1e-9);
  EXPECT_NEAR(f2.mean, -0.03 * 0.03 * k / (2.0 * std::sinh(2.0 * k * 0.4)), 1e-9);
}
