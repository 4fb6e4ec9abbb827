#pragma once
// In-run measurements from the particles, as a laboratory records them.
// - Fluid fraction phi(x, z) = sum_j V_j W(|x - x_j|, h) over fluid particles (V_j = m / rho_j): 1 inside the
//   fluid, falling through 0.5 across the free surface.
// - Free-surface gauge at x: phi is sampled upwards from the bed in steps of dx/4; the gauge is wet where phi
//   reaches 0.5 within 2 dx of the bed, and the surface is where it then first falls below 0.5 (linear
//   interpolation between samples). The first crossing from below ignores spray and droplets above.
// - Velocity probe at (x, z): the Shepard-normalised interpolation sum V_j u_j W / sum V_j W; dry (NaN) where
//   phi < 0.5, i.e. above the free surface as the gauge defines it.
// - Pressure sensor at (x, z): the Shepard-normalised interpolation sum V_j P_j W / sum V_j W of the fluid's
//   pressure (P_j by the EOS of rho_j), 0 where no fluid particle is within the kernel support (a dry sensor reads
//   the atmosphere). On a wall's face the support holds fluid on one side only; the normalisation makes the
//   sample the kernel-weighted mean of the fluid next to the wall, whose height is the sensor's to first order.
#include <limits>

#include "sphflume/kern/eos.hpp"
#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/io/scene.hpp"

namespace sphflume {

struct ProbeSample {
  double phi = 0.0;  // fluid fraction
  double u = std::numeric_limits<double>::quiet_NaN();
  double w = std::numeric_limits<double>::quiet_NaN();
  double p = 0.0;  // pressure, Shepard-normalised wherever any fluid is in reach [Pa]
};

// Everything the probes need, fixed for a run.
struct ProbeContext {
  KernelKind kernel = KernelKind::cubic_spline;
  double h = 0.0, dx = 0.0;
  TaitEos eos;  // the pressure sensors' P(rho)
};

ProbeSample sample_point(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z);

// Pressure [Pa] at a sensor at (x, z).
double sensor_pressure(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z);

// Free-surface elevation (absolute z) at x above a bed at z_bed, scanning up to z_top; NaN when dry.
double free_surface_z(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z_bed,
                      double z_top);

}  // namespace sphflume
