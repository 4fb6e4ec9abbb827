#pragma once
// The breaking model of a surf-zone run (kern/breaking_viscosity.hpp, Kennedy et al. 2000): the flume is cut
// into columns along x, and at each step start every column's total depth d = sum(m / rho) / w and volume
// flux q = sum(m / rho u) / w are summed from the fluid particles (w the column width; a 2-D particle's
// volume is an area; each particle's shared between the two nearest column centres). The surface's rate of rise follows from continuity, eta_t = -dq/dx, which averages
// over the whole water column rather than differencing one noisy surface particle in time. A column whose
// eta_t passes its threshold breaks; a breaking event is carried from column to column as its front moves,
// so its age, and with it the lower threshold of an old bore, follow the front. Each fluid particle takes
// the eddy viscosity of the columns around it (interpolated linearly between their centres), and one sweep
// over the fluid pairs adds the viscous term with each particle's own viscosity (Morris et al. 1997); none
// when no column breaks. Fluid pairs only: the walls slip, as the other viscous stresses leave them. Or, as
// Kennedy et al. wrote it, the depth-integrated term R_b = (1/d) (nu q_x)_x on the columns, each fluid
// particle taking it (interpolated as the viscosity) as a horizontal acceleration: the whole column is slowed
// alike, and the velocity's profile over the depth is left to the SPH flow.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "sphflume/kern/breaking_viscosity.hpp"
#include "sphflume/kern/kernels.hpp"
#include "sphflume/solver/flume_parameters.hpp"
#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"

namespace sphflume {

struct BreakingParams {
  KernelKind kernel = KernelKind::wendland_c2;
  double h = 0.0;
  double gravity = 9.81;
  double column_width = 0.0;  // w [m]
  BreakingConstants c;
  BreakingStress stress = BreakingStress::particle_viscosity;
};

class BreakingViscosity {
 public:
  // Columns of width p.column_width from x = 0 to the tank's end; each column's still-water depth h is the
  // water at rest over the bed at its centre (the still level, or the top of a block of fluid standing
  // there, whichever is higher: in front of a dam break's gate the depth the bore runs into), at least
  // `min_depth` (the swash, where h falls to zero, and a dry bed).
  BreakingViscosity(const BreakingParams& p, const Tank& tank, const Fluid& fluid, double min_depth);
  // The columns' depths, fluxes and rates of rise from the fluid at time t; the events that go on, begin
  // and end; each column's eddy viscosity.
  void update(const Particles& P, double t);
  // The breaking columns' term, added to the fluid's ax, az: the viscous term of each particle's eddy
  // viscosity, or the depth-integrated term of its column (BreakingStress).
  void add_to_rates(Particles& P, const NeighbourGrid& g);
  // The eddy viscosity at x: linear between the column centres.
  double viscosity_at(double x) const;
  // The depth-integrated term at x, linear between the column centres as the viscosity.
  double breaking_term_at(double x) const;
  // Each particle's eddy viscosity from the last update, zero for walls (the snapshots').
  std::vector<double> eddy_viscosities(const Particles& P) const;
  double largest_viscosity() const { return largest_; }
  std::size_t columns() const { return depth_.size(); }
  double column_centre(std::size_t c) const { return (static_cast<double>(c) + 0.5) * p_.column_width; }
  const std::vector<double>& depth() const { return depth_; }
  const std::vector<double>& rate_of_rise() const { return eta_t_; }
  const std::vector<double>& viscosity() const { return nu_; }
  // Each column's depth-integrated term R_b [m/s^2] (zero unless p.stress is depth_integrated).
  const std::vector<double>& breaking_term() const { return term_; }
  // Column c's still-water depth (at least the swash's min_depth), whether it lies offshore of the still
  // shoreline (its still depth above min_depth: the last min_depth of water before the shoreline counts as
  // swash), whether it broke at the last update, and its rate of rise over sqrt(g h), the measure the onset
  // and the continuation are given in.
  double still_depth(std::size_t c) const { return still_depth_[c]; }
  bool offshore_of_shoreline(std::size_t c) const { return still_depth_[c] > min_depth_; }
  bool breaks(std::size_t c) const { return start_[c] != kNotBreaking; }
  double rise_over_celerity(std::size_t c) const { return eta_t_[c] / std::sqrt(p_.gravity * still_depth_[c]); }
  const BreakingConstants& constants() const { return p_.c; }
  // When each column's breaking event began (infinite where the column does not break): the state a
  // resumed run must carry on.
  const std::vector<double>& event_start() const { return start_; }
  void restore(std::vector<double> event_start);
  static constexpr double kNotBreaking = std::numeric_limits<double>::infinity();
  std::size_t bytes() const;

 private:
  BreakingParams p_;
  double min_depth_;
  std::vector<double> still_depth_, depth_, flux_, eta_t_, nu_, term_, start_;
  std::vector<double> start_before_;  // update()'s copy of the last update's events
  std::vector<double> particle_nu_;   // each particle's, the last add_to_rates'
  void particle_viscosities(const Particles& P, std::vector<double>& nu) const;  // viscosity_at each fluid x
  void depth_integrated_terms();  // term_ from the columns' fluxes, depths and viscosities
  static double between_centres(const std::vector<double>& v, double s);  // v at s column centres, linear
  double largest_ = 0.0;
};

}  // namespace sphflume
