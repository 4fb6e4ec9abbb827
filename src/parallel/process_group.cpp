#include "sphflume/parallel/process_group.hpp"

#include <vector>

#include "sphflume/parallel/slabs.hpp"
#ifdef SPHFLUME_MPI
#include <mpi.h>

#include "sphflume/parallel/slab_exchange.hpp"
#endif

namespace sphflume {

#ifdef SPHFLUME_MPI
namespace {
bool mpi_running() {
  int up = 0, down = 0;
  MPI_Initialized(&up);
  MPI_Finalized(&down);
  return up && !down;
}
}  // namespace

ProcessGroup::ProcessGroup(int& argc, char**& argv) { MPI_Init(&argc, &argv); }
ProcessGroup::~ProcessGroup() { MPI_Finalize(); }

int ProcessGroup::rank() {
  int r = 0;
  if (mpi_running()) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int ProcessGroup::size() {
  int n = 1;
  if (mpi_running()) MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::unique_ptr<ParticleDomain> slab_domain(const Particles& P, double support, double dx) {
  const int n = ProcessGroup::size();
  if (n < 2) return nullptr;
  const double width = halo_width(support, dx);
  return std::make_unique<SlabExchange>(MPI_COMM_WORLD,
                                        balanced_slabs(P.x, std::vector<double>(P.size(), 1.0), n, width), width,
                                        kSlabBalanceEvery);
}
#else
ProcessGroup::ProcessGroup(int&, char**&) {}
ProcessGroup::~ProcessGroup() = default;
int ProcessGroup::rank() { return 0; }
int ProcessGroup::size() { return 1; }
std::unique_ptr<ParticleDomain> slab_domain(const Particles&, double, double) { return nullptr; }
#endif

}  // namespace sphflume
