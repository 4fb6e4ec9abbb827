// The pair loop. Each pair is visited once (half stencil: the rest of its own cell, the cell above, and the
// three cells of the next column) and both particles are updated. Threads work on blocks of cell columns in
// two colours: a block writes only to its own columns and the first column of the next block, which has the
// other colour, so no two threads write to one particle and no atomics are needed. The block partition
// depends only on the particle distribution and the thread count, so results are deterministic for a given
// thread count.
#include "sphflume/rates.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <omp.h>

#include "sphflume/boundary_force.hpp"
#include "sphflume/density_diffusion.hpp"
#include "sphflume/kernels.hpp"
#include "sphflume/viscosity.hpp"
#include "sphflume/xsph.hpp"

namespace sphflume {
namespace {

// Column blocks with about equal particle counts: 2 per thread, so that each colour has one per thread.
std::vector<int> column_blocks(const NeighbourGrid& g, int threads) {
  const int nb = std::min(2 * threads, g.ncx);
  std::vector<int> edges{0};
  if (nb <= 1) { edges.push_back(g.ncx); return edges; }
  const double total = g.cell_start.back();
  for (int cx = 1; cx < g.ncx && static_cast<int>(edges.size()) < nb; ++cx) {
    const double before = g.cell_start[static_cast<std::size_t>(cx) * g.ncz];
    if (before >= total * static_cast<double>(edges.size()) / nb) edges.push_back(cx);
  }
  edges.push_back(g.ncx);
  if ((edges.size() - 1) % 2) edges.insert(edges.end() - 1, g.ncx);  // an even count; the extra block is empty
  return edges;
}

template <class K, BoundaryModelKind BM, DiffusionKind DD>
struct PairLoop {
  Particles& P;
  const NeighbourGrid& g;
  const RateParams& prm;
  double h, h2, support2, inv_h, eta2, m, B, delta_h_c0;
  TaitEos eos;

  PairLoop(Particles& p, const NeighbourGrid& grid, const RateParams& r)
      : P(p), g(grid), prm(r), h(r.h), h2(r.h * r.h), support2(K::support * K::support * r.h * r.h), inv_h(1.0 / r.h),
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

  void range(std::size_t i, std::uint32_t begin, std::uint32_t end) {
    const double xi = P.x[i], zi = P.z[i];
    for (std::uint32_t j = begin; j < end; ++j) {
      const double dx = xi - P.x[j], dz = zi - P.z[j];
      const double r2 = dx * dx + dz * dz;
      if (r2 < support2 && r2 > 0.0) pair(i, j, dx, dz, r2);
    }
  }

  void column(int cx) {
    const int ncz = g.ncz;
    for (int cz = 0; cz < ncz; ++cz) {
      const std::size_t c = static_cast<std::size_t>(cx) * ncz + cz;
      const std::uint32_t own_end = g.cell_start[c + (cz + 1 < ncz ? 2 : 1)];  // this cell and the one above
      std::uint32_t right_begin = 0, right_end = 0;
      if (cx + 1 < g.ncx) {
        const std::size_t r0 = static_cast<std::size_t>(cx + 1) * ncz + (cz > 0 ? cz - 1 : 0);
        const std::size_t r1 = static_cast<std::size_t>(cx + 1) * ncz + (cz + 1 < ncz ? cz + 1 : ncz - 1);
        right_begin = g.cell_start[r0];
        right_end = g.cell_start[r1 + 1];
      }
      for (std::uint32_t i = g.cell_start[c]; i < g.cell_start[c + 1]; ++i) {
        range(i, i + 1, own_end);
        range(i, right_begin, right_end);
      }
    }
  }
};

template <class K, BoundaryModelKind BM, DiffusionKind DD>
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
  }
  PairLoop<K, BM, DD> loop(P, g, prm);
  const std::vector<int> edges = column_blocks(g, omp_get_max_threads());
  const int nblocks = static_cast<int>(edges.size()) - 1;
  for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int b = colour; b < nblocks; b += 2)
      for (int cx = edges[b]; cx < edges[b + 1]; ++cx) loop.column(cx);
  }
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
