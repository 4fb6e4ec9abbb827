#pragma once
// The processes of one run: MPI's world when sphflume is built with -DSPHFLUME_MPI=ON and started by mpirun,
// one process otherwise (a build without MPI has no MPI call at all). The app holds one ProcessGroup for
// the whole program; the run loop asks for its part of the flume with slab_domain().
#include <memory>

#include "sphflume/solver/particle_domain.hpp"

namespace sphflume {

class ProcessGroup {
 public:
  ProcessGroup(int& argc, char**& argv);  // MPI_Init, with MPI
  ~ProcessGroup();                        // MPI_Finalize, with MPI
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
  // This process's number and the count (0 and 1 without MPI, or before a ProcessGroup exists).
  static int rank();
  static int size();
};

// Steps between two moves of the cuts in a run (SlabExchange's load balance): a wave travels a few particle
// spacings in 100 steps, and a move costs one histogram of the flume's length (docs/parallel.md).
constexpr long kSlabBalanceEvery = 100;

// With more than one process: this process's slab of the flume whose particles (every process built the
// same) are P, cut into equal particle counts with a halo of halo_width(support, dx); nullptr with one.
// Throws std::invalid_argument when the slabs would be narrower than the halo (parallel/slabs.hpp).
std::unique_ptr<ParticleDomain> slab_domain(const Particles& P, double support, double dx);

}  // namespace sphflume
