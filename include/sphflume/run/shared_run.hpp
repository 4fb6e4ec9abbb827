#pragma once
// What the run loop does differently when its flume is shared among processes (solver/particle_domain.hpp):
// each process probes the gauges in its own slab, and the figures of the run are combined over the processes
// before process 0 writes them. Every function here is collective: each process calls it at the same point.
#include <vector>

#include "sphflume/io/checkpoint.hpp"
#include "sphflume/io/gauge_recorder.hpp"
#include "sphflume/solver/integrator.hpp"
#include "sphflume/solver/particle_domain.hpp"
#include "sphflume/solver/stability.hpp"

namespace sphflume {

// One gauges.csv row: each value from the process whose slab holds its x (dry stays NaN).
std::vector<double> shared_gauge_row(const GaugeRecorder& gauges, const Integrator& integ, const ParticleDomain& d);
// Every process's own particles, on process 0 (empty elsewhere): what a snapshot writes; with the k-epsilon
// closure, each one's eddy viscosity in `eddy_viscosity`.
Particles gathered_particles(const Integrator& integ, const ParticleDomain& d, std::vector<double>& eddy_viscosity);
// The owned fluid and wall particles, summed over the processes.
struct ParticleCounts {
  std::size_t fluid = 0, walls = 0;
};
ParticleCounts shared_counts(const Integrator& integ, const ParticleDomain& d);
// The largest density deviations over the processes, each with its time, place and particle.
DensityExtremes shared_density(const DensityExtremes& mine, const ParticleDomain& d);
// Every process's removed particles, on process 0 (empty elsewhere), in process order.
std::vector<RemovedParticle> shared_removed(const std::vector<RemovedParticle>& mine, const ParticleDomain& d);

}  // namespace sphflume
