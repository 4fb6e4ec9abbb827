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

#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/sweep/support_list.hpp"

namespace sphflume {

// Column blocks of the columns [first, last) with about equal particle counts: 2 per thread, so that each
// colour has one per thread.
inline std::vector<int> column_blocks(const NeighbourGrid& g, int threads, int first, int last) {
  const int nb = std::min(2 * threads, last - first);
  std::vector<int> edges{first};
  if (nb <= 1) { edges.push_back(last); return edges; }
  const double start = g.cell_start[static_cast<std::size_t>(first) * g.ncz];
  const double total = g.cell_start[static_cast<std::size_t>(last) * g.ncz] - start;
  for (int cx = first + 1; cx < last && static_cast<int>(edges.size()) < nb; ++cx) {
    const double before = g.cell_start[static_cast<std::size_t>(cx) * g.ncz] - start;
    if (before >= total * static_cast<double>(edges.size()) / nb) edges.push_back(cx);
  }
  edges.push_back(last);
  if ((edges.size() - 1) % 2) edges.insert(edges.end() - 1, last);  // an even count; the extra block is empty
  return edges;
}

// Visits i's neighbours in both runs (the candidates within the support, none of two walls:
// sphflume/support_list.hpp) one pair at a time, or, for a visitor that takes its pairs in blocks
// (`kBlocks`), 64 at most at a time: the vectorised block loop wants long blocks. Inlined by force: the
// accumulator `a` must stay in registers across the runs of one particle (a call would put it in memory:
// 10-15% slower, measured).
template <bool kInBlocks, class Visitor, class Acc>
[[gnu::always_inline]] inline void visit_runs(Visitor& v, Acc& a, std::uint32_t i, const double* px, const double* pz,
                                              const Kind* kind, const std::uint32_t (&runs)[2][2], double support2) {
  constexpr std::uint32_t kBlock = 64;
  std::uint32_t js[kBlock];
  double fjs[kBlock], dxs[kBlock], dzs[kBlock], r2s[kBlock];
  const SupportList list{js, fjs, dxs, dzs, r2s};
  list_within_support<kBlock>(list, runs, px, pz, kind, i, support2, [&](std::uint32_t n) __attribute__((always_inline)) {
    if constexpr (kInBlocks) {
      v.pair_block(a, js, fjs, dxs, dzs, r2s, n);
    } else {
      for (std::uint32_t k = 0; k < n; ++k) v.pair(a, i, js[k], dxs[k], dzs[k], r2s[k]);
    }
  });
}

// For each particle i and the run of its later neighbours j closer than sqrt(support2), with r_ij = r_i - r_j:
//   auto a = v.open(i);  v.pair(a, i, j, dx, dz, r2) ...;  v.close(a, i);
// The visitor keeps i's sums in `a` (registers) and writes j's directly; j never equals i within a run.
// Each thread works on its own copy of the visitor: the copy's constants are locals the compiler can keep
// in registers, since no array store can alias them. With `blocks` a visitor that has kBlocks gets i's pairs
// as blocks (v.pair_block) instead. The sweep may cover the pairs of the cell columns [first, last) only (last
// < 0: to the grid's end); the pairs of column cx are those of its particles with the next column's too.
template <class Visitor>
void sweep_pairs(const Particles& P, const NeighbourGrid& g, double support2, const Visitor& prototype,
                 bool blocks = false, int first = 0, int last = -1) {
  const double* const px = P.x.data();
  const double* const pz = P.z.data();
  const Kind* const kind = P.kind.data();
  const std::vector<int> edges = column_blocks(g, omp_get_max_threads(), first, last < 0 ? g.ncx : last);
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
              const std::uint32_t runs[2][2] = {{i + 1, own_end}, {right_begin, right_end}};
              if constexpr (Visitor::kBlocks) {
                if (blocks) {
                  visit_runs<true>(v, a, i, px, pz, kind, runs, support2);
                  v.close(a, i);
                  continue;
                }
              }
              visit_runs<false>(v, a, i, px, pz, kind, runs, support2);
              v.close(a, i);
            }
          }
    }
  }
}

}  // namespace sphflume
