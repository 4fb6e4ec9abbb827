#include "sphflume/io/break_point.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(BreakPoint, VertexOfAParabolaSampledUnevenly) {
  // y = 0.15 - 2 (x - 13.4)^2 at three uneven points
  auto y = [](double x) { return 0.15 - 2.0 * (x - 13.4) * (x - 13.4); };
  EXPECT_NEAR(parabola_vertex_x(12.9, y(12.9), 13.3, y(13.3), 14.0, y(14.0)), 13.4, 1e-12);
}

TEST(BreakPoint, TwoEqualLargestHeightsPlaceItMidwayBetweenThem) {
  const std::vector<double> x{12.38, 12.82, 13.26, 13.70, 14.14};
  const BreakPoint b = break_point(x, {0.130, 0.138, 0.150, 0.150, 0.138});
  ASSERT_TRUE(b.bracketed);
  EXPECT_NEAR(b.x, 13.48, 1e-9);
  EXPECT_GT(b.height, 0.150);
}

TEST(BreakPoint, ANearTieFallsPastTheLargerNeighbourSide) {
  // period heights s48 .. s45 of the preset with XSPH 0.5 at h = 1.75 dx (docs/validation/regular_slope.md)
  const BreakPoint b = break_point({12.82, 13.26, 13.70, 14.14}, {0.138, 0.1501, 0.1504, 0.125});
  ASSERT_TRUE(b.bracketed);
  EXPECT_EQ(b.gauge, 2u);
  EXPECT_GT(b.x, 13.26 + 0.22);  // just shoreward of midway between s47 and s46
  EXPECT_LT(b.x, 13.70);
}

TEST(BreakPoint, LargestAtTheEndOfTheRowIsNotBracketed) {
  const BreakPoint b = break_point({1.0, 2.0, 3.0}, {0.1, 0.2, 0.3});
  EXPECT_FALSE(b.bracketed);
  EXPECT_EQ(b.gauge, 2u);
  EXPECT_EQ(b.x, 3.0);
}

TEST(BreakPoint, RefusesUnorderedGaugesAndMismatchedLengths) {
  EXPECT_THROW(break_point({1.0, 1.0}, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(break_point({1.0, 2.0}, {0.1}), std::invalid_argument);
  EXPECT_THROW(break_point({}, {}), std::invalid_argument);
}

TEST(BreakPoint, RunGaugesInAnyOrderAreSortedByPosition) {
  auto gauge = [](const char* name, double x, double h) {
    GaugeStatistics g;
    g.name = name;
    g.x = x;
    g.period_height = h;
    return g;
  };
  const std::vector<GaugeStatistics> gs{gauge("s49", 12.38, 0.136), gauge("s45", 14.14, 0.125),
                                        gauge("s47", 13.26, 0.150), gauge("s48", 12.82, 0.138)};
  const auto b = break_point(gs);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(gs[b->gauge].name, "s47");
  EXPECT_TRUE(b->bracketed);
  EXPECT_GT(b->x, 12.82);
  EXPECT_LT(b->x, 14.14);
  auto dry = gs;
  dry[1].period_height = 0.0;
  EXPECT_FALSE(break_point(dry).has_value());
  EXPECT_FALSE(break_point(std::vector<GaugeStatistics>(gs.begin(), gs.begin() + 2)).has_value());
}

}  // namespace
}  // namespace sphflume
