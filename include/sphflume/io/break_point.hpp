#pragma once
// The break point of a regular wave along a row of gauges: where the wave height is largest (the usual
// laboratory definition, e.g. Hansen & Svendsen 1979; Ting & Kirby 1995), placed between the gauges by the
// vertex of the parabola through the largest height and its two neighbours, so that two nearly equal
// neighbours give a point between them instead of whichever the particle noise makes larger.
#include <cstddef>
#include <optional>
#include <vector>

#include "sphflume/io/gauge_recorder.hpp"

namespace sphflume {

struct BreakPoint {
  double x = 0.0;          // [m]
  double height = 0.0;     // the parabola's vertex height (the largest height itself at an end) [m]
  std::size_t gauge = 0;   // index of the gauge with the largest height (in the list given)
  bool bracketed = false;  // false when the largest height is at the first or last gauge: not placed
};

// x strictly increasing, heights of the same length (at least one). Throws std::invalid_argument otherwise.
BreakPoint break_point(const std::vector<double>& x, const std::vector<double>& height);

// The same over a run's gauges in any order, by their period heights (regular waves): none with fewer than
// three gauges or a gauge without a period height (a dry record, or no regular wave).
std::optional<BreakPoint> break_point(const std::vector<GaugeStatistics>& gauges);

// Abscissa of the vertex of the parabola through (x0, y0), (x1, y1), (x2, y2), x0 < x1 < x2, y1 >= y0, y2.
double parabola_vertex_x(double x0, double y0, double x1, double y1, double x2, double y2);

}  // namespace sphflume
