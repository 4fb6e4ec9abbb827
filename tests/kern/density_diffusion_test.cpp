#include "sphflume/kern/density_diffusion.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sphflume/kern/eos.hpp"
#include "sphflume/kern/kernels.hpp"

namespace sphflume {
namespace {

TEST(MolteniColagrossi, DiffusesTowardsTheDenserNeighbour) {
  const double h = 0.02, r = 0.015, F = CubicSpline::dWdr_over_r(r, h);
  const double r2_guarded = r * r / (r * r + 0.01 * h * h);
  // j denser than i: i's density rate rises
  EXPECT_GT(molteni_colagrossi_2009_pair(0.1 * h * 20.0, +2.0, F, r2_guarded, 1e-4), 0.0);
  EXPECT_LT(molteni_colagrossi_2009_pair(0.1 * h * 20.0, -2.0, F, r2_guarded, 1e-4), 0.0);
  // hand value: -delta h c0 * 2 drho F r^2/(r^2 + 0.01 h^2) V
  const double v = molteni_colagrossi_2009_pair(0.04, 1.5, F, r2_guarded, 4e-4);
  EXPECT_DOUBLE_EQ(v, -0.04 * 2.0 * 1.5 * F * (r * r) / (r * r + 0.01 * h * h) * 4e-4);  // to rounding
}

TEST(Fourtakas, HydrostaticDifferenceMatchesTaitInverse) {
  const TaitEos e{1000.0, 25.0, 7.0};
  const double g = 9.81, dz = 0.05;  // j is 5 cm below i: denser by the hydrostatic amount
  const double expected = tait_density(e, 1000.0 * g * dz) - 1000.0;
  const Fourtakas2019Hydrostatic f(1000.0, g, tait_B(e), 7.0);
  EXPECT_NEAR(f(-dz), -expected, 0.02);
  EXPECT_NEAR(f(dz), expected, 0.02);
  EXPECT_GT(f(dz), 0.0);
}

// The series (with Horner's rule) inside its range and pow beyond give rho0 ((1 + x)^(1/7) - 1).
TEST(Fourtakas, SeriesMatchesPow) {
  const TaitEos e{1000.0, 15.5, 7.0};
  const double B = tait_B(e), x_per_dz = 1000.0 * 9.81 / B;
  const Fourtakas2019Hydrostatic f(1000.0, 9.81, B, 7.0);
  for (double x : {-0.0499, -0.03, -1e-3, -1e-6, 0.0, 2e-5, 4e-3, 0.0099, 0.02, 0.0499, 0.06, -0.3})
    EXPECT_NEAR(f(x / x_per_dz), 1000.0 * (std::pow(1.0 + x, 1.0 / 7.0) - 1.0), 1000.0 * 1e-15) << x;
}

}  // namespace
}  // namespace sphflume
