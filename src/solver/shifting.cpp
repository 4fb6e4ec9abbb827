// The shift of each fluid particle from the sums of the rates pass; the fluid particles next to the free
// surface take the outward normal -grad C / |grad C| of their surface neighbours (a serial walk over the
// surface particles, a small fraction of all) and shift only along it.
#include "sphflume/solver/shifting.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/kern/pair_terms.hpp"
#include "sphflume/kern/shifting.hpp"
#include "sphflume/sweep/gather.hpp"

namespace sphflume {
namespace {

template <class K>
void spread_surface_normals(const Particles& P, const NeighbourGrid& g, const ShiftParams& prm,
                            const std::vector<float>& gx, const std::vector<float>& gz, const std::vector<float>& div,
                            std::vector<float>& nx, std::vector<float>& nz) {
  const double support2 = K::support * K::support * prm.h * prm.h;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::fluid || div[i] >= prm.surface_threshold) continue;
    const float gl = std::hypot(gx[i], gz[i]);
    if (gl == 0.0f) continue;
    const double ox = -gx[i] / gl, oz = -gz[i] / gl;
    for_each_fluid_neighbour_of(P, g, i, support2, [&](std::uint32_t j, double, double, double r2) {
      if (div[j] < prm.surface_threshold) return;
      const double W = K::W(std::sqrt(r2), prm.h);
      nx[j] += static_cast<float>(W * ox);
      nz[j] += static_cast<float>(W * oz);
    });
  }
}

}  // namespace

ShiftSumArrays ParticleShifter::sums(std::size_t n) {
  for (auto* v : {&gx_, &gz_, &div_, &nx_, &nz_, &udx_, &udz_, &wdx_, &wdz_, &lxx_, &lxz_}) v->resize(n);
  const double W_dx = with_kernel(prm_.kernel, [&](auto k) { return decltype(k)::W(prm_.dx, prm_.h); });
  return ShiftSumArrays{gx_.data(),  gz_.data(),  div_.data(), udx_.data(), udz_.data(),
                        wdx_.data(), wdz_.data(), lxx_.data(), lxz_.data(), W_dx};
}

namespace {

// What the shift's displacements do to the density of each fluid particle inside the water, as the
// continuity equation takes a motion: rho_i += sum_j m F (dr_i - dr_j) . r_ij (kern/pair_terms.hpp
// sph_continuity_pair with the displacement for the velocity times dt). Left out, each for what it did when
// it took the term (docs/validation/shifting_volume.md): the free-surface particles and their neighbours
// (`band`: the surface normal reached them), whose cut-off kernels make the one-sided sum no divergence (a
// particle under a shoaling crest ran down to 0.7 rho0); the fluid next to a wall, which a steady shift off
// the sloping bed's particles thinned until it was drawn into the bed; and the walls themselves, whose
// densities taking it cost the preset's wave 40% of its height.
// The loop reads positions and displacements only, so each particle's density is written in place.
template <class K>
void carry_shift_into_density(Particles& P, const NeighbourGrid& g, const ShiftParams& prm, const std::vector<double>& sx,
                              const std::vector<double>& sz, const std::vector<float>& div, const std::vector<float>& nx,
                              const std::vector<float>& nz) {
  const std::size_t n = P.size();
  const double h = prm.h, support2 = K::support * K::support * h * h, m = P.mass;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const bool band = nx[i] != 0.0f || nz[i] != 0.0f;
    if (P.kind[i] != Kind::fluid || div[i] < prm.surface_threshold || band) continue;
    double sum = 0.0;
    bool by_wall = false;
    for_each_neighbour_of(P, g, i, support2, [&](std::uint32_t j, double dx, double dz, double r2) {
      if (r2 == 0.0) return;
      if (P.kind[j] != Kind::fluid) by_wall = true;
      const double F = K::dWdr_over_r(std::sqrt(r2), h);
      sum += sph_continuity_pair(m, F, (sx[i] - sx[j]) * dx + (sz[i] - sz[j]) * dz);
    });
    if (!by_wall) P.rho[i] += sum;
  }
}

// The wall's normal at each fluid particle with wall neighbours: the wall neighbours' part of grad C,
// sum_walls V_j F r_ij, which points towards the wall (zero where no wall is in reach).
template <class K>
void wall_normals(const Particles& P, const NeighbourGrid& g, const ShiftParams& prm, std::vector<double>& wx,
                  std::vector<double>& wz) {
  const std::size_t n = P.size();
  const double h = prm.h, support2 = K::support * K::support * h * h, m = P.mass;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    wx[i] = wz[i] = 0.0;
    if (P.kind[i] != Kind::fluid) continue;
    for_each_neighbour_of(P, g, i, support2, [&](std::uint32_t j, double dx, double dz, double r2) {
      if (P.kind[j] == Kind::fluid) return;
      const double vF = m / P.rho[j] * K::dWdr_over_r(std::sqrt(r2), h);
      wx[i] += vF * dx;
      wz[i] += vF * dz;
    });
  }
}

}  // namespace

void ParticleShifter::apply(Particles& P, const NeighbourGrid& g, double dt) {
  const std::size_t n = P.size();
  std::fill(nx_.begin(), nx_.end(), 0.0f);
  std::fill(nz_.begin(), nz_.end(), 0.0f);
  with_kernel(prm_.kernel, [&](auto k) {
    spread_surface_normals<decltype(k)>(P, g, prm_, gx_, gz_, div_, nx_, nz_);
  });
  sx_.assign(n, 0.0);
  sz_.assign(n, 0.0);
  if (prm_.along_walls) {
    wx_.resize(n);
    wz_.resize(n);
    with_kernel(prm_.kernel, [&](auto k) { wall_normals<decltype(k)>(P, g, prm_, wx_, wz_); });
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const double D = skillen_2013_shifting_diffusivity(prm_.coefficient, prm_.h, std::hypot(P.u[i], P.w[i]), dt);
    double sx = -D * gx_[i], sz = -D * gz_[i];
    double mx = nx_[i], mz = nz_[i];
    // a surface particle takes its own normal, along which its whole shift lies: it does not move
    if (div_[i] < prm_.surface_threshold) { mx = -gx_[i]; mz = -gz_[i]; }
    const double ml = std::hypot(mx, mz);
    if (ml > 0.0) remove_normal_part(sx, sz, mx / ml, mz / ml);
    if (prm_.along_walls) {
      const double wl = std::hypot(wx_[i], wz_[i]);
      if (wl > 0.0) remove_normal_part(sx, sz, wx_[i] / wl, wz_[i] / wl);
    }
    sx_[i] = sx;
    sz_[i] = sz;
  }
  if (prm_.update_density)
    with_kernel(prm_.kernel, [&](auto k) { carry_shift_into_density<decltype(k)>(P, g, prm_, sx_, sz_, div_, nx_, nz_); });
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const double sx = sx_[i], sz = sz_[i];
    P.x[i] += sx;
    P.z[i] += sz;
    // Lind et al. (2012): a Taylor step carries the velocity to the shifted position
    if (prm_.correct_velocity) {
      double du, dw;
      bonet_lok_1999_taylor_step(sx, sz, udx_[i], udz_[i], wdx_[i], wdz_[i], lxx_[i], lxz_[i], div_[i] - lxx_[i], du, dw);
      P.u[i] += du;
      P.w[i] += dw;
    }
  }
}

}  // namespace sphflume
