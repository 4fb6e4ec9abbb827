#include <wavegen/shoaling.hpp>

#include <wavegen/dispersion.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

using namespace sphflume::wavegen;

// Linear shoaling from deep water, Ks = H / H0 = 1 / sqrt(tanh(kd) (1 + 2kd / sinh 2kd)), falls to its least
// value 0.913 near d / L0 = 0.15 before it rises in shallow water (the shoaling tables of the Shore Protection
// Manual, 1984); between two shallow depths it is Green's law, (d0 / d)^(1/4).
TEST(LinearShoaling, HasTheTablesLeastValueAndGreensLawInShallowWater) {
  const double g = 9.81, T = 2.0, L0 = g * T * T / (2.0 * pi);
  double least = 10.0, where = 0.0;
  for (double r = 0.05; r <= 0.4; r += 0.001) {
    const double Ks = linear_shoaled_height(1.0, T, 2.0 * L0, r * L0, g);  // 2 L0: deep water
    if (Ks < least) least = Ks, where = r;
  }
  EXPECT_NEAR(least, 0.913, 0.001);
  EXPECT_NEAR(where, 0.15, 0.02);
  EXPECT_NEAR(linear_shoaled_height(1.0, 20.0, 0.04, 0.01, g), std::pow(4.0, 0.25), 0.002);
  EXPECT_DOUBLE_EQ(linear_shoaled_height(0.11, 2.0, 0.7, 0.7, g), 0.11);
}

// Below U = 30 at every depth Shuto's laws are linear shoaling.
TEST(Shoaling, ShutoIsLinearShoalingForALowWave) {
  const double H0 = 0.01, T = 2.0, d0 = 0.7, d = 0.31;
  ASSERT_LT(shuto_ursell_number(linear_shoaled_height(H0, T, d0, d), T, d), 30.0);
  EXPECT_NEAR(shuto_1974_shoaled_height(H0, T, d0, d) / linear_shoaled_height(H0, T, d0, d), 1.0, 1e-12);
}

// A wave past U = 50 at d0 stays there as it shoals and keeps the third law's invariant.
TEST(Shoaling, ShutoKeepsTheThirdLawsInvariantPastUrsell50) {
  const double H0 = 0.12, T = 2.0, d0 = 0.25, d = 0.15;
  ASSERT_GE(shuto_ursell_number(H0, T, d0), 50.0);
  const double H = shuto_1974_shoaled_height(H0, T, d0, d);
  EXPECT_NEAR(shuto_1974_third_invariant(H, T, d) / shuto_1974_third_invariant(H0, T, d0), 1.0, 1e-10);
  EXPECT_GT(H / linear_shoaled_height(H0, T, d0, d), 1.05);  // the nonlinear wave grows faster
}

// Between U = 30 and 50 the height goes as d^(-2/7).
TEST(Shoaling, ShutoSecondLawIsHeightTimesDepthToTwoSeventhsConstant) {
  const double T = 2.0, d0 = 0.4, d = 0.39;
  const double H0 = 35.0 * d0 * d0 / (9.81 * T * T);  // U = 35 at d0
  const double H = shuto_1974_shoaled_height(H0, T, d0, d);
  ASSERT_LT(shuto_ursell_number(H, T, d), 50.0);
  EXPECT_NEAR(H * std::pow(d, 2.0 / 7.0) / (H0 * std::pow(d0, 2.0 / 7.0)), 1.0, 1e-12);
}

// Hansen & Svendsen's (1979) measured heights on their 1:34.25 slope (0.36 m over the flat; cases/data), each
// gauge offshore of the largest height against the mean of the first three gauges shoaled to its depth.
// Where the wave is past Ursell number 100 (by the measured height), every measured height is above linear
// shoaling and no more than 5% over Shuto's; printed, the table of docs/validation/regular_slope.md.
namespace {
void check_hansen_svendsen(const std::string& name, double period) {
  std::ifstream in(std::string(SPHFLUME_SOURCE_DIR) + "/cases/data/hansen_svendsen_" + name + ".txt");
  ASSERT_TRUE(in) << name;
  std::vector<std::array<double, 2>> rows;  // x from the toe [m], H [m]
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    double x = 0.0, H = 0.0;
    if (f >> x >> H) rows.push_back({x, H});
  }
  ASSERT_GT(rows.size(), 10u);
  std::size_t largest = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i][1] > rows[largest][1]) largest = i;
  const double d0 = 0.36, H0 = (rows[0][1] + rows[1][1] + rows[2][1]) / 3.0;
  int compared = 0;
  for (std::size_t i = 0; i < largest; ++i) {
    const double d = d0 - rows[i][0] / 34.25, H = rows[i][1];
    const double lin = linear_shoaled_height(H0, period, d0, d), shuto = shuto_1974_shoaled_height(H0, period, d0, d);
    const double U = shuto_ursell_number(H, period, d);
    std::printf("%s x = %.3f m, d = %.3f m, U = %4.0f: H = %.4f m, / linear %.3f, / Shuto %.3f\n", name.c_str(),
                rows[i][0], d, U, H, H / lin, H / shuto);
    if (U < 100.0) continue;
    EXPECT_GT(H / lin, 1.0) << name << " x = " << rows[i][0];
    EXPECT_LT(H / shuto, 1.05) << name << " x = " << rows[i][0];
    ++compared;
  }
  EXPECT_GE(compared, 2) << name;
}
}  // namespace

TEST(Shoaling, HansenSvendsensHeightsPastUrsell100LieBetweenLinearShoalingAndShutos) {
  check_hansen_svendsen("031041", 3.33);
  check_hansen_svendsen("061071", 1.667);
}

// Shuto's laws from the mean of 061071's first three gauges (0.0692 m) to 7.94 m from the toe (d = 0.128 m):
// within 5% of the measured 0.0996 m, where linear shoaling is 17% under it.
TEST(Shoaling, ShutoMeetsHansenSvendsensMeasuredHeightBeforeBreakingWhereLinearShoalingFallsShort) {
  const double H0 = 0.0692, T = 1.667, d0 = 0.36, d = 0.36 - 7.942 / 34.25, measured = 0.0996;
  EXPECT_NEAR(shuto_1974_shoaled_height(H0, T, d0, d) / measured, 1.0, 0.05);
  EXPECT_LT(linear_shoaled_height(H0, T, d0, d) / measured, 0.85);
}

// On a gentle slope and for a low breaker Weggel's index tends to b(0) = 0.78, McCowan's (1894) solitary
// wave's H / d; it falls as the breaker's steepness H_b / (g T^2) grows and rises with the slope.
TEST(Shoaling, WeggelIndexIsMcCowansOnAFlatBedAndGrowsWithTheSlope) {
  EXPECT_NEAR(weggel_1972_breaker_index(0.0, 2.0, 1e-9), 0.78, 1e-6);
  EXPECT_LT(weggel_1972_breaker_index(0.15, 2.0, 0.05), weggel_1972_breaker_index(0.05, 2.0, 0.05));
  EXPECT_GT(weggel_1972_breaker_index(0.1, 2.0, 0.05), weggel_1972_breaker_index(0.1, 2.0, 1.0 / 34.25));
}

// The breaker point is where the Shuto-shoaled height meets the index.
TEST(Shoaling, BreakerPointMeetsWeggelsIndexOnTheShutoShoaledHeight) {
  const double H0 = 0.11, T = 2.0, d0 = 0.7, m = 0.05;
  const BreakerPoint b = shuto_weggel_breaker_point(H0, T, d0, m);
  ASSERT_GT(b.depth, 0.0);
  ASSERT_LT(b.depth, d0);
  EXPECT_NEAR(b.height / b.depth / weggel_1972_breaker_index(b.height, T, m), 1.0, 1e-3);
  EXPECT_NEAR(b.height / shuto_1974_shoaled_height(H0, T, d0, b.depth), 1.0, 1e-3);
  // the regular-slope preset's bed: z = (x - 1.82) / 20 under a 0.70 m level
  std::printf("breaker point: d_b = %.4f m (x = %.3f m on the preset's slope), H_b = %.4f m, index %.3f\n", b.depth,
              1.82 + (d0 - b.depth) / m, b.height, b.height / b.depth);
}

TEST(Shoaling, RefusesNonPositiveInputsADeeperTargetAndAWaveBrokenAtTheStart) {
  EXPECT_THROW(shuto_1974_shoaled_height(0.0, 2.0, 0.7, 0.3), std::invalid_argument);
  EXPECT_THROW(shuto_1974_shoaled_height(0.1, 2.0, 0.7, 0.0), std::invalid_argument);
  EXPECT_THROW(shuto_1974_shoaled_height(0.1, 2.0, 0.3, 0.7), std::invalid_argument);
  EXPECT_THROW(shuto_weggel_breaker_point(0.1, 2.0, 0.7, -0.05), std::invalid_argument);
  EXPECT_THROW(shuto_weggel_breaker_point(0.5, 2.0, 0.4, 0.05), std::invalid_argument);
}
