#pragma once
// The physical viscous stresses of a breaking-wave run, added to the fluid's accelerations after the rates
// pass: a laminar kinematic viscosity (Lo & Shao 2002) and the sub-particle-scale turbulence stress with the
// Smagorinsky eddy viscosity (Dalrymple & Rogers 2006), kern/laminar_sps.hpp. Two sweeps over the fluid
// pairs: the velocity gradient of each fluid particle, from which its SPS stress; then the pair terms. Fluid
// pairs only: the walls slip, as the artificial viscosity's boundary.alpha = 0 leaves them (a bed friction
// at this resolution would be a modelled one, not this stress).
#include <cstddef>
#include <vector>

#include "sphflume/kern/kernels.hpp"
#include "sphflume/kern/laminar_sps.hpp"
#include "sphflume/solver/velocity_gradient.hpp"
#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"

namespace sphflume {

struct ViscousStressParams {
  KernelKind kernel = KernelKind::wendland_c2;
  double h = 0.0;
  double dx = 0.0;           // Delta, the filter width of the SPS model
  double laminar = 0.0;      // nu_0 [m^2/s]
  double smagorinsky = 0.0;  // C_s (0: no SPS stress)
  double yoshizawa = 0.0;    // C_I of the isotropic part
};

class ViscousStress {
 public:
  explicit ViscousStress(const ViscousStressParams& p) : p_(p) {}
  // Adds the laminar and SPS stress terms to the fluid's ax, az for the current positions and velocities.
  void add_to_rates(Particles& P, const NeighbourGrid& g);
  // nu_0 + the largest eddy viscosity of the last call, for the time step's viscous limit.
  double largest_viscosity() const { return p_.laminar + largest_eddy_viscosity_; }
  // Particle i's SPS eddy viscosity at the last call (zero for walls and without the SPS stress).
  double eddy_viscosity(const Particles& P, std::size_t i) const;
  // The SPS stress over density (tau / rho) of particle i, of density rho, at the last call (zero for walls).
  SpsStress stress(std::size_t i, double rho) const {
    const SpsStress& t = tau_over_rho2_[i];
    return {t.xx * rho, t.xz * rho, t.zz * rho};
  }
  std::size_t bytes() const {
    return volume_.capacity() * sizeof(double) + grad_.capacity() * sizeof(VelocityGradient) +
           tau_over_rho2_.capacity() * sizeof(SpsStress);
  }

 private:
  void compute_sps_stress(const Particles& P, const NeighbourGrid& g);
  ViscousStressParams p_;
  std::vector<double> volume_;             // m / rho
  std::vector<VelocityGradient> grad_;
  std::vector<SpsStress> tau_over_rho2_;   // tau / rho^2, the pair term's operand
  double largest_eddy_viscosity_ = 0.0;
};

}  // namespace sphflume
