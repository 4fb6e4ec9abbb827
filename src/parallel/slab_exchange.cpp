#include "sphflume/parallel/slab_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "sphflume/sweep/particle_record.hpp"

namespace sphflume {

namespace {

constexpr int kTagCount = 1, kTagData = 2;
constexpr int kTagRefresh = 4 * 2 + kTagData;  // swap_with_neighbours' tag scheme, tag 2
constexpr std::size_t kStateFields = 5;  // x, z, u, w, rho

// Const or not: what a refresh sends and what it writes.
template <class Ps>
auto state_fields(Ps& P) {
  return std::array{P.x.data(), P.z.data(), P.u.data(), P.w.data(), P.rho.data()};
}

}  // namespace

SlabExchange::SlabExchange(MPI_Comm comm, Slabs slabs, double halo_width, long balance_every)
    : comm_(comm), slabs_(std::move(slabs)), width_(halo_width), balance_every_(balance_every) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  if (slabs_.count() != ranks_)
    throw std::invalid_argument("slab exchange: " + std::to_string(slabs_.count()) + " slabs for " +
                                std::to_string(ranks_) + " ranks");
  for (int r = 1; r + 1 < ranks_; ++r)
    if (slabs_.right(r) - slabs_.left(r) < width_)
      throw std::invalid_argument("slab exchange: slab " + std::to_string(r) + " is " +
                                  std::to_string(slabs_.right(r) - slabs_.left(r)) + " m wide, under the halo's " +
                                  std::to_string(width_) + " m");
}

void SlabExchange::pack(const Particles& P, const std::vector<std::vector<double>*>& carried,
                        const std::vector<std::size_t>& idx, std::vector<double>& out) const {
  out.clear();
  out.reserve(idx.size() * (kParticleRecordFields + carried.size()));
  for (std::size_t i : idx) append_particle_record(P, i, carried, out);
}

void SlabExchange::swap_with_neighbours(const std::array<std::vector<double>, 2>& out,
                                        std::array<std::vector<double>, 2>& in, int tag) const {
  const double t0 = MPI_Wtime();
  const int nb[2] = {rank_ - 1, rank_ + 1};
  unsigned long long n_out[2] = {out[0].size(), out[1].size()}, n_in[2] = {0, 0};
  MPI_Request req[4];
  int nreq = 0;
  for (int s = 0; s < 2; ++s) {
    if (nb[s] < 0 || nb[s] >= ranks_) continue;
    // one message each way between two neighbours per tag: they match by (source, tag), in order
    MPI_Irecv(&n_in[s], 1, MPI_UNSIGNED_LONG_LONG, nb[s], tag * 4 + kTagCount, comm_, &req[nreq++]);
    MPI_Isend(&n_out[s], 1, MPI_UNSIGNED_LONG_LONG, nb[s], tag * 4 + kTagCount, comm_, &req[nreq++]);
  }
  MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE);
  nreq = 0;
  for (int s = 0; s < 2; ++s) {
    if (nb[s] < 0 || nb[s] >= ranks_) { in[s].clear(); continue; }
    in[s].resize(n_in[s]);
    MPI_Irecv(in[s].data(), static_cast<int>(n_in[s]), MPI_DOUBLE, nb[s], tag * 4 + kTagData, comm_, &req[nreq++]);
    MPI_Isend(out[s].data(), static_cast<int>(n_out[s]), MPI_DOUBLE, nb[s], tag * 4 + kTagData, comm_, &req[nreq++]);
    bytes_sent_ += static_cast<double>(n_out[s] * sizeof(double));
  }
  MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE);
  exchange_seconds_ += MPI_Wtime() - t0;
}

void SlabExchange::drop(Particles& P, const std::vector<std::vector<double>*>& carried, const std::vector<char>& flag) {
  P.erase(flag);
  for (auto* v : carried) erase_flagged(*v, flag);
  erase_flagged(halo_slot_, flag);
  erase_flagged(origin_, flag);
}

void SlabExchange::take_own_part(Particles& P, const std::vector<std::vector<double>*>& carried) {
  halo_slot_.assign(P.size(), -1.0);
  origin_.assign(P.size(), 0.0);
  std::vector<char> other(P.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) other[i] = slabs_.owner(P.x[i]) != rank_;
  drop(P, carried, other);
  migrated_out_ = 0;
  build_halo(P, carried);
}

void SlabExchange::redistribute(Particles& P, const std::vector<std::vector<double>*>& carried) {
  // each owned particle's owner now (-1 for a halo copy); one that crossed a whole slab is every process's
  // error, before anything moves (the step that took it there can still be undone)
  std::vector<int> owner(P.size(), -1);
  std::string jump;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (halo_slot_[i] >= 0.0) continue;
    owner[i] = slabs_.owner(P.x[i]);
    if (jump.empty() && std::abs(owner[i] - rank_) > 1) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "particle id %d at x = %.6g m crossed a whole slab in one step (from process %d to %d)",
                    P.id[i], P.x[i], rank_, owner[i]);
      jump = buf;
    }
  }
  jump = first_text_of_parts(jump);
  if (!jump.empty()) throw std::runtime_error(jump);
  std::vector<char> flag(P.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) flag[i] = owner[i] < 0;
  drop(P, carried, flag);
  erase_flagged(owner, flag);
  std::array<std::vector<std::size_t>, 2> leaving;
  flag.assign(P.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (owner[i] == rank_) continue;
    leaving[owner[i] > rank_].push_back(i);
    flag[i] = 1;
  }
  std::array<std::vector<double>, 2> out, in;
  for (int s = 0; s < 2; ++s) pack(P, carried, leaving[s], out[s]);
  migrated_out_ = leaving[0].size() + leaving[1].size();
  drop(P, carried, flag);
  swap_with_neighbours(out, in, 0);
  for (int s = 0; s < 2; ++s) {
    const std::size_t n = add_particles_from_records(P, in[s], carried);
    halo_slot_.insert(halo_slot_.end(), n, -1.0);
    origin_.insert(origin_.end(), n, 0.0);
  }
  build_halo(P, carried);
}

// The owned particles are all there is when this runs; the neighbours' copies are appended after them.
void SlabExchange::build_halo(Particles& P, const std::vector<std::vector<double>*>& carried) {
  owned_ = P.size();
  stale_ = false;
  for (auto& s : send_) s.clear();
  for (std::size_t i = 0; i < owned_; ++i) {
    const HaloSides h = halo_sides(slabs_, rank_, P.x[i], width_);
    if (h.left) send_[0].push_back(i);
    if (h.right) send_[1].push_back(i);
  }
  std::array<std::vector<double>, 2> out, in;
  for (int s = 0; s < 2; ++s) pack(P, carried, send_[s], out[s]);
  swap_with_neighbours(out, in, 1);
  double slot = 0.0;
  for (int s = 0; s < 2; ++s) {
    received_[s] = add_particles_from_records(P, in[s], carried);
    for (std::size_t k = 0; k < received_[s]; ++k) halo_slot_.push_back(slot++);
  }
  origin_.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) origin_[i] = static_cast<double>(i);
  P.resize_work_arrays();
  sorted();
}

void SlabExchange::erase(const std::vector<char>& drop) {
  std::size_t gone = 0;
  for (std::size_t i = 0; i < drop.size(); ++i) gone += drop[i] && halo_slot_[i] < 0.0;
  erase_flagged(halo_slot_, drop);
  erase_flagged(origin_, drop);
  for (std::size_t i = 0; i < origin_.size(); ++i) origin_[i] = static_cast<double>(i);
  owned_ -= gone;
  stale_ = true;
}

void SlabExchange::sorted() {
  const std::size_t n = origin_.size();
  if (stale_) {  // the send lists name particles that have left: the next rebuild makes them anew
    for (std::size_t j = 0; j < n; ++j) origin_[j] = static_cast<double>(j);
    return;
  }
  std::vector<std::size_t> now_at(n);
  slot_index_.assign(received_[0] + received_[1], 0);
  for (std::size_t j = 0; j < n; ++j) {
    now_at[static_cast<std::size_t>(origin_[j])] = j;
    if (halo_slot_[j] >= 0.0) slot_index_[static_cast<std::size_t>(halo_slot_[j])] = j;
  }
  for (auto& s : send_)
    for (auto& i : s) i = now_at[i];
  for (std::size_t j = 0; j < n; ++j) origin_[j] = static_cast<double>(j);
}

SlabExchange::~SlabExchange() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) complete_refresh_sends();
}

void SlabExchange::complete_refresh_sends() {
  const double t0 = MPI_Wtime();
  MPI_Waitall(2, refresh_send_.data(), MPI_STATUSES_IGNORE);
  exchange_seconds_ += MPI_Wtime() - t0;
}

// The refresh's sizes are the rebuild's: one message each way per neighbour, no counts first.
void SlabExchange::begin_halo_refresh(const Particles& P, const std::vector<std::vector<double>*>& fields) {
  if (stale_) throw std::logic_error("halo refresh on rank " + std::to_string(rank_) + " after particles left the run");
  if (refresh_begun_) throw std::logic_error("halo refresh begun twice on rank " + std::to_string(rank_));
  complete_refresh_sends();
  const double t0 = MPI_Wtime();
  refresh_begun_ = true;
  const std::size_t stride = kStateFields + fields.size();
  const auto state = state_fields(P);
  const int nb[2] = {rank_ - 1, rank_ + 1};
  for (int s = 0; s < 2; ++s) {
    if (nb[s] < 0 || nb[s] >= ranks_) continue;
    auto& out = refresh_out_[s];
    out.clear();
    out.reserve(send_[s].size() * stride);
    for (std::size_t i : send_[s]) {
      for (const double* f : state) out.push_back(f[i]);
      for (const auto* v : fields) out.push_back((*v)[i]);
    }
    // one more than expected: a longer message arrives whole and is reported below, not cut off by MPI
    refresh_in_[s].resize(received_[s] * stride + 1);
    MPI_Irecv(refresh_in_[s].data(), static_cast<int>(refresh_in_[s].size()), MPI_DOUBLE, nb[s], kTagRefresh, comm_,
              &refresh_receive_[s]);
    MPI_Isend(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, nb[s], kTagRefresh, comm_, &refresh_send_[s]);
    bytes_sent_ += static_cast<double>(out.size() * sizeof(double));
  }
  exchange_seconds_ += MPI_Wtime() - t0;
}

void SlabExchange::finish_halo_refresh(Particles& P, const std::vector<std::vector<double>*>& fields) {
  if (!refresh_begun_) throw std::logic_error("halo refresh finished on rank " + std::to_string(rank_) + " before it began");
  const double t0 = MPI_Wtime();
  const bool neighbour[2] = {rank_ > 0, rank_ + 1 < ranks_};
  std::array<MPI_Status, 2> status;
  MPI_Waitall(2, refresh_receive_.data(), status.data());
  refresh_begun_ = false;
  const std::size_t stride = kStateFields + fields.size();
  const auto state = state_fields(P);
  std::size_t slot = 0;
  for (int s = 0; s < 2; ++s) {
    if (!neighbour[s]) continue;
    int got = 0;
    MPI_Get_count(&status[static_cast<std::size_t>(s)], MPI_DOUBLE, &got);
    if (static_cast<std::size_t>(got) != received_[s] * stride)
      throw std::logic_error("halo refresh: rank " + std::to_string(rank_) + " expected " + std::to_string(received_[s]) +
                             " copies, got " + std::to_string(static_cast<double>(got) / static_cast<double>(stride)));
    for (std::size_t k = 0; k < received_[s]; ++k, ++slot) {
      const std::size_t j = slot_index_[slot];
      const double* rec = &refresh_in_[s][k * stride];
      for (std::size_t f = 0; f < kStateFields; ++f) state[f][j] = rec[f];
      for (std::size_t f = 0; f < fields.size(); ++f) (*fields[f])[j] = rec[kStateFields + f];
    }
  }
  exchange_seconds_ += MPI_Wtime() - t0;
}

void SlabExchange::balance(const Particles& P, const std::vector<double>& work) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (owns(i)) { lo = std::min(lo, P.x[i]); hi = std::max(hi, P.x[i]); }
  lo = min_over_parts(lo);
  hi = max_over_parts(hi);
  const double w = width_ / 3.0;
  std::vector<double> hist(static_cast<std::size_t>(std::floor((hi - lo) / w)) + 1, 0.0);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (owns(i)) hist[static_cast<std::size_t>((P.x[i] - lo) / w)] += work[i];
  sum_over_parts(hist);
  slabs_ = rebalanced_slabs(slabs_, hist, lo, w, width_);
}

double SlabExchange::min_over_parts(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return r;
}

double SlabExchange::max_over_parts(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return r;
}

void SlabExchange::sum_over_parts(std::vector<double>& v) const {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm_);
}

std::string SlabExchange::first_text_of_parts(const std::string& mine) const {
  int first = mine.empty() ? ranks_ : rank_;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm_);
  if (first == ranks_) return {};
  int n = static_cast<int>(mine.size());
  MPI_Bcast(&n, 1, MPI_INT, first, comm_);
  std::string text = rank_ == first ? mine : std::string(static_cast<std::size_t>(n), ' ');
  MPI_Bcast(text.data(), n, MPI_CHAR, first, comm_);
  return text;
}

std::vector<double> SlabExchange::gather_on_first(const std::vector<double>& mine) const {
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(rank_ == 0 ? ranks_ : 0), offsets(counts.size());
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  std::vector<double> all;
  if (rank_ == 0) {
    for (int r = 1; r < ranks_; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    all.resize(static_cast<std::size_t>(offsets.back() + counts.back()));
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, comm_);
  return all;
}

}  // namespace sphflume
