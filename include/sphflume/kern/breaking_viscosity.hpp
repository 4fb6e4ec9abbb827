#pragma once
// The eddy viscosity of a breaking wave by the surface's rate of rise, the breaking model of Kennedy, Chen,
// Kirby & Dalrymple (2000), J. Waterway Port Coastal Ocean Eng. 126(1), 39 (the one of FUNWAVE): a breaking
// front is where the surface rises faster than a fraction of the shallow-water celerity, and there the
// broken wave's momentum diffuses with nu = B delta_b^2 (h + eta) eta_t. Its length scale is the water
// depth, not the particle spacing: a run at a few particles per wave height, whose crest does not overturn,
// gets the bore's dissipation from it. Once a front breaks it keeps breaking at a lower rate of rise (the
// threshold falls from the onset's to the continuation's over T*), as a bore does once formed. Pure inline
// functions; the columns that measure eta_t and the pair sweep are solver/breaking_viscosity.hpp.
#include <algorithm>
#include <cmath>

namespace sphflume {

// Where the eddy viscosity acts. Kennedy et al.'s term is a depth-integrated one, R_b = (1/d) (nu q_x)_x on
// the volume flux q: it takes momentum from the mean flow where the flux converges at the front, whatever the
// velocity's profile over the depth. As each particle's own viscosity in a 2-D viscous term, the same nu acts
// as div(nu grad u) = nu laplacian(u) + grad(nu) . grad(u) instead, whose first part irrotational flow does
// not have: it takes energy where there is vorticity, where nu varies along the columns, and where the
// kernel is cut at the surface, and it damps the shear of an overturning crest.
enum class BreakingStress {
  particle_viscosity,  // nu as each fluid particle's viscosity in the pair term (Morris et al. 1997)
  depth_integrated,    // Kennedy et al.'s R_b on the columns, the same acceleration for a column's particles
};

// The model's constants (Kennedy et al. 2000, eqs. 27-30).
struct BreakingConstants {
  double mixing = 1.2;        // delta_b: the mixing length, a fraction of the total depth
  double onset = 0.65;        // eta_t^(I) / sqrt(g h): the rate of rise that starts a breaking event
  double continuation = 0.15; // eta_t^(F) / sqrt(g h): the rate that keeps an old event breaking
  double duration = 5.0;      // T* / sqrt(h / g): the time over which the threshold falls
};

// eta_t^*, the rate of rise above which a column breaks, at still-water depth h, `age` seconds after its
// event began: from onset sqrt(g h) at the start to continuation sqrt(g h) at T* = duration sqrt(h / g),
// linearly, and continuation sqrt(g h) after.
inline double kennedy_2000_threshold(const BreakingConstants& c, double g, double h, double age) {
  const double celerity = std::sqrt(g * h), t_star = c.duration * std::sqrt(h / g);
  const double f = std::clamp(age / t_star, 0.0, 1.0);
  return celerity * (c.onset + f * (c.continuation - c.onset));
}

// B, the share of the viscosity that acts: 0 up to the threshold, then rising linearly to 1 at twice it,
// so that breaking starts without a jump.
inline double kennedy_2000_breaking_share(double eta_t, double threshold) {
  return std::clamp(eta_t / threshold - 1.0, 0.0, 1.0);
}

// nu = B delta_b^2 d eta_t [m^2/s], d = h + eta the total depth.
inline double kennedy_2000_eddy_viscosity(const BreakingConstants& c, double share, double depth, double eta_t) {
  return share * c.mixing * c.mixing * depth * eta_t;
}

// nu q_x [m^3/s^2]: the depth-integrated breaking stress over the density, the flux of momentum that
// Kennedy et al.'s term differences (q_x = -eta_t, the flux gradient that the rate of rise already measures).
inline double kennedy_2000_stress(double nu, double q_x) { return nu * q_x; }

// R_b = (1/d) (nu q_x)_x [m/s^2], Kennedy et al.'s (2000, eq. 26 in one horizontal dimension) breaking term
// at a column of total depth d, from the stresses nu q_x on either side, `span` apart: a flux form, so that
// over a row of columns d R_b sums to the stresses at the row's ends.
inline double kennedy_2000_breaking_term(double stress_before, double stress_after, double depth, double span) {
  return (stress_after - stress_before) / (span * depth);
}

// The surface's rate of rise over a column from the depth-integrated continuity equation,
// d(h + eta)/dt = -dq/dx, with q the volume flux per unit width on either side (central difference over
// the two neighbours, `span` apart).
inline double rate_of_rise(double q_before, double q_after, double span) { return -(q_after - q_before) / span; }

}  // namespace sphflume
