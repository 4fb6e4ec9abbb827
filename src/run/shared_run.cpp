#include "sphflume/run/shared_run.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "sphflume/sweep/particle_record.hpp"

namespace sphflume {

std::vector<double> shared_gauge_row(const GaugeRecorder& gauges, const Integrator& integ, const ParticleDomain& d) {
  std::vector<double> row = gauges.probe(integ.particles(), integ.grid(), true);
  const std::vector<double> x = gauges.probe_x();
  for (std::size_t k = 0; k < row.size(); ++k)
    if (!d.holds(x[k])) row[k] = 0.0;  // another process's gauge; NaN (dry) from its own stays NaN in the sum
  d.sum_over_parts(row);
  return row;
}

Particles gathered_particles(const Integrator& integ, const ParticleDomain& d, std::vector<double>& eddy_viscosity) {
  const Particles& P = integ.particles();
  const KEpsilonTurbulence* turbulence = integ.turbulence();
  const std::vector<double> nu_t = turbulence ? turbulence->eddy_viscosities(P) : std::vector<double>{};
  std::vector<const std::vector<double>*> from;
  std::vector<std::vector<double>*> to;
  if (turbulence) { from.push_back(&nu_t); to.push_back(&eddy_viscosity); }
  std::vector<double> mine;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (integ.owns(i)) append_particle_record(P, i, from, mine);
  Particles out;
  out.mass = P.mass;
  add_particles_from_records(out, d.gather_on_first(mine), to);
  return out;
}

ParticleCounts shared_counts(const Integrator& integ, const ParticleDomain& d) {
  const Particles& P = integ.particles();
  std::vector<double> n{0.0, 0.0};
  for (std::size_t i = 0; i < P.size(); ++i)
    if (integ.owns(i)) n[P.kind[i] == Kind::fluid ? 0 : 1] += 1.0;
  d.sum_over_parts(n);
  return {static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[1])};
}

namespace {
// The extreme with the largest deviation over the processes (the lowest-numbered process's on a tie).
DensityExtreme largest(const DensityExtreme& mine, const ParticleDomain& d) {
  const double top = d.max_over_parts(mine.deviation);
  const double first = d.min_over_parts(mine.deviation == top ? d.part() : std::numeric_limits<double>::infinity());
  std::vector<double> v(5, 0.0);
  if (d.part() == first) v = {mine.deviation, mine.t, mine.x, mine.z, static_cast<double>(mine.id)};
  d.sum_over_parts(v);
  return {v[0], v[1], v[2], v[3], static_cast<int>(v[4])};
}
}  // namespace

DensityExtremes shared_density(const DensityExtremes& mine, const ParticleDomain& d) {
  return {largest(mine.fluid, d), largest(mine.walls, d)};
}

std::vector<RemovedParticle> shared_removed(const std::vector<RemovedParticle>& mine, const ParticleDomain& d) {
  static const char* const kWhere[] = {"outside the tank", "inside the bed"};  // StabilityWatch::leaked's
  std::vector<double> flat;
  for (const auto& r : mine)
    flat.insert(flat.end(), {static_cast<double>(r.id), r.t, r.x, r.z, r.where == kWhere[1] ? 1.0 : 0.0});
  const std::vector<double> all = d.gather_on_first(flat);
  std::vector<RemovedParticle> out;
  for (std::size_t k = 0; k + 5 <= all.size(); k += 5)
    out.push_back({static_cast<int>(all[k]), all[k + 1], all[k + 2], all[k + 3], kWhere[all[k + 4] != 0.0]});
  return out;
}

}  // namespace sphflume
