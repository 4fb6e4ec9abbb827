#pragma once
// The stability watch: after each step, the first particle that is non-finite, outside the density band (fluid
// or wall), outside the tank or inside the bed, or a time step under the floor, stops the run with a one-line
// cause; and the largest density deviations of fluid and walls are kept for run.json.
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

// The largest abs(rho - rho0) / rho0 seen, and where: of the fluid, or of the walls (boundary and paddle
// particles, whose density the dynamic boundary model evolves like the fluid's; under boundary.no_suction =
// "pressure" a wall's density counts as rho0 where it is lower, as its pressure does).
struct DensityExtreme {
  double deviation = 0.0;
  double t = 0.0, x = 0.0, z = 0.0;
  int id = -1;
};
struct DensityExtremes {
  DensityExtreme fluid, walls;
  bool past(double band) const { return fluid.deviation > band || walls.deviation > band; }
};

struct Leak {
  std::size_t index;  // into the particle arrays
  const char* where;  // "outside the tank" or "inside the bed"
};

class StabilityWatch {
 public:
  explicit StabilityWatch(const FlumeParameters& s);
  // With `seen`, a state without fault also raises it to the state's largest density deviations of fluid and
  // walls (at time t), in the same pass over the particles.
  std::optional<Instability> check(const Particles& p, double dt, long step, double t,
                                   DensityExtremes* seen = nullptr) const;
  // The fluid particles that have left the fluid region (outside the tank or inside the bed) but are finite
  // and within the density band: what `stability.leaked = "remove"` takes out before check().
  std::vector<Leak> leaked(const Particles& p) const;
  // The offshore end of the fluid region with a paddle: its face at displacement X, forward (X > 0) as well as
  // back; a fluid particle more than half a spacing behind it has passed through the paddle.
  void set_paddle_face(double x) { left_ = x; }

 private:
  int fault_of(const Particles& p, std::size_t i) const;  // 0: none, else the first fault (stability.cpp)
  double acting_density(const Particles& p, std::size_t i) const;
  double deviation(const Particles& p, std::size_t i) const;  // abs(acting density - rho0) / rho0
  void raise_extreme(DensityExtreme& e, double value, const Particles& p, bool fluid, double t) const;
  const FlumeParameters& par_;
  BedTable bed_;
  double rho_lo_, rho_hi_;
  bool free_wall_density_;  // boundary.no_suction = "pressure" on dynamic walls
  double left_ = 0.0;
};

}  // namespace sphflume
