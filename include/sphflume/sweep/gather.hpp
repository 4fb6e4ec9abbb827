#pragma once
// The one neighbour gather: every fluid particle j (or every particle, walls included) within sqrt(support2)
// of a point (x, z), visited in storage order over the 3x3 cells around a given cell of the grid, as
// f(j, dx, dz, r2) with (dx, dz) = (x, z) - r_j. The rates pass (wall pressure from the fluid), the shifting
// (surface and wall normals, the shift's density change) and the probes use it; the pair sweep
// (pair_sweep.hpp) is the symmetric loop over all pairs.
#include <cstdint>

#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"

namespace sphflume {

// Every particle (FluidOnly: every fluid particle) within sqrt(support2) of (x, z), over the 3x3 cells around
// cell (cx, cz).
template <bool FluidOnly, class F>
void for_each_particle_near(const Particles& P, const NeighbourGrid& g, int cx, int cz, double x, double z,
                            double support2, F&& f) {
  NeighbourGrid::Range r[3];
  g.stencil(cx, cz, r);
  for (const auto& rg : r)
    for (std::uint32_t j = rg.begin; j < rg.end; ++j) {
      if (FluidOnly && P.kind[j] != Kind::fluid) continue;
      const double dx = x - P.x[j], dz = z - P.z[j], r2 = dx * dx + dz * dz;
      if (r2 >= support2) continue;
      f(j, dx, dz, r2);
    }
}

template <class F>
void for_each_fluid_neighbour(const Particles& P, const NeighbourGrid& g, int cx, int cz, double x, double z,
                              double support2, F&& f) {
  for_each_particle_near<true>(P, g, cx, cz, x, z, support2, f);
}

// Around particle i, in the cell the last sort gave it (particles move between sorts: the grid's cells are
// those of the sort, and their 3x3 stencil still covers the support).
template <class F>
void for_each_fluid_neighbour_of(const Particles& P, const NeighbourGrid& g, std::size_t i, double support2, F&& f) {
  const int c = static_cast<int>(g.cell_of[i]);
  for_each_fluid_neighbour(P, g, c / g.ncz, c % g.ncz, P.x[i], P.z[i], support2, f);
}

// Every particle, fluid or wall, within the support of particle i (i itself included, at r2 = 0).
template <class F>
void for_each_neighbour_of(const Particles& P, const NeighbourGrid& g, std::size_t i, double support2, F&& f) {
  const int c = static_cast<int>(g.cell_of[i]);
  for_each_particle_near<false>(P, g, c / g.ncz, c % g.ncz, P.x[i], P.z[i], support2, f);
}

}  // namespace sphflume
