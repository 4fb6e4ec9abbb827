#include <wavegen/wavemaker.hpp>

#include <cmath>

#include <gtest/gtest.h>

using namespace sphflume::wavegen;

namespace {
WaveInput regular(double ramp, bool drift, int order = 1) {
  WaveInput in;
  in.wave = RegularWave{0.08, 2.0, order, 0.7};
  in.depth = 0.6;
  in.ramp_duration = ramp;
  in.drift_removal = drift;
  return in;
}
double mean_after(const WavemakerCommand& c, double t0, double periods, double T) {
  const int n = 4000;
  double s = 0;
  for (int i = 0; i < n; ++i) s += c.displacement(t0 + (i + 0.5) * periods * T / n);
  return s / n;
}
}  // namespace

TEST(Wavemaker, StartsAtRest) {
  const WavemakerCommand c(regular(6.0, true));
  EXPECT_EQ(c.displacement(0.0), 0.0);
  EXPECT_EQ(c.velocity(0.0), 0.0);
  EXPECT_EQ(c.acceleration(0.0), 0.0);
  EXPECT_NEAR(c.velocity(1e-4), 0.0, 1e-9);
}

TEST(Wavemaker, DisplacementIsIntegralOfVelocity) {
  for (bool drift : {false, true}) {
    const WavemakerCommand c(regular(6.0, drift, 2));
    const double h = 1e-5;
    for (double t : {0.5, 3.0, 5.999, 6.5, 11.0}) {
      EXPECT_NEAR((c.displacement(t + h) - c.displacement(t - h)) / (2 * h), c.velocity(t), 1e-8) << t;
      EXPECT_NEAR((c.velocity(t + h) - c.velocity(t - h)) / (2 * h), c.acceleration(t), 1e-7) << t;
    }
  }
}

TEST(Wavemaker, DriftRemovalCentresThePaddle) {
  const double T = 2.0;
  const WavemakerCommand on(regular(5.0, true)), off(regular(5.0, false));
  ASSERT_GT(std::abs(on.drift_offset()), 1e-4);  // the ramp does leave an offset here
  EXPECT_NEAR(mean_after(on, 20.0, 10, T), 0.0, 1e-12);
  EXPECT_NEAR(mean_after(off, 20.0, 10, T), -off.drift_offset(), 1e-12);
  // after the ramp the command is the raw motion
  EXPECT_NEAR(on.displacement(13.1), on.raw(13.1).X, 1e-14);
  EXPECT_NEAR(on.velocity(13.1), on.raw(13.1).U, 1e-14);
}

TEST(Wavemaker, IrregularSecondOrderBuilds) {
  WaveInput in;
  JonswapWave j;
  j.Hs = 0.05;
  j.Tp = 2.0;
  j.band.n_components = 30;
  j.band.order = 2;
  in.wave = j;
  in.depth = 0.5;
  in.ramp_duration = 4.0;
  const WavemakerCommand c(in);
  EXPECT_NEAR(c.highest_frequency(), 2 * (1.5 - 1.25 / 60), 1e-12);  // 2 x centre of the top bin of [fp/2, 3 fp]
  EXPECT_EQ(c.displacement(0.0), 0.0);
  const double h = 1e-5, t = 2.5;
  EXPECT_NEAR((c.displacement(t + h) - c.displacement(t - h)) / (2 * h), c.velocity(t), 1e-8);
}

TEST(Wavemaker, CharacteristicHeightAndPeriodAreTheWavesOwn) {
  const WaveInput r = regular(4.0, true);
  EXPECT_DOUBLE_EQ(characteristic_height(r), 0.08);
  EXPECT_DOUBLE_EQ(characteristic_period(r), 2.0);
  WaveInput j = r;
  JonswapWave jw;
  jw.Hs = 0.05;
  jw.Tp = 1.6;
  j.wave = jw;
  EXPECT_DOUBLE_EQ(characteristic_height(j), 0.05);
  EXPECT_DOUBLE_EQ(characteristic_period(j), 1.6);
  WaveInput pm = r;
  pm.wave = PiersonMoskowitzWave{0.04, 1.4, {}};
  EXPECT_DOUBLE_EQ(characteristic_height(pm), 0.04);
}
