#include "sphflume/solver/stability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sphflume {

StabilityWatch::StabilityWatch(const FlumeParameters& s)
    : par_(s), bed_(s.tank, 0.25 * s.numerics.dx),
      rho_lo_(s.fluid.rho0 * (1.0 - s.stability.density_band)),
      rho_hi_(s.fluid.rho0 * (1.0 + s.stability.density_band)),
      free_wall_density_(floors_wall_pressure(s.numerics)) {}

// The density that acts: the fluid's own; under the pressure floor a wall under rho0 has no pressure, and the
// density the water left it with (down to about 0.55 rho0 next to the bed) is only what its return will add
// back to, so it counts as rho0.
double StabilityWatch::acting_density(const Particles& p, std::size_t i) const {
  return free_wall_density_ && p.kind[i] != Kind::fluid ? std::max(p.rho[i], par_.fluid.rho0) : p.rho[i];
}

double StabilityWatch::deviation(const Particles& p, std::size_t i) const {
  return std::abs(acting_density(p, i) - par_.fluid.rho0) / par_.fluid.rho0;
}

namespace {
enum Fault : int { none = 0, non_finite, density, wall_density, outside, in_bed };
const char* fault_text(int f) {
  switch (f) {
    case non_finite: return "non-finite state (NaN/Inf)";
    case density: return "density outside the band";
    case wall_density: return "wall particle density outside the band";
    case outside: return "fluid particle outside the tank";
    case in_bed: return "fluid particle inside the bed";
    default: return "";
  }
}
}  // namespace

// The one place that says what is wrong with a particle (none, or the first fault in this order).
int StabilityWatch::fault_of(const Particles& p, std::size_t i) const {
  const double dx = par_.numerics.dx, L = par_.tank.length, H = par_.tank.height;
  if (!(std::isfinite(p.x[i]) && std::isfinite(p.z[i]) && std::isfinite(p.u[i]) && std::isfinite(p.w[i]) &&
        std::isfinite(p.rho[i])))
    return non_finite;
  const double rho = acting_density(p, i);
  const bool out_of_band = rho < rho_lo_ || rho > rho_hi_;
  if (p.kind[i] != Kind::fluid) return out_of_band ? wall_density : none;
  if (out_of_band) return density;
  if (p.x[i] < left_ - 0.5 * dx || p.x[i] > L + 0.5 * dx || p.z[i] > H) return outside;
  if (p.z[i] < bed_.at(p.x[i]) - 0.5 * dx) return in_bed;
  return none;
}

std::vector<Leak> StabilityWatch::leaked(const Particles& p) const {
  std::vector<Leak> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int f = fault_of(p, i);
    if (f == outside || f == in_bed) out.push_back({i, f == outside ? "outside the tank" : "inside the bed"});
  }
  return out;
}

// Raises e to `value` and the first particle of the kind that has it (looked up only when a maximum is raised,
// which after the first steps is rare).
void StabilityWatch::raise_extreme(DensityExtreme& e, double value, const Particles& p, bool fluid, double t) const {
  if (value <= e.deviation) return;
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.kind[i] == Kind::fluid) == fluid && deviation(p, i) == value) {
      e = {value, t, p.x[i], p.z[i], p.id[i]};
      return;
    }
}

std::optional<Instability> StabilityWatch::check(const Particles& p, double dt, long step, double t,
                                                 DensityExtremes* seen) const {
  char buf[512];
  if (!(dt >= par_.time.dt_min)) {
    std::snprintf(buf, sizeof buf, "time step %.3g s below the floor time.dt_min = %.3g s at step %ld, t = %.6f s", dt,
                  par_.time.dt_min, step, t);
    return Instability{buf};
  }
  const std::size_t n = p.size();
  std::size_t first = std::numeric_limits<std::size_t>::max();
  double fluid = 0.0, walls = 0.0;  // the largest abs(rho - rho0) / rho0, in the same pass
  // First offending index in memory order: deterministic whatever the thread count.
#pragma omp parallel for reduction(min : first) reduction(max : fluid, walls) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (fault_of(p, i) != none && i < first) first = i;
    const double d = deviation(p, i);
    if (p.kind[i] == Kind::fluid) fluid = std::max(fluid, d);
    else walls = std::max(walls, d);
  }
  if (first == std::numeric_limits<std::size_t>::max()) {
    if (seen) {
      raise_extreme(seen->fluid, fluid, p, true, t);
      raise_extreme(seen->walls, walls, p, false, t);
    }
    return std::nullopt;
  }
  const std::size_t i = first;
  const int fault = fault_of(p, i);
  std::snprintf(buf, sizeof buf,
                "%s at step %ld, t = %.6f s: particle id %d at (x, z) = (%.5f, %.5f) m, rho = %.2f kg/m^3 "
                "(band [%.1f, %.1f])",
                fault_text(fault), step, t, p.id[i], p.x[i], p.z[i], p.rho[i], rho_lo_, rho_hi_);
  return Instability{buf};
}

}  // namespace sphflume
