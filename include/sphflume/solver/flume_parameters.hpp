#pragma once
// What the solver needs of a scene, resolved and checked by the loader (io/scene.hpp extends it with what
// the outputs, the gauges and the paddle's wave need): the tank, the water at rest, the numerics, time
// control, the stability watch's settings, a piston paddle's stroke and a damping zone. Plain structs in SI
// units; nothing here knows the TOML reader or wave theory.
#include <cmath>
#include <optional>
#include <vector>

#include "sphflume/kern/damping.hpp"
#include "sphflume/kern/density_diffusion.hpp"
#include "sphflume/kern/breaking_viscosity.hpp"
#include "sphflume/kern/k_epsilon.hpp"
#include "sphflume/kern/kernels.hpp"

namespace sphflume {

// dynamic: wall particles whose density follows the continuity equation (Dalrymple & Knio 2000);
// mdbc: the same particles, their density from the fluid at a ghost node mirrored through the wall (English
// et al. 2022); extrapolated: the same particles with the pressure extrapolated from the fluid (Adami, Hu & Adams 2012);
// repulsive: a force row (Monaghan & Kos 1999) with optional kernel-completion rows.
enum class BoundaryModelKind { dynamic, extrapolated, repulsive, mdbc };  // mdbc last: fingerprints keep the others' numbers
// The wall is rows of particles on the fluid's lattice (built, shifted and time-stepped alike).
constexpr bool has_wall_rows(BoundaryModelKind b) { return b != BoundaryModelKind::repulsive; }
// Dynamic boundary rows: `lattice` continues the fluid lattice (rows (k+1/2) dx behind the wall);
// `staggered` is the SPHysics arrangement (rows (k+1) dx/2 behind the wall, shifted dx/2 along it).
enum class BoundaryArrangement { lattice, staggered };
// How a dynamic wall is kept from pulling the fluid towards it. `density`: its density is kept at or above
// rho0 (DualSPHysics' guard). Where the water leaves a wall and comes back (the swash, the troughs of the
// surf zone) that guard ratchets: each time the continuity equation would take the wall under rho0 the clamp
// keeps what the water's return then adds on top, and the wall's density and the gap before it grow wave by
// wave (docs/validation/surf_zone.md). `pressure`: a fixed wall's density follows the continuity equation
// freely, so a wall the water left regains its density as the water returns, and its pressure is kept at or
// above 0; the paddle keeps the density floor (its strokes uncover and cover its face every period). mDBC
// walls, whose density is taken afresh from the fluid each evaluation, apply either guard to all their
// particles, the paddle's too, without a memory.
enum class WallSuctionGuard { density, pressure };
enum class IntegratorKind { predictor_corrector, symplectic };
// Rows of the level fill: `lattice` dz apart at every depth; `hydrostatic` each as thick as its particle's
// volume at the hydrostatic density (solver/flume.cpp hydrostatic_rows).
enum class FillRows { lattice, hydrostatic };

struct BedPoint { double x, z; };

struct Tank {
  double length = 1.0;   // end walls at x = 0 and x = length
  double height = 1.0;   // top of the walls, above z = 0
  std::vector<BedPoint> bed;  // piecewise linear, x increasing, covering [0, length]
  double bed_z(double x) const;  // bed elevation at x (constant extrapolation)
};

struct FluidBlock { double x_min, x_max, z_min, z_max; };

struct Fluid {
  std::optional<double> level;      // still-water level: fill the whole tank below it
  std::vector<FluidBlock> blocks;   // or boxes (a dam-break column), above the bed
  double rho0 = 1000.0;
  double gravity = 9.81;
  // The surface of the water at rest over x: the still level, or the top of a block within `reach` of x,
  // whichever is higher; -infinity where neither covers x.
  double surface_at(double x, double reach = 0.0) const;
};

struct Numerics {
  double dx = 0.02;
  double jitter = 0.0;        // random displacement of the level fill, a fraction of dx (robustness tests)
  FillRows fill_rows = FillRows::lattice;
  KernelKind kernel = KernelKind::cubic_spline;
  double h = 0.0;             // resolved smoothing length
  double gamma = 7.0;
  double c0 = 0.0;            // resolved sound speed
  double alpha = 0.01;
  double alpha_wall = 0.01;     // artificial viscosity of fluid-wall pairs (the dynamic boundary's bed friction)
  // the physical viscous stresses (solver/viscous_stress.hpp), beside or instead of the artificial viscosity
  double laminar_viscosity = 0.0;  // nu_0 [m^2/s] (Lo & Shao 2002)
  double smagorinsky = 0.0;        // C_s of the SPS eddy viscosity (Dalrymple & Rogers 2006); 0: none
  double yoshizawa = 0.0066;       // C_I of the SPS stress's isotropic part
  bool viscous_stress() const { return laminar_viscosity > 0.0 || smagorinsky > 0.0; }
  // [turbulence] (present = on): the k-epsilon closure, solver/k_epsilon.hpp
  bool k_epsilon = false;
  TurbulenceProduction turbulence_production = TurbulenceProduction::vorticity;
  double turbulence_k_min = 1e-6;            // the initial and smallest k [m^2/s^2]
  double turbulence_viscosity_min = 1e-6;    // the eddy viscosity at the floor [m^2/s]: epsilon's floor
  // [breaking] (present = on): the breaking model of Kennedy et al. (2000), solver/breaking_viscosity.hpp
  bool breaking = false;
  BreakingConstants breaking_constants;
  BreakingStress breaking_stress = BreakingStress::particle_viscosity;
  double xsph_epsilon = 0.5;
  bool xsph() const { return xsph_epsilon > 0.0; }  // at 0 the pair loop is built without the XSPH sums
  bool gradient_correction = false;  // Bonet & Lok (1999) in the pressure gradient (solver/gradient_correction.hpp)
  DiffusionKind diffusion = DiffusionKind::none;
  double delta = 0.1;
  BoundaryModelKind boundary = BoundaryModelKind::dynamic;
  int boundary_layers = 2;
  BoundaryArrangement arrangement = BoundaryArrangement::lattice;
  WallSuctionGuard wall_guard = WallSuctionGuard::density;  // dynamic walls
  double wall_viscosity = 2e-4;  // repulsive model: kinematic viscosity of the wall friction [m^2/s]
  // [shifting] (present = on): Fickian particle shifting, solver/shifting.hpp
  bool shifting = false;
  double shift_coefficient = 2.0;        // A in D = A h |u| dt
  double shift_surface_threshold = 1.5;  // divergence of position below which a particle is on the surface
  int shift_every = 1;                   // steps between shifts (each shift uses the time since the last)
  bool shift_correct_velocity = false;   // carry the velocity to the shifted position (Taylor step)
  bool shift_updates_density = false;    // the shift's displacement enters the density as a motion would
  bool shift_along_walls = false;        // next to a wall only the part of the shift along it
};

// The walls' pressure is floored at 0 and their density left free (boundary.no_suction = "pressure" on
// dynamic walls, whose density follows the continuity equation, or on mDBC walls): the one place the
// integrator, the rates and the stability watch take it from.
inline bool floors_wall_pressure(const Numerics& n) {
  return (n.boundary == BoundaryModelKind::dynamic || n.boundary == BoundaryModelKind::mdbc) &&
         n.wall_guard == WallSuctionGuard::pressure;
}

struct TimeControl {
  double end = 1.0;
  IntegratorKind integrator = IntegratorKind::predictor_corrector;
  double cfl = 0.2;
  std::optional<double> fixed_dt;
  double dt_min = 1e-7;   // stability floor
};

// What the watch does with a fluid particle that has left the fluid region (outside the tank or inside the
// bed): stop the run (the default), or take the particle out and go on, as DualSPHysics does with its
// "excluded" particles; each one taken out is reported in run.json.
enum class LeakAction { stop, remove };

struct Stability {
  double density_band = 0.3;  // allowed rho in [rho0 (1 - band), rho0 (1 + band)], fluid and walls
  double density_warning = 0.03;  // a deviation past rho0 (1 +- this) is reported at the run's end
  LeakAction leaked = LeakAction::stop;
};

// A piston paddle at the offshore end instead of a wall, x = 0 at rest, moving in +x (its motion is a
// BoundaryMotion). The bed reaches behind its rest position by its stroke limit (inf: none given).
struct PistonPaddle {
  double stroke_limit = INFINITY;
};

struct FlumeParameters {
  Tank tank;
  Fluid fluid;
  Numerics numerics;
  TimeControl time;
  Stability stability;
  std::optional<PistonPaddle> piston;  // set with the scene's [paddle]
  std::optional<DampingZone> damping;  // [damping]: a sponge layer at the far end
  double max_depth() const;      // deepest fluid column at rest, for c0 and the Monaghan-Kos depth scale
  double surface_level() const;  // highest still-water / block top
};

}  // namespace sphflume
