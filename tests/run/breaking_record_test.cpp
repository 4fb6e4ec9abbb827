// The breaking model's record over the analysis window, on a layer of lattice particles 0.1 m deep whose
// stream converges about one place, u = -A tanh((x - x0) / L): there eta_t = -d du/dx = d A / L sech^2, so
// the largest rise over sqrt(g d) and where the columns pass the onset are known by hand.
#include "sphflume/run/breaking_record.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "solver/lattice_block.hpp"

namespace sphflume {
namespace {

constexpr double kDx = testing::kLatticeDx, kH = testing::kLatticeH, kRho0 = testing::kLatticeRho0, kG = 9.81;
constexpr double kDepth = 0.1, kLength = 1.6, kColumn = 2.0 * kH;

struct ConvergingLayer {
  Particles p;
  Tank tank;
  // A stream converging at x0 over the length L, A = `speed`; the bed flat, or rising from x = 1.2 m so
  // that the last 0.2 m lie above the still water.
  ConvergingLayer(double x0, double speed, double L, bool shore) {
    for (int i = 0; (i + 0.5) * kDx < kLength; ++i)
      for (int k = 0; (k + 0.5) * kDx < kDepth; ++k) p.add((i + 0.5) * kDx, (k + 0.5) * kDx, kRho0, Kind::fluid);
    p.mass = kRho0 * kDx * kDx;
    p.finalise();
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = -speed * std::tanh((p.x[i] - x0) / L);
    tank.length = kLength;
    tank.height = 2.0 * kDepth;
    tank.bed = shore ? std::vector<BedPoint>{{0.0, 0.0}, {1.2, 0.0}, {kLength, 0.2}}
                     : std::vector<BedPoint>{{0.0, 0.0}, {kLength, 0.0}};
  }
  BreakingViscosity model() const {
    Fluid still;
    still.level = kDepth;
    return BreakingViscosity(BreakingParams{KernelKind::wendland_c2, kH, kG, kColumn, {}}, tank, still, kDx);
  }
};

TEST(BreakingRecord, WhereTheOnsetIsPassedAndTheLargestRise) {
  // peak eta_t = d A / L = 1.0 m/s, 1.01 sqrt(g d); the columns' shares of the particles (cloud in cell)
  // and the difference of their fluxes over 2 w (w = 2 h = 0.07 m) take about (1/2) (w / L)^2 = 2.6% off
  // it, so the onset 0.65 is passed where 0.974 sech^2 > 0.644, |x - x0| < L acosh(1 / sqrt(0.661)) = 0.20 m
  const double x0 = 0.8, A = 3.0, L = 0.3;
  ConvergingLayer layer(x0, A, L, false);
  BreakingViscosity before = layer.model(), b = layer.model();
  BreakingRecord rec(b, 1.0, 2.0);
  before.update(layer.p, 0.5);
  rec.sample(before, 0.5, 0.01);  // a step before the window, breaking: not counted
  EXPECT_FALSE(rec.sampled());
  b.update(layer.p, 1.0);  // three steps of the same state (a new event's threshold is the onset's)
  for (int s = 0; s < 3; ++s) rec.sample(b, 1.0 + 0.01 * s, 0.01);
  const BreakingSummary sum = rec.summary(b);
  EXPECT_DOUBLE_EQ(sum.from, 1.0);
  EXPECT_NEAR(sum.to, 1.03, 1e-12);
  EXPECT_DOUBLE_EQ(sum.onset, 0.65);
  ASSERT_TRUE(sum.broke);
  const double peak = kDepth * A / L / std::sqrt(kG * kDepth);
  EXPECT_NEAR(sum.largest_rise, peak, 0.05 * peak);
  EXPECT_NEAR(sum.largest_rise_x, x0, kColumn);
  EXPECT_NEAR(sum.break_x, x0 - 0.20, kColumn);
  // exactly the model's own: its largest column and its most offshore breaking column
  double largest = 0.0;
  std::size_t first = b.columns();
  for (std::size_t c = 0; c < b.columns(); ++c) {
    largest = std::max(largest, b.rise_over_celerity(c));
    if (b.breaks(c) && first == b.columns()) first = c;
  }
  EXPECT_DOUBLE_EQ(sum.largest_rise, largest);
  EXPECT_DOUBLE_EQ(sum.break_x, b.column_centre(first));
  EXPECT_DOUBLE_EQ(sum.break_depth, kDepth);
  // the columns that broke did so for the three steps in the window, the others not at all
  double longest = 0.0;
  for (double s : sum.seconds_breaking) longest = std::max(longest, s);
  EXPECT_NEAR(longest, 0.03, 1e-12);
  EXPECT_EQ(sum.x.size(), b.columns());
  const std::string line = breaking_summary_line(sum);
  EXPECT_NE(line.find("waves broke from x = "), std::string::npos) << line;
  EXPECT_NE(line.find("(onset 0.65)"), std::string::npos) << line;
}

TEST(BreakingRecord, AStreamUnderTheOnsetBreaksNowhere) {
  ConvergingLayer layer(0.8, 0.9, 0.3, false);  // peak 0.30 sqrt(g d)
  BreakingViscosity b = layer.model();
  BreakingRecord rec(b, 0.0, 1.0);
  b.update(layer.p, 0.0);
  rec.sample(b, 0.0, 0.01);
  const BreakingSummary sum = rec.summary(b);
  EXPECT_FALSE(sum.broke);
  EXPECT_NEAR(sum.largest_rise, 0.3, 0.05 * 0.3);
  EXPECT_NE(breaking_summary_line(sum).find("no column broke"), std::string::npos);
}

TEST(BreakingRecord, TheSwashAboveTheStillShorelineIsLeftOut) {
  // the same fast convergence, but at x = 1.5 m, where the bed stands above the still water
  ConvergingLayer layer(1.5, 1.0, 0.05, true);
  BreakingViscosity b = layer.model();
  BreakingRecord rec(b, 0.0, 1.0);
  b.update(layer.p, 0.0);
  rec.sample(b, 0.0, 0.01);
  bool swash_broke = false;
  for (std::size_t c = 0; c < b.columns(); ++c) swash_broke |= b.breaks(c) && !b.offshore_of_shoreline(c);
  EXPECT_TRUE(swash_broke);  // the model breaks there ...
  const BreakingSummary sum = rec.summary(b);
  EXPECT_FALSE(sum.broke);  // ... but the break point is where waves break offshore of the shoreline
  std::size_t last = 0;      // the largest rise offshore grows towards the shore: the last offshore column
  for (std::size_t c = 0; c < b.columns(); ++c)
    if (b.offshore_of_shoreline(c)) last = c;
  EXPECT_DOUBLE_EQ(sum.largest_rise_x, b.column_centre(last));
}

TEST(BreakingRecord, ASavedRecordRestoredGoesOnAsIfNeverStopped) {
  ConvergingLayer layer(0.8, 3.0, 0.3, false);
  BreakingViscosity b = layer.model();
  b.update(layer.p, 1.0);
  BreakingRecord whole(b, 1.0, 2.0), first(b, 1.0, 2.0), resumed(b, 1.0, 2.0);
  for (int s = 0; s < 4; ++s) whole.sample(b, 1.0 + 0.01 * s, 0.01);
  for (int s = 0; s < 2; ++s) first.sample(b, 1.0 + 0.01 * s, 0.01);
  resumed.restore(first.saved());
  for (int s = 2; s < 4; ++s) resumed.sample(b, 1.0 + 0.01 * s, 0.01);
  EXPECT_EQ(resumed.saved(), whole.saved());
  EXPECT_DOUBLE_EQ(resumed.summary(b).from, 1.0);
  // a record of another scene's columns is refused
  ConvergingLayer shorter(0.4, 3.0, 0.3, false);
  shorter.tank.length = 0.8;
  const BreakingViscosity other = shorter.model();
  BreakingRecord foreign(other, 1.0, 2.0);
  EXPECT_THROW(foreign.restore(first.saved()), std::runtime_error);
}

}  // namespace
}  // namespace sphflume
