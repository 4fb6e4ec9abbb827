#pragma once
// Particle shifting: a small displacement of each fluid particle down the gradient of the particle
// concentration, applied every few steps, that keeps the particle distribution uniform. A disordered
// distribution scatters a propagating wave into particle noise (docs/validation/regular_slope.md: a flat
// tank filled with jittered particles loses a wave eight times faster, whatever the artificial viscosity).
// Fickian form of Lind et al. (2012), J. Comput. Phys. 231, with the velocity-scaled diffusion coefficient
// of Skillen et al. (2013), Comput. Methods Appl. Mech. Engrg. 265; at and near the free surface (found by
// the divergence of position, Lee et al. 2008) only the component along the surface is kept.
#include <cmath>
#include <vector>

#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/solver/rates.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

// D = A h |u| dt (Skillen et al. 2013): the shift is delta r = -D grad C.
inline double shifting_diffusivity(double A, double h, double speed, double dt) { return A * h * speed * dt; }

// 1 + R (W_ij / W(dx))^n with R = 0.2, n = 4 (Lind et al. 2012, after Monaghan's 2000 tensile correction):
// weights close pairs more so that shifting also breaks up clumps.
inline double shifting_tensile_weight(double W, double W_dx) {
  const double q = W / W_dx;
  return 1.0 + 0.2 * (q * q) * (q * q);
}

// The velocity change of a Taylor step delta r . grad u with the renormalised gradient G L^-1 (Bonet & Lok
// 1999; G_ab = sum_j V_j (u_j - u_i)_a d_b W, L = sum_j V_j (r_j - r_i) (x) grad W, symmetric): exact for a
// linear field. Where L is near singular (det < 1/4: a particle with few neighbours) no correction.
inline void renormalised_taylor_step(double sx, double sz, double gux, double guz, double gwx, double gwz,
                                     double lxx, double lxz, double lzz, double& du, double& dw) {
  du = dw = 0.0;
  const double det = lxx * lzz - lxz * lxz;
  if (!(det > 0.25)) return;
  // (G L^-1) . s with L^-1 = [lzz -lxz; -lxz lxx] / det
  const double tx = (lzz * sx - lxz * sz) / det, tz = (-lxz * sx + lxx * sz) / det;
  du = gux * tx + guz * tz;
  dw = gwx * tx + gwz * tz;
}

// delta r without its component along the unit normal (nx, nz).
inline void remove_normal_part(double& sx, double& sz, double nx, double nz) {
  const double sn = sx * nx + sz * nz;
  sx -= sn * nx;
  sz -= sn * nz;
}

struct ShiftParams {
  double h = 0.0, dx = 0.0;
  double coefficient = 2.0;        // A
  double surface_threshold = 1.5;  // div r below this: a free-surface particle (2 in the interior, 2D)
  KernelKind kernel = KernelKind::wendland_c2;
  bool correct_velocity = false;   // u <- u + (delta r . grad) u: the particle takes the flow's velocity where it lands
};

// The shift itself, from the sums that the rates pass built with shifting on (sphflume/rates.hpp ShiftSums).
class ParticleShifter {
 public:
  explicit ParticleShifter(const ShiftParams& p) : prm_(p) {}
  // Sized for n particles; where the rates pass writes its sums.
  ShiftSums sums(std::size_t n);
  // Shift the fluid particles by -D grad C for a time dt (their speeds set D), keeping only the part along
  // the surface at and next to it. `g` must hold the current order (neighbours of surface particles).
  void apply(Particles& P, const NeighbourGrid& g, double dt);
  std::size_t bytes() const {
    return (gx_.capacity() + gz_.capacity() + div_.capacity() + nx_.capacity() + nz_.capacity() + udx_.capacity() +
            udz_.capacity() + wdx_.capacity() + wdz_.capacity() + lxx_.capacity() + lxz_.capacity()) * sizeof(float);
  }
  // Per particle, from the last sums: the divergence of position (2 inside the fluid in 2D).
  const std::vector<float>& position_divergence() const { return div_; }

 private:
  ShiftParams prm_;
  std::vector<float> gx_, gz_, div_, nx_, nz_;  // grad C, div r, normal taken from the surface neighbours
  std::vector<float> udx_, udz_, wdx_, wdz_;    // velocity gradient
  std::vector<float> lxx_, lxz_;                // kernel-gradient matrix (with div_)
};

}  // namespace sphflume
