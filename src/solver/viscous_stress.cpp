// The laminar and SPS stress sweeps (solver/viscous_stress.hpp); the velocity gradient of the SPS stress is
// solver/velocity_gradient.hpp's.
#include "sphflume/solver/viscous_stress.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/sweep/pair_sweep.hpp"

namespace sphflume {
namespace {

// The second sweep, fluid pairs: the laminar term and the SPS stress term, equal and opposite on i and j.
template <class K>
struct StressLoop {
  static constexpr bool kBlocks = false;
  const double *u, *w, *rho;
  const Kind* kind;
  const SpsStress* tau_over_rho2;  // tau / rho^2 of each particle
  double *ax, *az;
  KernelF<K> F_of;
  double m, eta2, nu;
  bool sps;

  struct Acc {
    double u, w, rho;
    bool fluid;
    double ax = 0.0, az = 0.0;
  };
  Acc open(std::size_t i) const { return {u[i], w[i], rho[i], kind[i] == Kind::fluid}; }
  void close(const Acc& a, std::size_t i) const { ax[i] += a.ax; az[i] += a.az; }
  void pair(Acc& a, std::size_t i, std::size_t j, double dx, double dz, double r2) const {
    if (!a.fluid || kind[j] != Kind::fluid) return;
    const double F = F_of(r2);
    double fx = 0.0, fz = 0.0;
    if (nu > 0.0) {
      const double c = lo_shao_2002_laminar_pair(m, nu, a.rho, rho[j], F, r2, eta2);
      fx = c * (a.u - u[j]);
      fz = c * (a.w - w[j]);
    }
    if (sps) {
      double sx, sz;
      sps_stress_pair(m, F, tau_over_rho2[i], tau_over_rho2[j], dx, dz, sx, sz);
      fx += sx;
      fz += sz;
    }
    a.ax += fx; a.az += fz;
    ax[j] -= fx; az[j] -= fz;
  }
};

template <class K>
void sweep_stress(Particles& P, const NeighbourGrid& g, const ViscousStressParams& p, const SpsStress* tau_over_rho2) {
  StressLoop<K> loop{P.u.data(), P.w.data(), P.rho.data(), P.kind.data(), tau_over_rho2, P.ax.data(), P.az.data(),
                     KernelF<K>(p.h), P.mass, 0.01 * p.h * p.h, p.laminar, p.smagorinsky > 0.0};
  sweep_pairs(P, g, K::support * K::support * p.h * p.h, loop);
}

}  // namespace

void ViscousStress::compute_sps_stress(const Particles& P, const NeighbourGrid& g) {
  const std::size_t n = P.size();
  velocity_gradients(P, g, p_.kernel, p_.h, volume_, grad_);
  tau_over_rho2_.assign(n, SpsStress{});
  double largest = 0.0;
#pragma omp parallel for reduction(max : largest) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const VelocityGradient& q = grad_[i];
    const StrainRate s = strain_rate(q.udx, q.udz, q.wdx, q.wdz);
    const SpsStress t = dalrymple_rogers_2006_sps_stress(p_.smagorinsky, p_.yoshizawa, p_.dx, s);
    const double inv_rho = 1.0 / P.rho[i];  // tau / rho^2 = (tau / rho) / rho
    tau_over_rho2_[i] = {t.xx * inv_rho, t.xz * inv_rho, t.zz * inv_rho};
    largest = std::max(largest, smagorinsky_eddy_viscosity(p_.smagorinsky, p_.dx, strain_rate_magnitude(s)));
  }
  largest_eddy_viscosity_ = largest;
}

double ViscousStress::eddy_viscosity(const Particles& P, std::size_t i) const {
  if (p_.smagorinsky <= 0.0 || P.kind[i] != Kind::fluid) return 0.0;
  const VelocityGradient& q = grad_[i];
  return smagorinsky_eddy_viscosity(p_.smagorinsky, p_.dx, strain_rate_magnitude(strain_rate(q.udx, q.udz, q.wdx, q.wdz)));
}

void ViscousStress::add_to_rates(Particles& P, const NeighbourGrid& g) {
  if (p_.smagorinsky > 0.0) compute_sps_stress(P, g);
  with_kernel(p_.kernel, [&](auto kernel) { sweep_stress<decltype(kernel)>(P, g, p_, tau_over_rho2_.data()); });
}

}  // namespace sphflume
