#include "sphflume/io/break_point.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace sphflume {

namespace {

// Newton's divided-difference form through three points: y = y0 + s01 (x - x0) + c (x - x0)(x - x1)
struct Parabola {
  double x0, x1, y0, s01, c;
  double at(double x) const { return y0 + s01 * (x - x0) + c * (x - x0) * (x - x1); }
  // dy/dx = 0; three points on a line, all equal where the middle is the largest, give the middle one
  double vertex() const { return c == 0.0 ? x1 : 0.5 * (x0 + x1) - s01 / (2.0 * c); }
};

Parabola parabola_through(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double s01 = (y1 - y0) / (x1 - x0), s12 = (y2 - y1) / (x2 - x1);
  return {x0, x1, y0, s01, (s12 - s01) / (x2 - x0)};
}

}  // namespace

double parabola_vertex_x(double x0, double y0, double x1, double y1, double x2, double y2) {
  return parabola_through(x0, y0, x1, y1, x2, y2).vertex();
}

BreakPoint break_point(const std::vector<double>& x, const std::vector<double>& height) {
  if (x.empty() || x.size() != height.size())
    throw std::invalid_argument("break_point: needs as many heights as gauges, at least one");
  for (std::size_t k = 1; k < x.size(); ++k)
    if (!(x[k] > x[k - 1])) throw std::invalid_argument("break_point: gauge positions must increase");
  BreakPoint b;
  b.gauge = static_cast<std::size_t>(std::max_element(height.begin(), height.end()) - height.begin());
  b.x = x[b.gauge];
  b.height = height[b.gauge];
  const std::size_t k = b.gauge;
  if (k == 0 || k + 1 == x.size()) return b;
  b.bracketed = true;
  const Parabola p = parabola_through(x[k - 1], height[k - 1], x[k], height[k], x[k + 1], height[k + 1]);
  b.x = p.vertex();
  b.height = p.at(b.x);
  return b;
}

std::optional<BreakPoint> break_point(const std::vector<GaugeStatistics>& gauges) {
  if (gauges.size() < 3) return std::nullopt;
  std::vector<std::size_t> order(gauges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gauges[a].x < gauges[b].x; });
  std::vector<double> x, h;
  for (const std::size_t k : order) {
    if (!(gauges[k].period_height > 0.0)) return std::nullopt;
    if (!x.empty() && !(gauges[k].x > x.back())) return std::nullopt;  // two gauges at one x: no row
    x.push_back(gauges[k].x);
    h.push_back(gauges[k].period_height);
  }
  BreakPoint b = break_point(x, h);
  b.gauge = order[b.gauge];
  return b;
}

}  // namespace sphflume
