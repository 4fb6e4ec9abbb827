// The laminar and SPS stress sweeps (solver/viscous_stress.hpp). The velocity gradient is the plain SPH
// gradient of each fluid particle, grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij over its fluid
// neighbours, as Dalrymple & Rogers (2006) take it: exact for a linear field on a full support, low at the
// free surface, where the kernel is cut.
#include "sphflume/solver/viscous_stress.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "sphflume/sweep/pair_sweep.hpp"

namespace sphflume {
namespace {

using VelocityGradient = ViscousStress::VelocityGradient;

// dW/dr / r of a pair from the kernel's hoisted constants: the sweeps' one kernel evaluation (a sqrt; the
// cubic spline's 1/q is a division, the Wendland kernel needs none).
template <class K>
struct KernelF {
  double inv_h, h, a, b;
  explicit KernelF(double h_) : inv_h(1.0 / h_), h(h_), a(K::norm(h_)), b(K::norm(h_) / (h_ * h_)) {}
  [[gnu::always_inline]] double operator()(double r2) const {
    const double r = std::sqrt(r2), q = r * inv_h;
    double W, F;
    if constexpr (std::is_same_v<K, WendlandC2>) K::W_and_F(q, 0.0, a, b, W, F);
    else K::W_and_F(q, h / r, a, b, W, F);
    return F;
  }
};

// Sweep 1, fluid pairs: i takes V_j (u_j - u_i) (x) F r_ij, j takes V_i (u_i - u_j) (x) F r_ji, the same
// product of two flipped factors with V_i.
template <class K>
struct VelocityGradientLoop {
  static constexpr bool kBlocks = false;
  const double *u, *w, *volume;
  const Kind* kind;
  VelocityGradient* grad;
  KernelF<K> F_of;

  struct Acc {
    double u, w, v;  // i's velocity and volume
    bool fluid;
    VelocityGradient g{};
  };
  Acc open(std::size_t i) const { return {u[i], w[i], volume[i], kind[i] == Kind::fluid}; }
  void close(const Acc& a, std::size_t i) const {
    VelocityGradient& g = grad[i];
    g.udx += a.g.udx; g.udz += a.g.udz; g.wdx += a.g.wdx; g.wdz += a.g.wdz;
  }
  void pair(Acc& a, std::size_t, std::size_t j, double dx, double dz, double r2) const {
    if (!a.fluid || kind[j] != Kind::fluid) return;
    const double F = F_of(r2);
    const double cu = -(a.u - u[j]) * F, cw = -(a.w - w[j]) * F;  // (u_j - u_i) F
    const double vj = volume[j];
    a.g.udx += vj * cu * dx; a.g.udz += vj * cu * dz; a.g.wdx += vj * cw * dx; a.g.wdz += vj * cw * dz;
    VelocityGradient& gj = grad[j];
    gj.udx += a.v * cu * dx; gj.udz += a.v * cu * dz; gj.wdx += a.v * cw * dx; gj.wdz += a.v * cw * dz;
  }
};

// Sweep 2, fluid pairs: the laminar term and the SPS stress term, equal and opposite on i and j.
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
void sweep_velocity_gradient(const Particles& P, const NeighbourGrid& g, double h, const std::vector<double>& volume,
                             std::vector<VelocityGradient>& grad) {
  grad.assign(P.size(), VelocityGradient{});
  VelocityGradientLoop<K> loop{P.u.data(), P.w.data(), volume.data(), P.kind.data(), grad.data(), KernelF<K>(h)};
  sweep_pairs(P, g, K::support * K::support * h * h, loop);
}

template <class K>
void sweep_stress(Particles& P, const NeighbourGrid& g, const ViscousStressParams& p, const SpsStress* tau_over_rho2) {
  StressLoop<K> loop{P.u.data(), P.w.data(), P.rho.data(), P.kind.data(), tau_over_rho2, P.ax.data(), P.az.data(),
                     KernelF<K>(p.h), P.mass, 0.01 * p.h * p.h, p.laminar, p.smagorinsky > 0.0};
  sweep_pairs(P, g, K::support * K::support * p.h * p.h, loop);
}

}  // namespace

void ViscousStress::compute_sps_stress(const Particles& P, const NeighbourGrid& g) {
  const std::size_t n = P.size();
  volume_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) volume_[i] = P.mass / P.rho[i];
  with_kernel(p_.kernel, [&](auto kernel) { sweep_velocity_gradient<decltype(kernel)>(P, g, p_.h, volume_, grad_); });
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

void ViscousStress::add_to_rates(Particles& P, const NeighbourGrid& g) {
  if (p_.smagorinsky > 0.0) compute_sps_stress(P, g);
  with_kernel(p_.kernel, [&](auto kernel) { sweep_stress<decltype(kernel)>(P, g, p_, tau_over_rho2_.data()); });
}

}  // namespace sphflume
