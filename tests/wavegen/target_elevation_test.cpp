#include <wavegen/target_elevation.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>
#include <wavegen/ramp.hpp>
#include <wavegen/spectrum.hpp>

using namespace sphflume::wavegen;

TEST(TargetElevation, RegularWaveIsAiry) {
  WaveInput in;
  in.wave = RegularWave{0.1, 2.0, 1, 0.3};
  in.depth = 0.7;
  const double w = pi, k = wavenumber(w, 0.7);
  for (double x : {0.0, 1.3, 7.0})
    for (double t : {0.0, 0.4, 11.1}) EXPECT_NEAR(target_eta(in, x, t), 0.05 * std::cos(w * t - k * x + 0.3), 1e-15);
}

TEST(TargetElevation, RampTravelsAtGroupSpeed) {
  WaveInput in;
  in.wave = RegularWave{0.1, 2.0, 1, 0.0};
  in.depth = 0.7;
  in.ramp_duration = 6.0;
  const double cg = group_speed(2.0, 0.7), w = pi, k = wavenumber(w, 0.7);
  EXPECT_EQ(target_eta(in, 10.0, 0.99 * 10.0 / cg), 0.0);  // front not arrived
  const double t = 10.0 / cg + 2.0;
  EXPECT_NEAR(target_eta(in, 10.0, t), ramp_factor(2.0, 6.0) * 0.05 * std::cos(w * t - k * 10.0), 1e-15);
  EXPECT_NEAR(target_eta(in, 0.0, 1.0), ramp_factor(1.0, 6.0) * 0.05 * std::cos(w * 1.0), 1e-15);
}

TEST(TargetElevation, IrregularIsSumOfComponents) {
  WaveInput in;
  PiersonMoskowitzWave p;
  p.Hs = 0.1;
  p.Tp = 2.0;
  p.band.n_components = 50;
  in.wave = p;
  in.depth = 0.7;
  const auto c = wave_components(in);
  const TargetElevation eta(in);
  const double x = 2.0, t = 5.0;
  double sum = 0;
  for (const auto& w : c) sum += w.amplitude * std::cos(w.omega * t - w.k * x + w.phase);
  EXPECT_NEAR(eta(x, t), sum, 1e-14);
  EXPECT_NEAR(target_eta(in, x, t), sum, 1e-14);
}
