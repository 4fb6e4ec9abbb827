#pragma once
// Particle shifting: a small displacement of each fluid particle down the gradient of the particle
// concentration, applied every few steps, that keeps the particle distribution uniform. A disordered
// distribution scatters a propagating wave into particle noise (docs/validation/regular_slope.md: a flat
// tank filled with jittered particles loses a wave eight times faster, whatever the artificial viscosity).
// Fickian form of Lind et al. (2012), J. Comput. Phys. 231, with the velocity-scaled diffusion coefficient
// of Skillen et al. (2013), Comput. Methods Appl. Mech. Engrg. 265; at and near the free surface (found by
// the divergence of position, Lee et al. 2008) only the component along the surface is kept. The formulas are
// kern/shifting.hpp.
#include <vector>

#include "sphflume/kern/kernels.hpp"
#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/solver/rates.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

struct ShiftParams {
  double h = 0.0, dx = 0.0;
  double coefficient = 2.0;        // A
  double surface_threshold = 1.5;  // div r below this: a free-surface particle (2 in the interior, 2D)
  KernelKind kernel = KernelKind::wendland_c2;
  bool correct_velocity = false;   // u <- u + (delta r . grad) u: the particle takes the flow's velocity where it lands
  // rho_i <- rho_i + sum_j m (dr_i - dr_j) . grad_i W_ij (walls dr = 0), the continuity equation's change for the
  // displacement, for the fluid particles inside the water (not at or next to the surface or a wall)
  bool update_density = false;
  // next to a wall only the part along it: the normal is the wall neighbours' part of grad C
  bool along_walls = false;
};

// The shift itself, from the sums that the rates pass built with shifting on (solver/rates.hpp ShiftSumArrays).
class ParticleShifter {
 public:
  explicit ParticleShifter(const ShiftParams& p) : prm_(p) {}
  // Sized for n particles; where the rates pass writes its sums.
  ShiftSumArrays sums(std::size_t n);
  // Shift the fluid particles by -D grad C for a time dt (their speeds set D), keeping only the part along
  // the surface at and next to it. `g` must hold the current order (neighbours of surface particles).
  void apply(Particles& P, const NeighbourGrid& g, double dt);
  std::size_t bytes() const {
    return (gx_.capacity() + gz_.capacity() + div_.capacity() + nx_.capacity() + nz_.capacity() + udx_.capacity() +
            udz_.capacity() + wdx_.capacity() + wdz_.capacity() + lxx_.capacity() + lxz_.capacity()) * sizeof(float) +
           (sx_.capacity() + sz_.capacity() + wx_.capacity() + wz_.capacity()) * sizeof(double);
  }
  // Per particle, from the last sums: the divergence of position (2 inside the fluid in 2D).
  const std::vector<float>& position_divergence() const { return div_; }

 private:
  ShiftParams prm_;
  std::vector<float> gx_, gz_, div_, nx_, nz_;  // grad C, div r, normal taken from the surface neighbours
  std::vector<float> udx_, udz_, wdx_, wdz_;    // velocity gradient
  std::vector<float> lxx_, lxz_;                // kernel-gradient matrix (with div_)
  std::vector<double> sx_, sz_;                 // this shift's displacement
  std::vector<double> wx_, wz_;                 // the wall normal, with along_walls
};

}  // namespace sphflume
