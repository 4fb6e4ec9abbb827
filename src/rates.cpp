// The pair loop. Gather form: each particle sums over its neighbours in the 3x3 cell stencil, so threads
// never write to another particle's rates (no atomics, deterministic for a given thread count).
#include "sphflume/rates.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/boundary_force.hpp"
#include "sphflume/density_diffusion.hpp"
#include "sphflume/kernels.hpp"
#include "sphflume/viscosity.hpp"
#include "sphflume/xsph.hpp"

namespace sphflume {
namespace {

template <class K, BoundaryModelKind BM, DiffusionKind DD>
void rates_impl(Particles& P, const NeighbourGrid& g, const RateParams& prm) {
  const std::size_t n = P.size();
  const double h = prm.h, h2 = h * h, support2 = K::support * K::support * h2;
  const double m = P.mass;
  const TaitEos eos = prm.eos;
  const double B = tait_B(eos);
  const double delta_h_c0 = prm.delta * h * eos.c0;
  const double* __restrict x = P.x.data();
  const double* __restrict z = P.z.data();
  const double* __restrict u = P.u.data();
  const double* __restrict w = P.w.data();
  const double* __restrict rho = P.rho.data();
  const Kind* __restrict kind = P.kind.data();
  double* __restrict pr = P.pr.data();

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double p = tait_pressure(eos, rho[i]);
    P.p[i] = p;
    pr[i] = p / (rho[i] * rho[i]);
  }

#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const Kind ki = kind[i];
    double ax = 0.0, az = 0.0, dr = 0.0, xsu = 0.0, xsw = 0.0, mumax = 0.0;
    if (BM == BoundaryModelKind::repulsive && ki != Kind::fluid) {
      P.ax[i] = P.az[i] = P.drho[i] = 0.0;
      P.xu[i] = u[i]; P.xw[i] = w[i]; P.max_mu[i] = 0.0f;
      continue;
    }
    const double xi = x[i], zi = z[i], ui = u[i], wi = w[i], rhoi = rho[i], pri = pr[i];
    const double ci = tait_sound_speed(eos, rhoi);
    const std::uint32_t cell = g.cell_of[i];
    NeighbourGrid::Range ranges[3];
    g.stencil(static_cast<int>(cell) / g.ncz, static_cast<int>(cell) % g.ncz, ranges);
    for (const auto& rg : ranges) {
      for (std::uint32_t j = rg.begin; j < rg.end; ++j) {
        const double dx = xi - x[j], dz = zi - z[j];
        const double r2 = dx * dx + dz * dz;
        if (r2 >= support2 || j == i) continue;
        const Kind kj = kind[j];
        if (ki != Kind::fluid) {
          // dynamic boundary particle: density by continuity from its fluid neighbours only
          if (kj != Kind::fluid) continue;
          const double F = K::dWdr_over_r(std::sqrt(r2), h);
          const double udotr = (ui - u[j]) * dx + (wi - w[j]) * dz;
          dr += m * F * udotr;
          mumax = std::max(mumax, std::abs(monaghan_mu(h, udotr, r2)));
          continue;
        }
        if constexpr (BM == BoundaryModelKind::repulsive) {
          if (kj != Kind::fluid) {
            const double nx = prm.normal_x[j], nz = prm.normal_z[j];
            const double psi = dx * nx + dz * nz;          // distance from the wall line
            const double tang = dx * nz - dz * nx;          // position along the wall
            const double Rv = monaghan_kos_R(std::abs(psi), h, ci);
            if (Rv == 0.0) continue;
            const double Pv = monaghan_kos_P(tang, prm.wall_spacing);
            if (Pv == 0.0) continue;
            const double uperp = (ui - u[j]) * nx + (wi - w[j]) * nz;
            const double f = Rv * Pv * monaghan_kos_eps(zi - prm.still_water_level, prm.still_water_depth, uperp, eos.c0);
            ax += f * nx;
            az += f * nz;
            // laminar wall friction, Lo & Shao (2002) form with the wall's kinematic viscosity
            const double F = K::dWdr_over_r(std::sqrt(r2), h);
            const double visc = m * 4.0 * prm.wall_viscosity / (rhoi + eos.rho0) * F * r2 / (r2 + 0.01 * h2);
            ax += visc * (ui - u[j]);
            az += visc * (wi - w[j]);
            continue;
          }
        }
        const double r = std::sqrt(r2);
        const double F = K::dWdr_over_r(r, h);
        const double duij = ui - u[j], dwij = wi - w[j];
        const double udotr = duij * dx + dwij * dz;
        dr += m * F * udotr;
        const double rhoj = rho[j];
        double pi_ij = 0.0;
        if (udotr < 0.0) {
          const double cj = tait_sound_speed(eos, rhoj);
          pi_ij = monaghan_artificial_viscosity(prm.alpha, h, udotr, r2, 0.5 * (ci + cj), 0.5 * (rhoi + rhoj));
        }
        const double fpair = -m * (pri + pr[j] + pi_ij) * F;
        ax += fpair * dx;
        az += fpair * dz;
        mumax = std::max(mumax, std::abs(monaghan_mu(h, udotr, r2)));
        if (kj == Kind::fluid) {
          const double W = K::W(r, h);
          const double rho_mean = 0.5 * (rhoi + rhoj);
          xsu += xsph_pair(m, rho_mean, -duij, W);
          xsw += xsph_pair(m, rho_mean, -dwij, W);
          if constexpr (DD == DiffusionKind::molteni_colagrossi_2009) {
            dr += molteni_colagrossi_pair(delta_h_c0, rhoj - rhoi, F, r2, h2, m / rhoj);
          } else if constexpr (DD == DiffusionKind::fourtakas_2019) {
            const double drho_h = fourtakas_hydrostatic_drho(eos.rho0, prm.gravity, B, eos.gamma, zi - z[j]);
            dr += molteni_colagrossi_pair(delta_h_c0, (rhoj - rhoi) - drho_h, F, r2, h2, m / rhoj);
          }
        }
      }
    }
    if (ki == Kind::fluid) {
      P.ax[i] = ax;
      P.az[i] = az - prm.gravity;
      P.xu[i] = ui + prm.xsph_epsilon * xsu;
      P.xw[i] = wi + prm.xsph_epsilon * xsw;
    } else {
      P.ax[i] = P.az[i] = 0.0;
      P.xu[i] = ui;
      P.xw[i] = wi;
    }
    P.drho[i] = dr;
    P.max_mu[i] = static_cast<float>(mumax);
  }
}

template <class K, BoundaryModelKind BM>
RatesFn pick_diffusion(DiffusionKind d) {
  switch (d) {
    case DiffusionKind::molteni_colagrossi_2009: return &rates_impl<K, BM, DiffusionKind::molteni_colagrossi_2009>;
    case DiffusionKind::fourtakas_2019: return &rates_impl<K, BM, DiffusionKind::fourtakas_2019>;
    default: return &rates_impl<K, BM, DiffusionKind::none>;
  }
}

template <class K>
RatesFn pick_boundary(BoundaryModelKind b, DiffusionKind d) {
  return b == BoundaryModelKind::repulsive ? pick_diffusion<K, BoundaryModelKind::repulsive>(d)
                                           : pick_diffusion<K, BoundaryModelKind::dynamic>(d);
}

}  // namespace

RatesFn select_rates(KernelKind k, BoundaryModelKind b, DiffusionKind d) {
  return k == KernelKind::wendland_c2 ? pick_boundary<WendlandC2>(b, d) : pick_boundary<CubicSpline>(b, d);
}

}  // namespace sphflume
