#include "sphflume/solver/flume_parameters.hpp"

#include <algorithm>
#include <limits>

namespace sphflume {

double Tank::bed_z(double xq) const {
  if (bed.empty()) return 0.0;
  if (xq <= bed.front().x) return bed.front().z;
  if (xq >= bed.back().x) return bed.back().z;
  auto it = std::upper_bound(bed.begin(), bed.end(), xq, [](double v, const BedPoint& b) { return v < b.x; });
  const BedPoint& b = *it;
  const BedPoint& a = *(it - 1);
  return a.z + (b.z - a.z) * (xq - a.x) / (b.x - a.x);
}

double Fluid::surface_at(double x, double reach) const {
  double top = level.value_or(-std::numeric_limits<double>::infinity());
  for (const auto& b : blocks)
    if (x >= b.x_min - reach && x <= b.x_max + reach) top = std::max(top, b.z_max);
  return top;
}

double FlumeParameters::surface_level() const {
  double top = fluid.level.value_or(-1e300);
  for (const auto& b : fluid.blocks) top = std::max(top, b.z_max);
  return top;
}


double FlumeParameters::max_depth() const {
  double lowest_bed = 1e300;
  for (const auto& p : tank.bed)
    if (p.x >= 0.0 && p.x <= tank.length) lowest_bed = std::min(lowest_bed, p.z);
  lowest_bed = std::min({lowest_bed, tank.bed_z(0.0), tank.bed_z(tank.length)});
  double d = 0.0;
  if (fluid.level) d = std::max(d, *fluid.level - lowest_bed);
  for (const auto& b : fluid.blocks) {
    const double zb = std::max(b.z_min, std::min(tank.bed_z(b.x_min), tank.bed_z(b.x_max)));
    d = std::max(d, b.z_max - zb);
  }
  return d;
}

}  // namespace sphflume
