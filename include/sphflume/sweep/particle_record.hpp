#pragma once
// One particle as a row of doubles, for the messages of a run shared among processes (parallel/): x, z, u,
// w, rho, kind, id, then one value from each of the `extra` per-particle arrays (the integrator's wall
// normals, paddle rest positions, k and epsilon, or a snapshot's eddy viscosity). The migration, the halo,
// the gathered snapshot and the gathered checkpoint all write and read it so.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sphflume/sweep/particles.hpp"

namespace sphflume {

constexpr std::size_t kParticleRecordFields = 7;  // before the extra arrays' values

template <class Arrays>  // a container of pointers to std::vector<double>, const or not
void append_particle_record(const Particles& P, std::size_t i, const Arrays& extra, std::vector<double>& out) {
  out.insert(out.end(), {P.x[i], P.z[i], P.u[i], P.w[i], P.rho[i], static_cast<double>(P.kind[i]),
                         static_cast<double>(P.id[i])});
  for (const auto* v : extra) out.push_back((*v)[i]);
}

// The particles of `records` (kParticleRecordFields + extra.size() values each) appended to P, each one's
// extra values to the extra arrays. Returns how many. P's work arrays are left to resize_work_arrays().
template <class Arrays>
std::size_t add_particles_from_records(Particles& P, const std::vector<double>& records, const Arrays& extra) {
  const std::size_t stride = kParticleRecordFields + extra.size(), n = records.size() / stride;
  for (std::size_t k = 0; k < n; ++k) {
    const double* r = &records[k * stride];
    P.x.push_back(r[0]); P.z.push_back(r[1]); P.u.push_back(r[2]); P.w.push_back(r[3]); P.rho.push_back(r[4]);
    P.kind.push_back(static_cast<Kind>(static_cast<int>(r[5])));
    P.id.push_back(static_cast<std::int32_t>(r[6]));
    std::size_t c = kParticleRecordFields;
    for (auto* v : extra) v->push_back(r[c++]);
  }
  return n;
}

}  // namespace sphflume
