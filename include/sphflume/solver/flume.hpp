#pragma once
// Builds the particle set of a scene: the fluid lattice over the bed with hydrostatic density, and the
// boundary particles of the chosen model along the end walls and the bed.
#include <vector>

#include "sphflume/kern/eos.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

// Bed elevation tabulated at a fine uniform spacing: O(1) look-ups for the stability watch.
struct BedTable {
  double x0 = 0.0, step = 1.0;
  std::vector<double> z;
  explicit BedTable(const Tank& t = {}, double spacing = 0.01);
  double at(double x) const;
};

struct Flume {
  Particles particles;
  // Repulsive model: the inward wall normal of each force-row particle, zero for fluid and for the
  // kernel-completion rows. mDBC: each wall particle's offset to its ghost node, twice its vector to the wall
  // surface, zero for fluid. Empty with the dynamic and extrapolated models.
  std::vector<double> normal_x, normal_z;
  double wall_spacing = 0.0;  // spacing of repulsive wall particles along the wall
  double wall_offset = 0.0;   // how far the repulsive wall row stands behind the bed surface
  TaitEos eos;
};

TaitEos scene_eos(const FlumeParameters& s);
Flume build_flume(const FlumeParameters& s);

// Vertical spacing of the fluid lattice: dx adjusted so a whole number of rows fills the depth to the level.
double fill_row_spacing(const FlumeParameters& s);

// Distance from a repulsive wall at which the first fluid row of a hydrostatic lattice is in equilibrium
// (wall force = pressure force of the truncated kernel + weight): for the bed at the scene's deepest point,
// or for a vertical end wall.
// Used for the force-only wall (boundary.layers = 0).
double repulsive_equilibrium_standoff(const FlumeParameters& s, bool vertical_wall);

// How far the repulsive force row stands behind the wall surface: 2h - dx/2 with kernel-completion rows (the
// wall force is zero at rest), the equilibrium stand-off less dx/2 for the force-only wall.
double repulsive_row_offset(const FlumeParameters& s, bool vertical_wall);

}  // namespace sphflume
