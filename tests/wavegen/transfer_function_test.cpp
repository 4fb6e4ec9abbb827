#include <wavegen/transfer_function.hpp>

#include <cmath>

#include <gtest/gtest.h>

using namespace sphflume::wavegen;

TEST(PistonBiesel, ShallowLimitIsKd) {
  for (double kd : {1e-4, 1e-3, 1e-2}) EXPECT_NEAR(piston_height_to_stroke(kd) / kd, 1.0, 1e-4 * (1 + kd * 1e4));
  EXPECT_NEAR(piston_height_to_stroke(1e-4) / 1e-4, 1.0, 1e-8);
}

TEST(PistonBiesel, DeepLimitIsTwo) {
  EXPECT_NEAR(piston_height_to_stroke(20.0), 2.0, 1e-12);
  EXPECT_NEAR(piston_height_to_stroke(50.0), 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(piston_height_to_stroke(1000.0), 2.0);
}

TEST(PistonBiesel, HandValueAtKd1) {
  // 2 (cosh 2 - 1) / (sinh 2 + 2) = 0.98178931
  EXPECT_NEAR(piston_height_to_stroke(1.0), 2.0 * (std::cosh(2.0) - 1.0) / (std::sinh(2.0) + 2.0), 1e-15);
  EXPECT_NEAR(piston_height_to_stroke(1.0), 0.98178931, 1e-8);
}

TEST(FlapBiesel, LimitsAndHandValue) {
  EXPECT_NEAR(flap_height_to_stroke(1e-3) / 0.5e-3, 1.0, 1e-6);
  EXPECT_NEAR(flap_height_to_stroke(5e-3) / 2.5e-3, 1.0, 1e-4);
  // deep water: H/S -> 2 (1 - 1/kd), slowly
  EXPECT_NEAR(flap_height_to_stroke(30.0), 2.0 * (1.0 - 1.0 / 30.0), 1e-10);
  EXPECT_NEAR(flap_height_to_stroke(250.0), 2.0 * (1.0 - 1.0 / 250.0), 1e-12);
  // kd = 1: 4 sinh1 (sinh1 - cosh1 + 1) / (sinh2 + 2)
  const double v = 4.0 * std::sinh(1.0) * (std::sinh(1.0) - std::cosh(1.0) + 1.0) / (std::sinh(2.0) + 2.0);
  EXPECT_NEAR(flap_height_to_stroke(1.0), v, 1e-15);
  EXPECT_NEAR(v, 0.52808762, 1e-8);
  // series and exact branch agree at the switch
  const double a = 0.0099999999, b = 0.0100000001;
  EXPECT_NEAR((flap_height_to_stroke(a) / a) / (flap_height_to_stroke(b) / b), 1.0, 1e-9);
}

TEST(FlapBiesel, BelowPistonAtEveryDepth) {
  for (double kd = 0.01; kd < 10; kd *= 1.3) EXPECT_LT(flap_height_to_stroke(kd), piston_height_to_stroke(kd));
}
