#pragma once
// The flume cut into slabs along x, one for each process (rank) of an MPI run: where the cuts lie, which slab
// owns a position, and which of a slab's particles its neighbours must see (the halo band). Pure functions of
// positions, without MPI: the exchange (parallel/slab_exchange.hpp) and its tests share them.
#include <cstddef>
#include <vector>

namespace sphflume {

struct Slabs {
  // The cuts between slabs, increasing: slab r holds cuts[r-1] <= x < cuts[r], the first slab everything
  // left of cuts[0] and the last everything from cuts.back() on. N slabs have N - 1 cuts.
  std::vector<double> cuts;

  int count() const { return static_cast<int>(cuts.size()) + 1; }
  int owner(double x) const;
  // The slab's extent; -inf / +inf at the flume's ends.
  double left(int r) const;
  double right(int r) const;
};

// Cuts that give each of `ranks` slabs an equal share of the weights (one per particle, at positions x; a
// particle's weight is its share of the work, e.g. 1 or its pair count), each cut halfway between two
// neighbouring particles. Throws std::invalid_argument when a slab would be narrower than `min_width`
// (its halo would then reach past its neighbours), naming the widths.
Slabs balanced_slabs(const std::vector<double>& x, const std::vector<double>& weight, int ranks, double min_width);

// Load balance during a run: the work along the flume as a histogram (work[b] in [x0 + b w, x0 + (b + 1) w),
// summed over every process), and the cuts that share it equally, each on a bin edge. Each cut moves from
// where it is by at most half the width of either slab beside it, so no particle is more than one slab from
// its new owner, and none leaves a slab narrower than `min_width` (such a cut stays where it was).
Slabs rebalanced_slabs(const Slabs& now, const std::vector<double>& work, double x0, double w, double min_width);

// Which neighbours must see a particle of slab r at x as part of their halo: within `width` of the slab's
// left cut (slab r - 1) and of its right cut (slab r + 1). Slabs are wider than the halo, so no particle is
// seen further than its next neighbours.
struct HaloSides {
  bool left = false, right = false;
};
HaloSides halo_sides(const Slabs& s, int r, double x, double width);

// The halo's width for a kernel of support radius `support` (2h): the pair terms reach one support; the
// quantities built on neighbours' sums (an extrapolated wall's pressure, the surface normals of shifting and
// the shift's density update, the velocity gradients of the viscous stresses) reach three, and the particles
// move between two exchanges by less than `margin`.
inline double halo_width(double support, double margin) { return 3.0 * support + margin; }

}  // namespace sphflume
