// The SPH rates: one sweep over the pairs (sphflume/pair_sweep.hpp) with the physics of a pair below.
#include "sphflume/rates.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/boundary_force.hpp"
#include "sphflume/density_diffusion.hpp"
#include "sphflume/kernels.hpp"
#include "sphflume/pair_sweep.hpp"
#include "sphflume/shifting.hpp"
#include "sphflume/viscosity.hpp"
#include "sphflume/xsph.hpp"

namespace sphflume {
namespace {

// SH: also accumulate the particle-shifting sums (concentration gradient, divergence of position) for the
// fluid, in the same pass, from the same kernel values.
template <class K, BoundaryModelKind BM, DiffusionKind DD, bool SH>
struct PairLoop {
  Particles& P;
  const RateParams& prm;
  double h, h2, support2, inv_h, eta2, m, B, delta_h_c0;
  TaitEos eos;

  PairLoop(Particles& p, const RateParams& r)
      : P(p), prm(r), h(r.h), h2(r.h * r.h), support2(K::support * K::support * r.h * r.h), inv_h(1.0 / r.h),
        eta2(0.01 * r.h * r.h), m(p.mass), B(tait_B(r.eos)), delta_h_c0(r.delta * r.h * r.eos.c0), eos(r.eos) {}

  // Fluid f and wall particle b of the repulsive model (Monaghan & Kos 1999): a force on f only.
  void repulsive_pair(std::size_t f, std::size_t b, double dx, double dz, double r2) {
    const double nx = prm.normal_x[b], nz = prm.normal_z[b];
    const double psi = dx * nx + dz * nz;  // distance from the wall line
    const double tang = dx * nz - dz * nx;  // position along the wall
    const double cf = tait_sound_speed(eos, P.rho[f]);
    const double Rv = monaghan_kos_R(std::abs(psi), h, cf);
    const double Pv = monaghan_kos_P(tang, prm.wall_spacing);
    if (Rv == 0.0 || Pv == 0.0) return;
    const double du = P.u[f] - P.u[b], dw = P.w[f] - P.w[b];
    const double uperp = du * nx + dw * nz;
    const double force = Rv * Pv * monaghan_kos_eps(P.z[f] - prm.still_water_level, prm.still_water_depth, uperp, eos.c0);
    // laminar wall friction, Lo & Shao (2002) form with the wall's kinematic viscosity
    const double F = K::dWdr_over_r(std::sqrt(r2), h);
    const double visc = m * 4.0 * prm.wall_viscosity / (P.rho[f] + eos.rho0) * F * r2 / (r2 + eta2);
    P.ax[f] += force * nx + visc * du;
    P.az[f] += force * nz + visc * dw;
  }

  // grad_i W_ij = F r_ij; grad C_i = sum_j V_j w_ij grad_i W_ij, div r_i = -sum_j V_j r_ij . grad_i W_ij
  void shifting_pair(std::size_t i, std::size_t j, bool fi, bool fj, double rhoi, double rhoj, double dx, double dz,
                     double r2, double W, double F) {
    const double t = shifting_tensile_weight(W, prm.shift.W_dx) * F;
    if (fi) {
      const double vj = m / rhoj;
      prm.shift.grad_x[i] += static_cast<float>(vj * t * dx);
      prm.shift.grad_z[i] += static_cast<float>(vj * t * dz);
      prm.shift.div[i] -= static_cast<float>(vj * F * r2);
    }
    if (fj) {
      const double vi = m / rhoi;
      prm.shift.grad_x[j] -= static_cast<float>(vi * t * dx);
      prm.shift.grad_z[j] -= static_cast<float>(vi * t * dz);
      prm.shift.div[j] -= static_cast<float>(vi * F * r2);
    }
  }

  // One pair, r_ij = r_i - r_j, both within the support.
  void pair(std::size_t i, std::size_t j, double dx, double dz, double r2) {
    const Kind ki = P.kind[i], kj = P.kind[j];
    const bool fi = ki == Kind::fluid, fj = kj == Kind::fluid;
    if (!fi && !fj) return;
    if constexpr (BM == BoundaryModelKind::repulsive) {
      if (!fj) { repulsive_pair(i, j, dx, dz, r2); return; }
      if (!fi) { repulsive_pair(j, i, -dx, -dz, r2); return; }
    }
    // shared per-pair quantities: one sqrt and three divisions
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    double W, F;
    K::W_and_F(r * inv_h, h * inv_r, h, W, F);
    const double duij = P.u[i] - P.u[j], dwij = P.w[i] - P.w[j];
    const double udotr = duij * dx + dwij * dz;
    const double rhoi = P.rho[i], rhoj = P.rho[j];
    const double inv_rho_mean = 2.0 / (rhoi + rhoj);
    const double mu = h * udotr / (r2 + eta2);  // monaghan_mu
    const float amu = static_cast<float>(std::abs(mu));
    P.max_mu[i] = std::max(P.max_mu[i], amu);
    P.max_mu[j] = std::max(P.max_mu[j], amu);
    // continuity: m F u_ij.r_ij for both (symmetric); a dynamic boundary particle takes it from fluid only
    const double dcont = m * F * udotr;
    P.drho[i] += dcont;
    P.drho[j] += dcont;
    const double pi_ij = udotr < 0.0
                             ? monaghan_pi(fi && fj ? prm.alpha : prm.alpha_wall,
                                           0.5 * (tait_sound_speed(eos, rhoi) + tait_sound_speed(eos, rhoj)),
                                           mu, inv_rho_mean)
                             : 0.0;
    if constexpr (SH) shifting_pair(i, j, fi, fj, rhoi, rhoj, dx, dz, r2, W, F);
    const double fpair = -m * (P.pr[i] + P.pr[j] + pi_ij) * F;
    if (fi) { P.ax[i] += fpair * dx; P.az[i] += fpair * dz; }
    if (fj) { P.ax[j] -= fpair * dx; P.az[j] -= fpair * dz; }
    if (fi && fj) {
      const double mw = m * inv_rho_mean * W;
      P.xu[i] += xsph_pair(mw, -duij, 1.0);
      P.xw[i] += xsph_pair(mw, -dwij, 1.0);
      P.xu[j] += xsph_pair(mw, duij, 1.0);
      P.xw[j] += xsph_pair(mw, dwij, 1.0);
      if constexpr (DD != DiffusionKind::none) {
        double drho_ji = rhoj - rhoi;
        if constexpr (DD == DiffusionKind::fourtakas_2019)
          drho_ji -= fourtakas_hydrostatic_drho(eos.rho0, prm.gravity, B, eos.gamma, P.z[i] - P.z[j]);
        // the term is antisymmetric in the density difference; the volume is the other particle's
        P.drho[i] += molteni_colagrossi_pair(delta_h_c0, drho_ji, F, r2, h2, m / rhoj);
        P.drho[j] += molteni_colagrossi_pair(delta_h_c0, -drho_ji, F, r2, h2, m / rhoi);
      }
    }
  }
};

template <class K, BoundaryModelKind BM, DiffusionKind DD, bool SH>
void rates_impl(Particles& P, const NeighbourGrid& g, const RateParams& prm) {
  const std::size_t n = P.size();
  const TaitEos eos = prm.eos;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double p = tait_pressure(eos, P.rho[i]);
    P.p[i] = p;
    P.pr[i] = p / (P.rho[i] * P.rho[i]);
    P.ax[i] = P.az[i] = P.drho[i] = P.xu[i] = P.xw[i] = 0.0;
    P.max_mu[i] = 0.0f;
    if constexpr (SH) prm.shift.grad_x[i] = prm.shift.grad_z[i] = prm.shift.div[i] = 0.0f;
  }
  PairLoop<K, BM, DD, SH> loop(P, prm);
  sweep_pairs(P, g, loop.support2, loop);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid) {
      P.az[i] -= prm.gravity;
      P.xu[i] = P.u[i] + prm.xsph_epsilon * P.xu[i];
      P.xw[i] = P.w[i] + prm.xsph_epsilon * P.xw[i];
    } else {
      P.ax[i] = P.az[i] = 0.0;
      P.xu[i] = P.u[i];
      P.xw[i] = P.w[i];
      if (BM == BoundaryModelKind::repulsive) P.drho[i] = 0.0;
    }
  }
}

template <class K, BoundaryModelKind BM, bool SH>
RatesFn pick_diffusion(DiffusionKind d) {
  switch (d) {
    case DiffusionKind::molteni_colagrossi_2009: return &rates_impl<K, BM, DiffusionKind::molteni_colagrossi_2009, SH>;
    case DiffusionKind::fourtakas_2019: return &rates_impl<K, BM, DiffusionKind::fourtakas_2019, SH>;
    default: return &rates_impl<K, BM, DiffusionKind::none, SH>;
  }
}

// Shifting needs the walls in the concentration: dynamic boundary particles only (the loader refuses the rest).
template <class K>
RatesFn pick_boundary(BoundaryModelKind b, DiffusionKind d, bool shifting) {
  if (b == BoundaryModelKind::repulsive) return shifting ? nullptr : pick_diffusion<K, BoundaryModelKind::repulsive, false>(d);
  return shifting ? pick_diffusion<K, BoundaryModelKind::dynamic, true>(d)
                  : pick_diffusion<K, BoundaryModelKind::dynamic, false>(d);
}

}  // namespace

RatesFn select_rates(KernelKind k, BoundaryModelKind b, DiffusionKind d, bool shifting) {
  return k == KernelKind::wendland_c2 ? pick_boundary<WendlandC2>(b, d, shifting)
                                      : pick_boundary<CubicSpline>(b, d, shifting);
}

}  // namespace sphflume
