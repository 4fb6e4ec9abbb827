#pragma once
// The part of the flume one process steps when the flume is shared among processes (the MPI slabs of
// parallel/slab_exchange.hpp). The integrator steps its own particles and a halo: copies of the particles of
// the neighbouring parts within reach of its own, which only serve as neighbours. The domain keeps the halo
// up to date; the integrator tells it when. No MPI here: the solver sees only this interface, and a run in
// one process has no domain at all.
#include <cstddef>
#include <vector>

#include "sphflume/sweep/particles.hpp"

namespace sphflume {

class ParticleDomain {
 public:
  virtual ~ParticleDomain() = default;

  // The run's start: every process built the whole flume (the same particles in the same order) and keeps
  // its own part and the halo. Collective.
  virtual void take_own_part(Particles& P, const std::vector<std::vector<double>*>& carried) = 0;
  // Between two steps: the particles that have left this part go to their new owner with the per-particle
  // arrays in `carried` (same order in every process), arrivals join, and the halo is built anew. Collective.
  virtual void redistribute(Particles& P, const std::vector<std::vector<double>*>& carried) = 0;
  // The per-particle arrays of the domain's own that the cell sort must carry, and the sort's end: the
  // domain finds its particles in the new order.
  virtual std::vector<std::vector<double>*> sorted_arrays() = 0;
  virtual void sorted() = 0;
  // Within a step: the halo copies take their owners' current x, z, u, w, rho and the arrays in `fields`
  // (what evolves beside them).
  // Collective.
  virtual void refresh_halo(Particles& P, const std::vector<std::vector<double>*>& fields) = 0;
  // Whether particle i (in the current order) is this part's own, not a halo copy.
  virtual bool owns(std::size_t i) const = 0;
  // Over every part: the smallest and the largest of each part's value. Collective.
  virtual double min_over_parts(double v) const = 0;
  virtual double max_over_parts(double v) const = 0;
};

}  // namespace sphflume
