#pragma once
// The stability watch: after each step, the first particle that is non-finite, outside the density band,
// outside the tank or inside the bed, or a time step under the floor, stops the run with a one-line cause.
#include <optional>
#include <string>
#include <vector>

#include "sphflume/solver/flume.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

struct Instability {
  std::string cause;  // one line: what, step, time, particle id and position
};

struct Leak {
  std::size_t index;  // into the particle arrays
  const char* where;  // "outside the tank" or "inside the bed"
};

class StabilityWatch {
 public:
  explicit StabilityWatch(const FlumeParameters& s);
  std::optional<Instability> check(const Particles& p, double dt, long step, double t) const;
  // The fluid particles that have left the fluid region (outside the tank or inside the bed) but are finite
  // and within the density band: what `stability.leaked = "remove"` takes out before check().
  std::vector<Leak> leaked(const Particles& p) const;
  // The offshore end of the tank: x = 0, or the moving paddle's face.
  void set_left_wall(double x) { left_ = x; }

 private:
  int fault_of(const Particles& p, std::size_t i) const;  // 0: none, else the first fault (stability.cpp)
  const FlumeParameters& par_;
  BedTable bed_;
  double rho_lo_, rho_hi_;
  double left_ = 0.0;
};

}  // namespace sphflume
