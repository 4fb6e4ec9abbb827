// The breaking model's formulas (Kennedy et al. 2000): the threshold from onset to continuation over T*,
// the share B, the eddy viscosity, the rate of rise from a flux gradient, and the depth-integrated term.
#include "sphflume/kern/breaking_viscosity.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

constexpr double kG = 9.81;

TEST(BreakingFormulas, TheThresholdFallsFromTheOnsetsToTheContinuationsOverTStar) {
  const BreakingConstants c;
  const double h = 0.2, celerity = std::sqrt(kG * h), t_star = 5.0 * std::sqrt(h / kG);
  EXPECT_NEAR(kennedy_2000_threshold(c, kG, h, 0.0), 0.65 * celerity, 1e-12);
  EXPECT_NEAR(kennedy_2000_threshold(c, kG, h, 0.5 * t_star), 0.40 * celerity, 1e-12);
  EXPECT_NEAR(kennedy_2000_threshold(c, kG, h, t_star), 0.15 * celerity, 1e-12);
  EXPECT_NEAR(kennedy_2000_threshold(c, kG, h, 10.0 * t_star), 0.15 * celerity, 1e-12);
  // deeper water, a faster celerity: a higher threshold
  EXPECT_GT(kennedy_2000_threshold(c, kG, 2.0 * h, 0.0), kennedy_2000_threshold(c, kG, h, 0.0));
}

TEST(BreakingFormulas, TheShareRisesFromNoneAtTheThresholdToAllAtTwiceIt) {
  EXPECT_EQ(kennedy_2000_breaking_share(0.3, 0.5), 0.0);
  EXPECT_EQ(kennedy_2000_breaking_share(0.5, 0.5), 0.0);
  EXPECT_NEAR(kennedy_2000_breaking_share(0.75, 0.5), 0.5, 1e-12);
  EXPECT_EQ(kennedy_2000_breaking_share(1.0, 0.5), 1.0);
  EXPECT_EQ(kennedy_2000_breaking_share(3.0, 0.5), 1.0);
}

TEST(BreakingFormulas, TheEddyViscosityIsTheShareOfTheMixingLengthSquaredTimesDepthAndRise) {
  const BreakingConstants c;
  // 1.2^2 * 0.1 m * 0.5 m/s
  EXPECT_NEAR(kennedy_2000_eddy_viscosity(c, 1.0, 0.1, 0.5), 0.072, 1e-12);
  EXPECT_NEAR(kennedy_2000_eddy_viscosity(c, 0.25, 0.1, 0.5), 0.018, 1e-12);
}

TEST(BreakingFormulas, TheRateOfRiseIsMinusTheFluxGradient) {
  // q = 0.3 - 0.8 x: converging flow, the surface rises at 0.8 m/s
  const auto q = [](double x) { return 0.3 - 0.8 * x; };
  EXPECT_NEAR(rate_of_rise(q(1.0), q(1.2), 0.2), 0.8, 1e-12);
  EXPECT_NEAR(rate_of_rise(0.2, 0.2, 0.1), 0.0, 1e-15);
}

TEST(BreakingFormulas, TheDepthIntegratedTermIsTheStresssGradientOverDepth) {
  // q = 0.2 + 0.5 x - 3 x^2 with a uniform nu: (1/d) nu q_xx = -6 nu / d, exact for a quadratic
  const auto q_x = [](double x) { return 0.5 - 6.0 * x; };
  const double w = 0.02, nu = 0.03, d = 0.12;
  EXPECT_NEAR(kennedy_2000_stress(nu, q_x(1.0)), -0.165, 1e-12);
  const double before = kennedy_2000_stress(nu, q_x(1.0 - w)), after = kennedy_2000_stress(nu, q_x(1.0 + w));
  EXPECT_NEAR(kennedy_2000_breaking_term(before, after, d, 2.0 * w), -6.0 * nu / d, 1e-9);
  // a linear flux carries no term: the eddy viscosity diffuses momentum, it does not brake a uniform convergence
  EXPECT_NEAR(kennedy_2000_breaking_term(kennedy_2000_stress(nu, -5.0), kennedy_2000_stress(nu, -5.0), d, w), 0.0,
              1e-12);
  // the term of a deeper column is smaller in proportion: the same momentum spread over more water
  EXPECT_NEAR(kennedy_2000_breaking_term(before, after, 2.0 * d, 2.0 * w), -3.0 * nu / d, 1e-9);
}

}  // namespace
}  // namespace sphflume
