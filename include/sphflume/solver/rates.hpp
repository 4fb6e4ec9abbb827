#pragma once
// The SPH rates of one evaluation: continuity, momentum (pressure, artificial viscosity, gravity, boundary
// force), XSPH velocity, optional density diffusion, and the per-particle terms of the time-step limit.
// The pair loop is specialised at compile time on kernel, boundary model and density diffusion; the
// scene's choice picks one instantiation once, outside the particle loop.
#include <vector>

#include "sphflume/kern/eos.hpp"
#include "sphflume/kern/gradient_correction.hpp"
#include "sphflume/kern/shifting.hpp"
#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

// Where the rates pass writes the particle-shifting sums (kern/shifting.hpp ShiftSum): one float per particle
// and field, in arrays the ParticleShifter owns (solver/shifting.hpp).
struct ShiftSumArrays {
  float *gx = nullptr, *gz = nullptr, *div = nullptr;
  float *udx = nullptr, *udz = nullptr, *wdx = nullptr, *wdz = nullptr;
  float *lxx = nullptr, *lxz = nullptr;
  double W_dx = 1.0;  // the kernel at the particle spacing, for the close-pair weight

  void clear(std::size_t i) const {
    gx[i] = gz[i] = div[i] = udx[i] = udz[i] = wdx[i] = wdz[i] = lxx[i] = lxz[i] = 0.0f;
  }
  void add(std::size_t i, const ShiftSum& s) const {
    gx[i] += static_cast<float>(s.gx); gz[i] += static_cast<float>(s.gz); div[i] += static_cast<float>(s.div);
    udx[i] += static_cast<float>(s.udx); udz[i] += static_cast<float>(s.udz);
    wdx[i] += static_cast<float>(s.wdx); wdz[i] += static_cast<float>(s.wdz);
    lxx[i] += static_cast<float>(s.lxx); lxz[i] += static_cast<float>(s.lxz);
  }
};

struct RateParams {
  double h = 0.0;
  double alpha = 0.0;
  double alpha_wall = 0.0;  // for fluid-wall pairs
  double xsph_epsilon = 0.0;
  double gravity = 9.81;
  double delta = 0.0;      // density diffusion coefficient
  TaitEos eos;
  // boundary.no_suction = "pressure": a fixed dynamic wall's pressure is max(0, P(rho)) and its density is free
  bool wall_pressure_floor = false;
  // repulsive boundary model (normal_x/z: the force row's normals, nullptr for the other models)
  const double* normal_x = nullptr;
  const double* normal_z = nullptr;
  double wall_spacing = 0.0;
  double wall_viscosity = 0.0;
  double still_water_level = 0.0;  // z of the still-water surface, for eps(z) of Monaghan & Kos
  double still_water_depth = 1.0;
  double paddle_ax = 0.0, paddle_az = 0.0;  // the paddle's acceleration, for its kernel-completion rows
  ShiftSumArrays shift;  // used by the instantiation with shifting only
  // Each particle's kernel gradient correction (solver/gradient_correction.hpp) for the pressure gradient, or
  // nullptr: the plain kernel gradient. With it the sweep goes pair by pair whatever pair_blocks says.
  const Symmetric2* correction = nullptr;
  // Take each particle's pairs as vectorised blocks (sweep/pair_sweep.hpp) where the pair formula
  // allows it. Faster with many neighbours, slower with few (measured, docs/validation/performance.md:
  // 16-31% faster at h = 2 dx, 8-16% slower at h = 1.39 dx): the integrator sets it from h / dx.
  bool pair_blocks = false;
};

// One evaluation in two parts, so that a shared run can evaluate its interior while the halo's refresh is on
// its way (solver/integrator.cpp). `interior` takes the pairs of the cell columns [first, last) (each column
// with the next, as the pair sweep does) and reads only the particles of the columns [first - 1, last + 2);
// `rest` completes the same evaluation after it. `whole` is both at once, the one-process evaluation.
struct EvaluationPart {
  enum Which { whole, interior, rest } which = whole;
  int first = 0, last = 0;
};

// The interior part of an evaluation over the run of cell columns holding only particles with `current[i]`
// (a shared run's own particles, whose state needs no message) that holds the most particles; whole when no
// run is long enough.
EvaluationPart interior_columns(const NeighbourGrid& g, const std::vector<char>& current);

using RatesFn = void (*)(Particles&, const NeighbourGrid&, const RateParams&, const EvaluationPart&);

// With `shifting` the pass also fills RateParams::shift (wall-particle boundaries only; nullptr for repulsive).
// Without `xsph` (a scene with xsph_epsilon = 0) it leaves out the XSPH sums: the particles then move with u.
RatesFn select_rates(KernelKind k, BoundaryModelKind b, DiffusionKind d, bool shifting = false, bool xsph = true);

}  // namespace sphflume
