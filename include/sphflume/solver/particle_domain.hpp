#pragma once
// The part of the flume one process steps when the flume is shared among processes (the MPI slabs of
// parallel/slab_exchange.hpp). The integrator steps its own particles and a halo: copies of the particles of
// the neighbouring parts within reach of its own, which only serve as neighbours. The domain keeps the halo
// up to date; the integrator tells it when. No MPI here: the solver sees only this interface, and a run in
// one process has no domain at all.
#include <cstddef>
#include <string>
#include <vector>

#include "sphflume/sweep/particles.hpp"

namespace sphflume {

class ParticleDomain {
 public:
  virtual ~ParticleDomain() = default;

  // The run's start: every process built the whole flume (the same particles in the same order) and keeps
  // its own part and the halo. Collective.
  virtual void take_own_part(Particles& P, const std::vector<std::vector<double>*>& carried) = 0;
  // At a step's start: the particles that have left this part go to their new owner with the per-particle
  // arrays in `carried` (same order in every process), arrivals join, and the halo is built anew. A particle
  // that crossed a whole part is every process's std::runtime_error, thrown before anything moves. Collective.
  virtual void redistribute(Particles& P, const std::vector<std::vector<double>*>& carried) = 0;
  // The per-particle arrays of the domain's own that the cell sort must carry, and the sort's end: the
  // domain finds its particles in the new order.
  virtual std::vector<std::vector<double>*> sorted_arrays() = 0;
  virtual void sorted() = 0;
  // Within a step and at its end: the halo copies take their owners' current x, z, u, w, rho and the arrays
  // in `fields` (what evolves beside them). Collective. In two halves, so that work that reads no halo copy
  // can go on while the messages travel: begin sends the owned particles' state (which must not change
  // until finish), finish waits for the neighbours' and writes it into the copies.
  virtual void begin_halo_refresh(const Particles& P, const std::vector<std::vector<double>*>& fields) = 0;
  virtual void finish_halo_refresh(Particles& P, const std::vector<std::vector<double>*>& fields) = 0;
  void refresh_halo(Particles& P, const std::vector<std::vector<double>*>& fields) {
    begin_halo_refresh(P, fields);
    finish_halo_refresh(P, fields);
  }
  // Owned particles leave the run (one flag per particle, in the current order): the domain drops them
  // from its own arrays; the neighbours' copies of them go with the next step's rebuild.
  virtual void erase(const std::vector<char>& drop) = 0;
  // Load balance: every balance_every() steps (0: never) the integrator gives each particle's share of the
  // work (its pair candidates; 0 for a halo copy) and the domain moves its cuts before the step's migration.
  // Collective.
  virtual long balance_every() const = 0;
  virtual void balance(const Particles& P, const std::vector<double>& work) = 0;
  // Whether particle i (in the current order) is this part's own, not a halo copy.
  virtual bool owns(std::size_t i) const = 0;
  // This part's number (0 is the one that writes the run's files), and whether position x lies in its slab
  // (a probe there sees all its neighbours: the owned particles and the halo).
  virtual int part() const = 0;
  virtual bool holds(double x) const = 0;
  // Over every part, on every part: the smallest and the largest of each part's value, the element-wise sum
  // of each part's values, the text of the lowest-numbered part whose text is not empty. Collective.
  virtual double min_over_parts(double v) const = 0;
  virtual double max_over_parts(double v) const = 0;
  virtual void sum_over_parts(std::vector<double>& v) const = 0;
  virtual std::string first_text_of_parts(const std::string& mine) const = 0;
  // Every part's values one after another in part order, on part 0 (empty on the others). Collective.
  virtual std::vector<double> gather_on_first(const std::vector<double>& mine) const = 0;
};

}  // namespace sphflume
