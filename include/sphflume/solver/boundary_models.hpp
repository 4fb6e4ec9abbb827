#pragma once
// The four wall models as policy types: the pair loop (solver/pair_loop.hpp) is compiled for one of them,
// chosen once per run by with_boundary_model, and asks it at compile time what its wall particles do.
#include <cmath>

#include "sphflume/kern/boundary_force.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

// Dalrymple & Knio (2000), Coastal Dynamics '01: wall particles that take part in the continuity equation
// like the fluid, their pressure from their own density (kept at or above rho0 by the integrator), fixed in
// place or moved with the paddle.
struct DynamicBoundary {
  static constexpr BoundaryModelKind kind = BoundaryModelKind::dynamic;
  static constexpr bool wall_density_evolves = true;
  static constexpr bool pressure_from_fluid = false;
  static constexpr bool force_row = false;
  static constexpr bool adami_wall_pairs = false;
  static constexpr bool density_from_ghost = false;
  static constexpr bool clips_fluid_tension = false;
};

// English et al. (2022), Comput. Part. Mech. 9, 1 (mDBC): the dynamic boundary's particles, their density
// taken every evaluation from the fluid at a ghost node mirrored through the wall surface
// (kern/mirrored_wall_density.hpp) instead of integrated. Its fluid-wall pairs are the dynamic wall's: the
// fluid's tension counts in them (no clips_fluid_tension). Clipped as Adami's, the thin water of Hansen &
// Svendsen's swash lost the wall's pull and pulled itself apart (a fluid density of 698 kg/m^3 within 0.5 s).
struct MirroredBoundary {
  static constexpr BoundaryModelKind kind = BoundaryModelKind::mdbc;
  static constexpr bool wall_density_evolves = false;
  static constexpr bool pressure_from_fluid = true;
  static constexpr bool force_row = false;
  static constexpr bool adami_wall_pairs = false;
  static constexpr bool density_from_ghost = true;
  static constexpr bool clips_fluid_tension = false;
};

// Adami, Hu & Adams (2012), J. Comput. Phys. 231, 7057: the same wall particles, their pressure extrapolated
// from the fluid next to them every evaluation (kern/pair_terms.hpp adami_2012_wall_pressure_term). In its
// fluid-wall pairs the fluid's pressure counts no lower than zero (clips_fluid_tension), so that the wall only
// pushes, and the viscous term takes the fluid's velocity mirrored through the wall (adami_wall_pairs,
// adami_2012_mirrored_wall_velocity): without them fluid in tension at a dam-break front is drawn into the
// bed (docs/validation/dam_break.md).
struct ExtrapolatedBoundary {
  static constexpr BoundaryModelKind kind = BoundaryModelKind::extrapolated;
  static constexpr bool wall_density_evolves = false;
  static constexpr bool pressure_from_fluid = true;
  static constexpr bool force_row = false;
  static constexpr bool adami_wall_pairs = true;
  static constexpr bool density_from_ghost = false;
  static constexpr bool clips_fluid_tension = true;
};

// Monaghan & Kos (1999): a row of wall particles with inward normals that pushes the fluid with a
// repulsive force (kern/boundary_force.hpp), and optional kernel-completion rows behind it whose pressure
// is extrapolated as Adami's. Its force-row pairs are not WCSPH pairs, so the pair loop takes them one at a
// time (no vectorised blocks).
struct RepulsiveBoundary {
  static constexpr BoundaryModelKind kind = BoundaryModelKind::repulsive;
  static constexpr bool wall_density_evolves = false;
  static constexpr bool pressure_from_fluid = true;
  static constexpr bool force_row = true;
  static constexpr bool adami_wall_pairs = false;
  static constexpr bool density_from_ghost = false;
  static constexpr bool clips_fluid_tension = false;

  // The wall row's data, fixed for an evaluation.
  struct Row {
    const double *normal_x, *normal_z;  // inward normals of the force-row particles, 0 for completion rows
    double spacing;                     // of the row's particles along the wall
    double wall_viscosity;              // kinematic [m^2/s]
    double still_water_level, still_water_depth;  // for eps(z) of Monaghan & Kos
    double c0, rho0;
    bool is_force_row(std::size_t b) const { return normal_x[b] != 0.0 || normal_z[b] != 0.0; }
  };

  // The acceleration of fluid particle f (velocity uf, wf, height zf, density rhof, sound speed cf) from
  // force-row particle b (velocity ub, wb), r = r_f - r_b: the Monaghan & Kos force along b's normal and the
  // Lo & Shao wall friction, with kernel K.
  template <class K>
  static void force(const Row& row, double m, double h, double eta2, double uf, double wf, double zf, double rhof,
                    double cf, std::size_t b, double ub, double wb, double dx, double dz, double r2, double& fx,
                    double& fz) {
    const double nx = row.normal_x[b], nz = row.normal_z[b];
    const double psi = dx * nx + dz * nz;  // distance from the wall line
    const double tang = dx * nz - dz * nx;  // position along the wall
    const double Rv = monaghan_kos_1999_R(std::abs(psi), h, cf);
    const double Pv = monaghan_kos_1999_P(tang, row.spacing);
    fx = fz = 0.0;
    if (Rv == 0.0 || Pv == 0.0) return;
    const double du = uf - ub, dw = wf - wb;
    const double uperp = du * nx + dw * nz;
    const double push = Rv * Pv * monaghan_kos_1999_eps(zf - row.still_water_level, row.still_water_depth, uperp, row.c0);
    const double F = K::dWdr_over_r(std::sqrt(r2), h);
    const double visc = lo_shao_2002_wall_friction(m, row.wall_viscosity, rhof, row.rho0, F, r2, eta2);
    fx = push * nx + visc * du;
    fz = push * nz + visc * dw;
  }
};

// The one place where a scene's boundary model becomes a policy type: f(DynamicBoundary{}),
// f(MirroredBoundary{}), f(ExtrapolatedBoundary{}) or f(RepulsiveBoundary{}), called outside any particle loop.
template <class F>
decltype(auto) with_boundary_model(BoundaryModelKind b, F&& f) {
  switch (b) {
    case BoundaryModelKind::mdbc: return f(MirroredBoundary{});
    case BoundaryModelKind::extrapolated: return f(ExtrapolatedBoundary{});
    case BoundaryModelKind::repulsive: return f(RepulsiveBoundary{});
    default: return f(DynamicBoundary{});
  }
}

}  // namespace sphflume
