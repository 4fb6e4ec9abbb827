#include "sphflume/kern/eos.hpp"

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(TaitEos, HandComputedValues) {
  const TaitEos e{1000.0, 20.0, 7.0};
  EXPECT_DOUBLE_EQ(tait_B(e), 400.0 * 1000.0 / 7.0);
  EXPECT_DOUBLE_EQ(tait_pressure(e, 1000.0), 0.0);
  // (1.01)^7 - 1 = 0.0721353521...
  EXPECT_NEAR(tait_pressure(e, 1010.0), 400000.0 / 7.0 * 0.07213535210701, 1e-6);
  EXPECT_LT(tait_pressure(e, 990.0), 0.0);
}

TEST(TaitEos, SoundSpeedIsSqrtDpDrho) {
  const TaitEos e{1000.0, 30.0, 7.0};
  EXPECT_DOUBLE_EQ(tait_sound_speed(e, 1000.0), 30.0);
  const double rho = 1013.0, d = 1e-4;
  const double dpdrho = (tait_pressure(e, rho + d) - tait_pressure(e, rho - d)) / (2 * d);
  EXPECT_NEAR(tait_sound_speed(e, rho), std::sqrt(dpdrho), 1e-6);
}

TEST(TaitEos, GeneralGammaAgreesWithPow) {
  const TaitEos e{1000.0, 15.0, 3.0};
  EXPECT_NEAR(tait_pressure(e, 1020.0), tait_B(e) * (std::pow(1.02, 3.0) - 1.0), 1e-9);
  EXPECT_NEAR(tait_sound_speed(e, 1020.0), 15.0 * 1.02, 1e-12);
}

TEST(TaitEos, DensityInvertsPressure) {
  const TaitEos e{1000.0, 22.0, 7.0};
  for (double p : {0.0, 100.0, 4905.0, 20000.0}) EXPECT_NEAR(tait_pressure(e, tait_density(e, p)), p, 1e-8);
}

}  // namespace
}  // namespace sphflume
