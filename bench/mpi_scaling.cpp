// Strong scaling of a run shared among MPI ranks: the regular-slope tank (22.5 m, the 1:20 slope from 1.82 m,
// 0.70 m of water) still, with the preset's numerics (Wendland C2 at h = 1.75 dx, four wall rows, shifting
// with its density update), stepped for a fixed number of steps by every rank of this mpiexec, each on
// OMP_NUM_THREADS threads. Prints one JSON line from rank 0: ranks, threads, particles, steps, wall seconds,
// particle-steps/s, and per rank the owned and halo particles, the seconds spent in the exchange and the
// bytes sent. bench/mpi_scaling.sh runs it as 1 x 1, 1 x 2 and 2 x 1 and prints the efficiencies.
// Usage: mpiexec -n N mpi_scaling [dx] [steps]
#include <cstdio>
#include <string>
#include <vector>

#include <mpi.h>
#include <omp.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/parallel/slab_exchange.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/solver/integrator.hpp"

namespace {
const char* kScene = R"(name = "still_slope_tank"
[tank]
length = 22.5
height = 0.97
bed = [[0.0, 0.0], [1.82, 0.0], [22.5, 1.034]]
[fluid]
level = 0.70
[particles]
dx = 0.022
[sph]
kernel = "wendland_c2"
h_over_dx = 1.75
xsph_epsilon = 0.0
[eos]
c0_coefficient = 7.0
[viscosity]
alpha = 0.01
[boundary]
model = "dynamic"
arrangement = "lattice"
alpha = 0.0
layers = 4
[shifting]
coefficient = 2.0
every = 4
update_density = true
[time]
end = 100.0
cfl = 0.25
)";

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
  const auto ls = sphflume::load_scene_text(kScene, "mpi_scaling", {"particles.dx=" + dx});
  const sphflume::Scene& s = ls.scene;
  sphflume::Integrator it(s, sphflume::build_flume(s));
  const double total = static_cast<double>(it.particles().size());
  const double width = sphflume::halo_width(2.0 * s.numerics.h, s.numerics.dx);
  const auto& P = it.particles();
  sphflume::SlabExchange ex(MPI_COMM_WORLD,
                            sphflume::balanced_slabs(P.x, std::vector<double>(P.size(), 1.0), ranks, width), width,
                            100);  // the run loop's load balance (parallel/process_group.cpp)
  if (ranks > 1) it.share(ex);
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
  if (rank == 0)
    std::printf("{\"ranks\": %d, \"threads\": %d, \"dx\": %s, \"particles\": %.0f, \"steps\": %ld, \"wall_seconds\": %.3f, "
                "\"particle_steps_per_second\": %.4e, \"owned\": %s, \"halo\": %s, \"exchange_seconds\": %s, "
                "\"bytes_sent_per_step\": %s}\n",
                ranks, omp_get_max_threads(), dx.c_str(), total, steps, wall, total * steps / wall,
                json_list(owned).c_str(), json_list(halo).c_str(), json_list(exchange).c_str(),
                json_list(bytes).c_str());
  MPI_Finalize();
  return 0;
}
