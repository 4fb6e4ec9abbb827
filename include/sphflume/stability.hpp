#pragma once
// The stability watch: after each step, the first particle that is non-finite, outside the density band,
// outside the tank or inside the bed, or a time step under the floor, stops the run with a one-line cause.
#include <optional>
#include <string>

#include "sphflume/flume.hpp"
#include "sphflume/particles.hpp"
#include "sphflume/scene.hpp"

namespace sphflume {

struct Instability {
  std::string cause;  // one line: what, step, time, particle id and position
};

class StabilityWatch {
 public:
  explicit StabilityWatch(const Scene& s);
  std::optional<Instability> check(const Particles& p, double dt, long step, double t) const;
  // The offshore end of the tank: x = 0, or the moving paddle's face.
  void set_left_wall(double x) { left_ = x; }

 private:
  const Scene& scene_;
  BedTable bed_;
  double rho_lo_, rho_hi_;
  double left_ = 0.0;
};

}  // namespace sphflume
