// Strong scaling of a run shared among MPI ranks: the regular-slope preset (cases/regular_slope.toml: 22.5 m,
// the 1:20 slope from 1.82 m, 0.70 m of water, its numerics) still, its paddle at rest, stepped for a fixed
// number of steps by every rank of this mpiexec, each on OMP_NUM_THREADS threads, the cuts balanced as in
// a run. Prints one JSON line from rank 0: ranks, threads, particles, steps, wall seconds,
// particle-steps/s, and per rank the owned and halo particles, the seconds spent in the exchange and the
// bytes sent, and the share of the owned particles whose pairs are evaluated while the half step's halo
// refresh travels (0 with `overlap` 0: the refresh waited for first). bench/mpi_scaling.sh runs it as 1 x 1,
// 1 x 2 and 2 x 1 (with and without the overlap) and prints the efficiencies.
// Usage: mpiexec -n N mpi_scaling [dx] [steps] [overlap: 1 or 0]
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <mpi.h>
#include <omp.h>

#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/parallel/process_group.hpp"
#include "sphflume/parallel/slab_exchange.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/solver/integrator.hpp"

namespace {
std::vector<double> gathered(double v, int ranks) {
  std::vector<double> all(ranks);
  MPI_Gather(&v, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

std::string json_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + std::to_string(v[k]);
  return s + "]";
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const std::string dx = argc > 1 ? argv[1] : "0.006";  // about 190,000 particles
  const long steps = argc > 2 ? std::stol(argv[2]) : 100;
  const bool overlap = argc > 3 ? std::string(argv[3]) != "0" : true;
  const auto ls = sphflume::load_flume_scene(std::string(SPHFLUME_SOURCE_DIR) + "/cases/regular_slope.toml",
                                             {"particles.dx=" + dx});
  const sphflume::Scene& s = ls.scene;
  sphflume::Integrator it(s, sphflume::build_flume(s));
  const double total = static_cast<double>(it.particles().size());
  const double width = sphflume::halo_width(2.0 * s.numerics.h, s.numerics.dx);
  const auto& P = it.particles();
  sphflume::SlabExchange ex(MPI_COMM_WORLD,
                            sphflume::balanced_slabs(P.x, std::vector<double>(P.size(), 1.0), ranks, width), width,
                            sphflume::kSlabBalanceEvery);
  if (ranks > 1) it.share(ex);
  it.set_halo_overlap(overlap);
  for (int k = 0; k < 20; ++k) it.step();  // warm-up: sorted, caches hot
  const double ex0 = ex.exchange_seconds(), bytes0 = ex.bytes_sent();
  MPI_Barrier(MPI_COMM_WORLD);
  const double t0 = MPI_Wtime();
  for (long k = 0; k < steps; ++k) it.step();
  MPI_Barrier(MPI_COMM_WORLD);
  const double wall = MPI_Wtime() - t0;
  const auto owned = gathered(ranks > 1 ? static_cast<double>(ex.owned()) : total, ranks);
  const auto halo = gathered(ranks > 1 ? static_cast<double>(ex.halo()) : 0.0, ranks);
  const auto exchange = gathered(ex.exchange_seconds() - ex0, ranks);
  const auto bytes = gathered((ex.bytes_sent() - bytes0) / static_cast<double>(steps), ranks);
  const double in_interior = static_cast<double>(it.overlapped_particles());
  const auto overlapped = gathered(in_interior / std::max(1.0, static_cast<double>(ex.owned())), ranks);
  if (rank == 0)
    std::printf("{\"ranks\": %d, \"threads\": %d, \"dx\": %s, \"particles\": %.0f, \"steps\": %ld, \"wall_seconds\": %.3f, "
                "\"particle_steps_per_second\": %.4e, \"owned\": %s, \"halo\": %s, \"exchange_seconds\": %s, "
                "\"bytes_sent_per_step\": %s, \"overlap\": %s, \"overlapped_share\": %s}\n",
                ranks, omp_get_max_threads(), dx.c_str(), total, steps, wall, total * steps / wall,
                json_list(owned).c_str(), json_list(halo).c_str(), json_list(exchange).c_str(),
                json_list(bytes).c_str(), overlap ? "true" : "false", json_list(overlapped).c_str());
  MPI_Finalize();
  return 0;
}
