#pragma once
// The MPI side of a run shared among processes: each rank owns the particles of one slab along the flume
// (parallel/slabs.hpp) and holds a halo of copies of its neighbours' particles within halo_width of its cuts.
// Between steps the particles that crossed a cut migrate to their new owner and the halo is built anew;
// within a step the halo copies take their owners' state (solver/particle_domain.hpp says when). Messages go
// to the two neighbouring ranks only, nonblocking, both directions at once.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <mpi.h>

#include "sphflume/parallel/slabs.hpp"
#include "sphflume/solver/particle_domain.hpp"

namespace sphflume {

class SlabExchange final : public ParticleDomain {
 public:
  // `comm` is used, not owned; every rank passes the same slabs, width and balance interval (steps; 0: the
  // cuts never move).
  SlabExchange(MPI_Comm comm, Slabs slabs, double halo_width, long balance_every = 0);
  ~SlabExchange() override;
  SlabExchange(const SlabExchange&) = delete;
  SlabExchange& operator=(const SlabExchange&) = delete;

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  const Slabs& slabs() const { return slabs_; }

  void take_own_part(Particles& P, const std::vector<std::vector<double>*>& carried) override;
  void redistribute(Particles& P, const std::vector<std::vector<double>*>& carried) override;
  std::vector<std::vector<double>*> sorted_arrays() override { return {&halo_slot_, &origin_}; }
  void sorted() override;
  void begin_halo_refresh(const Particles& P, const std::vector<std::vector<double>*>& fields) override;
  void finish_halo_refresh(Particles& P, const std::vector<std::vector<double>*>& fields) override;
  void erase(const std::vector<char>& drop) override;
  long balance_every() const override { return balance_every_; }
  // The work summed in bins of a third of the halo's width along the whole flume, and the cuts moved towards
  // equal shares of it (parallel/slabs.hpp rebalanced_slabs).
  void balance(const Particles& P, const std::vector<double>& work) override;
  bool owns(std::size_t i) const override { return halo_slot_[i] < 0.0; }
  int part() const override { return rank_; }
  bool holds(double x) const override { return slabs_.owner(x) == rank_; }
  double min_over_parts(double v) const override;
  double max_over_parts(double v) const override;
  void sum_over_parts(std::vector<double>& v) const override;
  std::string first_text_of_parts(const std::string& mine) const override;
  std::vector<double> gather_on_first(const std::vector<double>& mine) const override;

  // Counts of the last redistribution, for the tests and the scaling figures.
  std::size_t owned() const { return owned_; }
  std::size_t halo() const { return halo_slot_.size() - owned_; }
  std::size_t migrated_out() const { return migrated_out_; }
  // Wall seconds this rank has spent in the exchanges' messages (waiting for its neighbours included; not the
  // work done while a halo refresh travels), and the bytes it has sent: the figures the scaling model takes
  // (docs/parallel.md).
  double exchange_seconds() const { return exchange_seconds_; }
  double bytes_sent() const { return bytes_sent_; }

 private:
  // The particles `idx` as records (sweep/particle_record.hpp) with `carried`.
  void pack(const Particles& P, const std::vector<std::vector<double>*>& carried, const std::vector<std::size_t>& idx,
            std::vector<double>& out) const;
  // Send `out[side]` to the left (0) and right (1) neighbour and receive theirs into `in[side]`.
  void swap_with_neighbours(const std::array<std::vector<double>, 2>& out, std::array<std::vector<double>, 2>& in,
                            int tag) const;
  void drop(Particles& P, const std::vector<std::vector<double>*>& carried, const std::vector<char>& flag);
  void build_halo(Particles& P, const std::vector<std::vector<double>*>& carried);

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  Slabs slabs_;
  double width_;
  long balance_every_;
  // Per particle, carried through the sorts: for a halo copy the slot it was received in (left neighbour's
  // copies first), -1 for an owned particle; the index before the sort (to follow the send lists through it).
  std::vector<double> halo_slot_, origin_;
  std::array<std::vector<std::size_t>, 2> send_;  // indices of the owned particles each neighbour sees
  std::vector<std::size_t> slot_index_;           // where each received halo slot sits now
  std::array<std::size_t, 2> received_{0, 0};
  std::size_t owned_ = 0, migrated_out_ = 0;
  bool stale_ = false;  // particles left since the halo's rebuild: no refresh until the next one
  // A halo refresh on its way (begin_halo_refresh to finish_halo_refresh): its messages' buffers and requests
  // to the left (0) and right (1) neighbour. finish waits for the receives only: a send completes when the
  // neighbour takes it, which it may do only once its own interior is evaluated, so the sends are waited for
  // at the next refresh's begin (their buffers are then refilled) or at the end.
  std::array<std::vector<double>, 2> refresh_out_, refresh_in_;
  std::array<MPI_Request, 2> refresh_send_{MPI_REQUEST_NULL, MPI_REQUEST_NULL};
  std::array<MPI_Request, 2> refresh_receive_{MPI_REQUEST_NULL, MPI_REQUEST_NULL};
  bool refresh_begun_ = false;
  void complete_refresh_sends();
  mutable double exchange_seconds_ = 0.0, bytes_sent_ = 0.0;
};

}  // namespace sphflume
