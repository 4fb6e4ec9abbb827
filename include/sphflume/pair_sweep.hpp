#pragma once
// Every pair of particles within the kernel support, each visited once and both particles updated by the
// visitor (half stencil: the rest of its own cell, the cell above, and the three cells of the next column).
// Threads work on blocks of cell columns in two colours: a block writes only to its own columns and the
// first column of the next block, which has the other colour, so no two threads write to one particle and
// no atomics are needed. The block partition depends only on the particle distribution and the thread count,
// so results are deterministic for a given thread count.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "sphflume/neighbour_grid.hpp"
#include "sphflume/particles.hpp"

namespace sphflume {

// Column blocks with about equal particle counts: 2 per thread, so that each colour has one per thread.
inline std::vector<int> column_blocks(const NeighbourGrid& g, int threads) {
  const int nb = std::min(2 * threads, g.ncx);
  std::vector<int> edges{0};
  if (nb <= 1) { edges.push_back(g.ncx); return edges; }
  const double total = g.cell_start.back();
  for (int cx = 1; cx < g.ncx && static_cast<int>(edges.size()) < nb; ++cx) {
    const double before = g.cell_start[static_cast<std::size_t>(cx) * g.ncz];
    if (before >= total * static_cast<double>(edges.size()) / nb) edges.push_back(cx);
  }
  edges.push_back(g.ncx);
  if ((edges.size() - 1) % 2) edges.insert(edges.end() - 1, g.ncx);  // an even count; the extra block is empty
  return edges;
}

// Visits i's neighbours among the particles [begin, end) with r_ij = r_i - r_j closer than sqrt(support2).
// The candidates inside the support are listed first, without a branch: in a disordered cloud "inside or
// not" is a coin toss for a third of the candidates. Inlined by force: the accumulator `a` must stay in
// registers across the runs of one particle (a call would put it in memory: 10-15% slower, measured).
template <class Visitor, class Acc>
[[gnu::always_inline]] inline void visit_run(Visitor& v, Acc& a, std::uint32_t i, const double* px, const double* pz, std::uint32_t begin,
               std::uint32_t end, double support2) {
  constexpr std::uint32_t kChunk = 64;
  std::uint32_t inside[kChunk];
  const double xi = px[i], zi = pz[i];
  for (std::uint32_t c0 = begin; c0 < end; c0 += kChunk) {
    const std::uint32_t c1 = std::min(end, c0 + kChunk);
    std::uint32_t n = 0;
    for (std::uint32_t j = c0; j < c1; ++j) {
      const double dx = xi - px[j], dz = zi - pz[j];
      const double r2 = dx * dx + dz * dz;
      inside[n] = j;
      n += static_cast<std::uint32_t>(r2 < support2) & static_cast<std::uint32_t>(r2 > 0.0);
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t j = inside[k];
      const double dx = xi - px[j], dz = zi - pz[j];
      v.pair(a, i, j, dx, dz, dx * dx + dz * dz);
    }
  }
}

// The same for a visitor that takes its pairs in blocks (`kBlocks`): the candidates of both runs of i
// inside the support, none of two walls, listed with their separations and the fluid flag of j, and handed
// over 64 at most at a time. One list for both runs: the vectorised block loop wants long blocks.
template <class Visitor, class Acc>
[[gnu::always_inline]] inline void visit_runs_in_blocks(Visitor& v, Acc& a, std::uint32_t i, const double* px,
                                                         const double* pz, const std::uint32_t (&runs)[2][2],
                                                         double support2) {
  constexpr std::uint32_t kBlock = 64;
  std::uint32_t inside[kBlock];
  double fjs[kBlock], dxs[kBlock], dzs[kBlock], r2s[kBlock];
  const double xi = px[i], zi = pz[i];
  const bool fluid_i = v.is_fluid(i);
  std::uint32_t n = 0;
  for (const auto& run : runs)
    for (std::uint32_t j = run[0]; j < run[1]; ++j) {
      const double dx = xi - px[j], dz = zi - pz[j];
      const double r2 = dx * dx + dz * dz;
      const bool fluid_j = v.is_fluid(j);
      inside[n] = j; fjs[n] = fluid_j ? 1.0 : 0.0; dxs[n] = dx; dzs[n] = dz; r2s[n] = r2;
      n += static_cast<std::uint32_t>(r2 < support2) & static_cast<std::uint32_t>(r2 > 0.0) &
           static_cast<std::uint32_t>(fluid_i | fluid_j);
      if (n == kBlock) {
        v.pair_block(a, inside, fjs, dxs, dzs, r2s, n);
        n = 0;
      }
    }
  if (n) v.pair_block(a, inside, fjs, dxs, dzs, r2s, n);
}

// For each particle i and the run of its later neighbours j closer than sqrt(support2), with r_ij = r_i - r_j:
//   auto a = v.open(i);  v.pair(a, i, j, dx, dz, r2) ...;  v.close(a, i);
// The visitor keeps i's sums in `a` (registers) and writes j's directly; j never equals i within a run.
// Each thread works on its own copy of the visitor: the copy's constants are locals the compiler can keep
// in registers, since no array store can alias them. With `blocks` a visitor that has kBlocks gets i's pairs
// as blocks (visit_runs_in_blocks, v.pair_block) instead.
template <class Visitor>
void sweep_pairs(const Particles& P, const NeighbourGrid& g, double support2, const Visitor& prototype,
                 bool blocks = false) {
  const double* const px = P.x.data();
  const double* const pz = P.z.data();
  const std::vector<int> edges = column_blocks(g, omp_get_max_threads());
  const int nblocks = static_cast<int>(edges.size()) - 1;
  const int ncz = g.ncz;
#pragma omp parallel
  {
    Visitor v = prototype;
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp for schedule(dynamic, 1)
      for (int b = colour; b < nblocks; b += 2)
        for (int cx = edges[b]; cx < edges[b + 1]; ++cx)
          for (int cz = 0; cz < ncz; ++cz) {
            const std::size_t c = static_cast<std::size_t>(cx) * ncz + cz;
            const std::uint32_t own_end = g.cell_start[c + (cz + 1 < ncz ? 2 : 1)];  // this cell and the one above
            std::uint32_t right_begin = 0, right_end = 0;
            if (cx + 1 < g.ncx) {
              const std::size_t r0 = static_cast<std::size_t>(cx + 1) * ncz + (cz > 0 ? cz - 1 : 0);
              const std::size_t r1 = static_cast<std::size_t>(cx + 1) * ncz + (cz + 1 < ncz ? cz + 1 : ncz - 1);
              right_begin = g.cell_start[r0];
              right_end = g.cell_start[r1 + 1];
            }
            for (std::uint32_t i = g.cell_start[c]; i < g.cell_start[c + 1]; ++i) {
              auto a = v.open(i);
              if constexpr (Visitor::kBlocks) {
                if (blocks) {
                  const std::uint32_t runs[2][2] = {{i + 1, own_end}, {right_begin, right_end}};
                  visit_runs_in_blocks(v, a, i, px, pz, runs, support2);
                  v.close(a, i);
                  continue;
                }
              }
              visit_run(v, a, i, px, pz, i + 1, own_end, support2);
              visit_run(v, a, i, px, pz, right_begin, right_end, support2);
              v.close(a, i);
            }
          }
    }
  }
}

}  // namespace sphflume
