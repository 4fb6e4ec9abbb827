#include "sphflume/kern/damping.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(SpongeLayer, QuadraticRampFromZeroToStrength) {
  const DampingZone d{10.0, 14.0, 8.0};
  EXPECT_EQ(sponge_sigma(d, 9.0), 0.0);
  EXPECT_EQ(sponge_sigma(d, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(sponge_sigma(d, 12.0), 8.0 * 0.25);
  EXPECT_DOUBLE_EQ(sponge_sigma(d, 14.0), 8.0);
  EXPECT_DOUBLE_EQ(sponge_sigma(d, 15.0), 8.0);
  EXPECT_DOUBLE_EQ(sponge_factor(d, 13.0, 1e-3), std::exp(-8.0 * 0.5625 * 1e-3));
  EXPECT_EQ(sponge_factor(d, 5.0, 1e-3), 1.0);
}

TEST(SpongeLayer, RepeatedStepsDecayLikeTheExponential) {
  const DampingZone d{0.0, 1.0, 5.0};
  double u = 1.0;
  for (int k = 0; k < 1000; ++k) u *= sponge_factor(d, 1.0, 1e-3);
  EXPECT_NEAR(u, std::exp(-5.0), 1e-12);
}

}  // namespace
}  // namespace sphflume
