#pragma once
// Passive absorption at the far end: a sponge layer that relaxes the fluid velocity towards rest,
// u <- u exp(-sigma(x) dt), with sigma rising quadratically from 0 at x_start to `strength` at x_end
// (Israeli & Orszag 1981 sponge with a smooth ramp, so the layer's start reflects little).
#include <cmath>

namespace sphflume {

struct DampingZone {
  double x_start = 0.0, x_end = 0.0;  // the layer (x_end may be < x_start for a layer facing -x)
  double strength = 10.0;             // sigma at the end of the layer [1/s]
};

inline double sponge_sigma(const DampingZone& d, double x) {
  const double s = (x - d.x_start) / (d.x_end - d.x_start);
  if (s <= 0.0) return 0.0;
  return d.strength * (s >= 1.0 ? 1.0 : s * s);
}

// Factor applied to the velocity over one step of length dt.
inline double sponge_factor(const DampingZone& d, double x, double dt) { return std::exp(-sponge_sigma(d, x) * dt); }

}  // namespace sphflume
