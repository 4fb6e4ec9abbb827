#pragma once
// One cell-linked list with cells of the kernel support (2h). Particles are kept sorted by cell, with cells
// numbered column-major (index = cx * ncz + cz), so the 3x3 stencil of a cell is three contiguous index ranges.
#include <cstdint>
#include <vector>

#include "sphflume/sweep/particles.hpp"

namespace sphflume {

struct NeighbourGrid {
  double x_min = 0.0, z_min = 0.0, cell = 1.0;
  int ncx = 1, ncz = 1;
  std::vector<std::uint32_t> cell_start;  // ncx*ncz + 1 offsets into the particle arrays
  std::vector<std::uint32_t> cell_of;     // cell index of each (sorted) particle

  NeighbourGrid() = default;
  NeighbourGrid(double x_lo, double x_hi, double z_lo, double z_hi, double cell_size);

  int cell_x(double x) const;
  int cell_z(double z) const;
  std::uint32_t cell_index(double x, double z) const { return static_cast<std::uint32_t>(cell_x(x) * ncz + cell_z(z)); }

  // Bin and stably sort the particles (and the `extra` per-particle arrays) by cell. Returns true when the
  // order changed. Particles outside the grid fall into its edge cells (the stability watch catches them).
  bool sort(Particles& p, const std::vector<std::vector<double>*>& extra = {});

  // Heap bytes held by the grid (offsets, per-particle cells and sort buffers).
  std::size_t bytes() const {
    return (cell_start.capacity() + cell_of.capacity() + order_.capacity() + count_.capacity() + fresh_.capacity() +
            next_.capacity()) * sizeof(std::uint32_t) + scratch_.capacity() * sizeof(double);
  }

  // The three contiguous ranges [begin, end) holding the 3x3 stencil around cell (cx, cz).
  struct Range { std::uint32_t begin, end; };
  void stencil(int cx, int cz, Range out[3]) const {
    const int z0 = cz > 0 ? cz - 1 : 0, z1 = cz + 1 < ncz ? cz + 1 : ncz - 1;
    for (int k = 0; k < 3; ++k) {
      const int x = cx - 1 + k;
      if (x < 0 || x >= ncx) { out[k] = {0, 0}; continue; }
      out[k] = {cell_start[x * ncz + z0], cell_start[x * ncz + z1 + 1]};
    }
  }

 private:
  std::vector<std::uint32_t> order_, count_, fresh_, next_;
  std::vector<double> scratch_;
};

}  // namespace sphflume
