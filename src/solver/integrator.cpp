#include "sphflume/solver/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sphflume/kern/timestep.hpp"
#include "sphflume/solver/boundary_models.hpp"
#include "sphflume/solver/gradient_correction.hpp"
#include "sphflume/sweep/particle_record.hpp"

namespace sphflume {

// From this h / dx on, the pair sweep takes each particle's pairs in vectorised blocks: measured on the
// 2-core development machine (docs/validation/performance.md), blocks are 16-31% faster at
// h = 2 dx (about 25 pairs per particle and sweep) and 8-16% slower at h = 1.39 dx (about 12).
constexpr double kPairBlocksFromHOverDx = 1.6;

Integrator::Integrator(const FlumeParameters& par, Flume flume, std::unique_ptr<BoundaryMotion> paddle)
    : par_(par),
      wall_density_evolves_(with_boundary_model(par.numerics.boundary, [](auto bm) { return decltype(bm)::wall_density_evolves; })),
      P_(std::move(flume.particles)), normal_x_(std::move(flume.normal_x)),
      normal_z_(std::move(flume.normal_z)), paddle_(std::move(paddle)) {
  const Numerics& nm = par.numerics;
  const double margin = (nm.boundary_layers + 2) * nm.dx + 2.0 * nm.h;
  double zlo = 0.0;
  for (const auto& b : par.tank.bed) zlo = std::min(zlo, b.z);
  grid_ = NeighbourGrid(-margin, par.tank.length + margin, zlo - margin, par.tank.height + margin,
                        2.0 * nm.h);
  rates_ = select_rates(nm.kernel, nm.boundary, nm.diffusion, false, nm.xsph());
  prm_.h = nm.h;
  prm_.pair_blocks = nm.h / nm.dx >= kPairBlocksFromHOverDx;
  prm_.alpha = nm.alpha;
  prm_.alpha_wall = nm.alpha_wall;
  prm_.xsph_epsilon = nm.xsph_epsilon;
  prm_.gravity = par.fluid.gravity;
  prm_.delta = nm.diffusion == DiffusionKind::none ? 0.0 : nm.delta;
  prm_.eos = flume.eos;
  prm_.wall_pressure_floor = floors_wall_pressure(nm);
  prm_.wall_spacing = flume.wall_spacing;
  prm_.wall_viscosity = nm.wall_viscosity;
  prm_.still_water_level = par.surface_level();
  prm_.still_water_depth = std::max(par.max_depth(), nm.dx);
  if (nm.shifting) {
    shifter_.emplace(ShiftParams{nm.h, nm.dx, nm.shift_coefficient, nm.shift_surface_threshold, nm.kernel,
                                 nm.shift_correct_velocity, nm.shift_updates_density, nm.shift_along_walls});
    rates_with_shift_sums_ = select_rates(nm.kernel, nm.boundary, nm.diffusion, true, nm.xsph());
    prm_.shift = shifter_->sums(P_.size());
  }
  if (nm.viscous_stress())
    stress_.emplace(ViscousStressParams{nm.kernel, nm.h, nm.dx, nm.laminar_viscosity, nm.smagorinsky, nm.yoshizawa});
  if (nm.k_epsilon) {
    KEpsilonParams kp;
    kp.kernel = nm.kernel;
    kp.h = nm.h;
    kp.laminar = nm.laminar_viscosity;
    kp.production = nm.turbulence_production;
    kp.floor = {nm.turbulence_k_min, k_epsilon_dissipation(kp.c, nm.turbulence_k_min, nm.turbulence_viscosity_min)};
    turbulence_.emplace(kp, P_.size());
  }
  if (nm.breaking)
    breaking_.emplace(BreakingParams{nm.kernel, nm.h, par.fluid.gravity, 2.0 * nm.h, nm.breaking_constants,
                                   nm.breaking_stress}, par.tank,
                      par.fluid, nm.dx);
  if (paddle_) {
    rest_x_ = P_.x;
    rest_z_ = P_.z;
    move_boundaries(0.0);
  }
  sort();  // probes may read the state before the first step
}

void Integrator::move_boundaries(double t) {
  if (!paddle_) return;
  const MotionState s = paddle_->advance_to(t);
  paddle_state_ = s;
  for (std::size_t i = 0; i < P_.size(); ++i)
    if (P_.kind[i] == Kind::paddle) {
      P_.x[i] = rest_x_[i] + s.x;
      P_.z[i] = rest_z_[i] + s.z;
      P_.u[i] = s.u;
      P_.w[i] = s.w;
    }
}

// Dynamic boundary densities are kept at or above rho0 so that a wall never pulls fluid towards it
// (the same guard DualSPHysics applies to its boundary particles), unless the scene floors the walls'
// pressure instead (WallSuctionGuard).
void Integrator::clamp_boundary_density() {
  const double rho0 = par_.fluid.rho0;
  // boundary.no_suction = "pressure": the fixed walls' pressure is floored instead; the paddle keeps the floor
  const bool fixed_walls_too = !prm_.wall_pressure_floor;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P_.size(); ++i) {
    const bool floored = P_.kind[i] == Kind::paddle || (P_.kind[i] == Kind::boundary && fixed_walls_too);
    if (floored && P_.rho[i] < rho0) P_.rho[i] = rho0;
  }
}

void Integrator::evaluate(bool with_shift_sums, bool with_sources, bool refresh_halo) {
  prm_.normal_x = normal_x_.empty() ? nullptr : normal_x_.data();
  prm_.normal_z = normal_z_.empty() ? nullptr : normal_z_.data();
  prm_.paddle_ax = paddle_state_.ax;
  prm_.paddle_az = paddle_state_.az;
  const RatesFn rates = with_shift_sums ? rates_with_shift_sums_ : rates_;
  if (par_.numerics.gradient_correction) {
    gradient_corrections(P_, grid_, par_.numerics.kernel, par_.numerics.h, correction_volume_, correction_);
    prm_.correction = correction_.data();
  }
  if (refresh_halo && domain_) {
    // the halo's copies take their owners' state while the pairs of the owned interior, which read none of
    // them, are evaluated
    const bool overlap = halo_overlap_ && interior_.which == EvaluationPart::interior;
    domain_->begin_halo_refresh(P_, evolving_arrays());
    if (overlap) rates(P_, grid_, prm_, interior_);
    domain_->finish_halo_refresh(P_, evolving_arrays());
    rates(P_, grid_, prm_, overlap ? EvaluationPart{EvaluationPart::rest, interior_.first, interior_.last} : EvaluationPart{});
  } else {
    rates(P_, grid_, prm_, EvaluationPart{});
  }
  if (stress_) stress_->add_to_rates(P_, grid_);
  if (turbulence_) turbulence_->add_to_rates(P_, grid_, with_sources);
  if (breaking_) breaking_->add_to_rates(P_, grid_);
}

std::size_t Integrator::overlapped_particles() const {
  if (!halo_overlap_ || interior_.which != EvaluationPart::interior) return 0;
  const auto at = [&](int cx) { return grid_.cell_start[static_cast<std::size_t>(cx) * grid_.ncz]; };
  return at(interior_.last) - at(interior_.first);  // the columns hold owned particles only
}

// Particle i's force and Courant-viscous limits (Monaghan & Kos 1999) from the last evaluation's rates and
// sound speeds; infinite where the condition does not apply to it.
Integrator::ParticleStepLimits Integrator::step_limits(std::size_t i) const {
  const double h = par_.numerics.h, inf = std::numeric_limits<double>::infinity();
  const bool fluid = P_.kind[i] == Kind::fluid;
  return {fluid ? dt_force(h, std::hypot(P_.ax[i], P_.az[i])) : inf,
          fluid || has_wall_rows(par_.numerics.boundary) ? dt_courant_viscous(h, P_.c[i], P_.max_mu[i]) : inf};
}

double Integrator::time_step_limit() const {
  if (par_.time.fixed_dt) return *par_.time.fixed_dt;
  double dtf = std::numeric_limits<double>::infinity(), dtcv = dtf;
#pragma omp parallel for reduction(min : dtf, dtcv) schedule(static)
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!owns(i)) continue;  // a halo copy's rates miss the neighbours beyond the halo
    const ParticleStepLimits l = step_limits(i);
    dtf = std::min(dtf, l.force);
    dtcv = std::min(dtcv, l.courant_viscous);
  }
  if (domain_) {
    dtf = domain_->min_over_parts(dtf);
    dtcv = domain_->min_over_parts(dtcv);
  }
  double dt = monaghan_kos_1999_dt(par_.time.cfl, dtf, dtcv);
  if (has_eddy_viscosity()) dt = std::min(dt, dt_viscous_diffusion(par_.numerics.h, largest_viscosity()));
  return dt;
}

// nu_0 plus the largest eddy viscosity of the viscous stresses or the k-epsilon closure: over the owned particles
// and every process in a shared run (a halo copy's velocity gradient misses its neighbours beyond the halo).
double Integrator::largest_viscosity() const {
  if (!domain_)
    return std::max({stress_ ? stress_->largest_viscosity() : 0.0, turbulence_ ? turbulence_->largest_viscosity() : 0.0,
                     breaking_ ? par_.numerics.laminar_viscosity + breaking_->largest_viscosity() : 0.0});
  double nu = 0.0;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!owns(i) || P_.kind[i] != Kind::fluid) continue;
    if (stress_) nu = std::max(nu, stress_->eddy_viscosity(P_, i));
    if (turbulence_) nu = std::max(nu, turbulence_->eddy_viscosity(i));
  }
  return par_.numerics.laminar_viscosity + domain_->max_over_parts(nu);
}

Integrator::TimeStepSetter Integrator::time_step_setter() const {
  if (par_.time.fixed_dt) return {"fixed", 0, *par_.time.fixed_dt};
  TimeStepSetter s{"", 0, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!owns(i)) continue;
    const ParticleStepLimits l = step_limits(i);
    if (l.force < s.limit) s = {"force", i, l.force};
    if (l.courant_viscous < s.limit) s = {"Courant-viscous", i, l.courant_viscous};
  }
  // one diffusion limit for all the added viscosities, named after the first of them the scene has
  const double v = has_eddy_viscosity() ? dt_viscous_diffusion(par_.numerics.h, largest_viscosity()) / par_.time.cfl
                                        : std::numeric_limits<double>::infinity();
  if (v < s.limit) {
    if (stress_) {
      s = {"viscous diffusion", s.index, v};
    } else if (turbulence_) {
      const std::vector<double> nu_t = turbulence_->eddy_viscosities(P_);
      s = {"eddy viscosity", static_cast<std::size_t>(std::max_element(nu_t.begin(), nu_t.end()) - nu_t.begin()), v};
    } else {
      s = {"breaking", s.index, v};
    }
  }
  return s;
}

std::size_t Integrator::bytes() const {
  std::size_t b = grid_.bytes() + (shifter_ ? shifter_->bytes() : 0) + (stress_ ? stress_->bytes() : 0) +
                  (turbulence_ ? turbulence_->bytes() : 0) + (breaking_ ? breaking_->bytes() : 0);
  for (const auto* v : {&P_.x, &P_.z, &P_.u, &P_.w, &P_.rho, &P_.x0, &P_.z0, &P_.u0, &P_.w0, &P_.rho0, &P_.ax, &P_.az,
                        &P_.drho, &P_.xu, &P_.xw, &P_.p, &P_.pr, &P_.c, &normal_x_, &normal_z_, &rest_x_, &rest_z_})
    b += v->capacity() * sizeof(double);
  b += P_.max_mu.capacity() * sizeof(float) + P_.kind.capacity() * sizeof(Kind) + P_.id.capacity() * sizeof(std::int32_t);
  return b;
}

// Each owned particle's pair candidates, the particles in its 3 x 3 cells of the last sort: its share of the
// pair sweep's work (0 for a halo copy).
std::vector<double> Integrator::pair_candidates() const {
  std::vector<double> n(P_.size(), 0.0);
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!owns(i)) continue;
    const int c = static_cast<int>(grid_.cell_of[i]);
    NeighbourGrid::Range r[3];
    grid_.stencil(c / grid_.ncz, c % grid_.ncz, r);
    for (const auto& q : r) n[i] += q.end - q.begin;
  }
  return n;
}

void Integrator::restore_step_start() {
  P_.x = P_.x0; P_.z = P_.z0; P_.u = P_.u0; P_.w = P_.w0; P_.rho = P_.rho0;
  if (turbulence_) turbulence_->restore_step_start();
  t_ = t_start_;
}

void Integrator::remove_particles(const std::vector<std::size_t>& indices) {
  if (indices.empty()) return;
  std::vector<char> drop(P_.size(), 0);
  for (std::size_t i : indices) {
    if (!owns(i)) throw std::logic_error("remove_particles: particle id " + std::to_string(P_.id[i]) + " is a halo copy");
    drop[i] = 1;
  }
  if (domain_) domain_->erase(drop);
  for (auto* v : {&normal_x_, &normal_z_, &rest_x_, &rest_z_}) erase_flagged(*v, drop);
  if (turbulence_)
    for (auto* v : turbulence_->particle_arrays(true)) erase_flagged(*v, drop);
  P_.erase(drop);
  prm_.normal_x = normal_x_.empty() ? nullptr : normal_x_.data();
  prm_.normal_z = normal_z_.empty() ? nullptr : normal_z_.data();
  // The grid must index the shorter arrays at once (gauges and probes read it before the next step), and
  // the step-start copies must follow the permutation (restore_step_start may come before that step).
  sort(true);
}

std::vector<std::vector<double>*> Integrator::particle_arrays(bool with_step_start) {
  std::vector<std::vector<double>*> a;
  if (with_step_start) a = {&P_.x0, &P_.z0, &P_.u0, &P_.w0, &P_.rho0};
  if (!normal_x_.empty()) { a.push_back(&normal_x_); a.push_back(&normal_z_); }
  if (!rest_x_.empty()) { a.push_back(&rest_x_); a.push_back(&rest_z_); }
  if (turbulence_)
    for (auto* v : turbulence_->particle_arrays(with_step_start)) a.push_back(v);
  return a;
}

// What a halo copy refreshes beside x, z, u, w, rho: k and epsilon.
std::vector<std::vector<double>*> Integrator::evolving_arrays() {
  return turbulence_ ? turbulence_->particle_arrays(false) : std::vector<std::vector<double>*>{};
}

bool Integrator::sort(bool with_step_start) {
  std::vector<std::vector<double>*> extra = particle_arrays(with_step_start);
  if (!domain_) return grid_.sort(P_, extra);
  for (auto* v : domain_->sorted_arrays()) extra.push_back(v);
  const bool moved = grid_.sort(P_, extra);
  domain_->sorted();
  std::vector<char> owned(P_.size());
  for (std::size_t i = 0; i < P_.size(); ++i) owned[i] = domain_->owns(i);
  interior_ = interior_columns(grid_, owned);
  return moved;
}

void Integrator::share(ParticleDomain& domain) {
  // a halo copy's moment matrix would miss its neighbours beyond the halo
  if (par_.numerics.gradient_correction)
    throw std::invalid_argument("sph.gradient_correction = true: not built for a run shared among processes; run it "
                                "in one process");
  // a column's sums would miss the particles of the other processes
  if (breaking_)
    throw std::invalid_argument("[breaking]: not built for a run shared among processes; run it in one process");
  // a ghost node up to 2 (layers - 1/2) dx inside the water reads beyond what the evaluation's interior reads
  if (par_.numerics.boundary == BoundaryModelKind::mdbc)
    throw std::invalid_argument("boundary.model = \"mdbc\": not built for a run shared among processes; run it in "
                                "one process");
  domain_ = &domain;
  domain_->take_own_part(P_, particle_arrays(false));
  sort();
}

// phi = phi(step start) + tau * rate for the fluid, and the density of dynamic boundary particles.
void Integrator::advance_from_step_start(double tau) {
  const std::size_t n = P_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P_.kind[i] == Kind::fluid) {
      P_.x[i] = P_.x0[i] + tau * P_.xu[i];
      P_.z[i] = P_.z0[i] + tau * P_.xw[i];
      P_.u[i] = P_.u0[i] + tau * P_.ax[i];
      P_.w[i] = P_.w0[i] + tau * P_.az[i];
      P_.rho[i] = P_.rho0[i] + tau * P_.drho[i];
    } else if (wall_density_evolves_) {
      P_.rho[i] = P_.rho0[i] + tau * P_.drho[i];
    }
  }
}

StepReport Integrator::step(double dt_max) {
  StepReport rep;
  // the particles that crossed a cut during the last step go to their new owner, and the halo is built anew;
  // every so often the cuts move first, to share the pair work evenly
  if (domain_) {
    const long every = domain_->balance_every();
    if (every > 0 && steps_ > 0 && steps_ % every == 0) domain_->balance(P_, pair_candidates());
    domain_->redistribute(P_, particle_arrays(false));
  }
  rep.resorted = sort();
  if (breaking_) breaking_->update(P_, t_);  // the breaking columns of this step, from its start
  evaluate(false, false);  // the turbulence's sources are the half step's
  const double dt = std::min(time_step_limit(), dt_max);
  rep.dt = dt;
  t_start_ = t_;
  P_.x0 = P_.x; P_.z0 = P_.z; P_.u0 = P_.u; P_.w0 = P_.w; P_.rho0 = P_.rho;
  if (turbulence_) turbulence_->save_step_start();
  const std::size_t n = P_.size();
  const double half = 0.5 * dt;
  // Shifting (every `shift_every` steps): its sums come with the half-step rates, the shift follows the
  // corrector and covers the time since the last one.
  const bool shift_now = shifter_ && (steps_ + 1) % par_.numerics.shift_every == 0;

  // predictor: half step with the rates at t
  advance_from_step_start(half);
  if (wall_density_evolves_) clamp_boundary_density();
  move_boundaries(t_ + half);
  // The halo's copies take their owners' half-step state: their own rates miss the neighbours beyond the
  // halo. The corrector needs no refresh before the shift: with the half step's rates right within two
  // supports of a cut, so are the copies' corrected positions, and the shift reads no further.
  evaluate(shift_now, true, true);

  if (par_.time.integrator == IntegratorKind::predictor_corrector) {
    // corrector and extrapolation phi^{n+1} = 2 phi^{n+1/2} - phi^n, i.e. phi^n + dt * rate(n+1/2)
    advance_from_step_start(dt);
  } else {
    // symplectic corrector: kick with the half-step forces, drift the second half with the new velocity;
    // density by the exact solution of d rho/dt = -rho div u. The XSPH correction c = xu - u enters the
    // position over the whole step at the half step, x^n + dt (u^n + u^{n+1}) / 2 + dt c^{n+1/2}: the
    // predictor's c^n and the half step's c^{n+1/2}, half a step each (the DualSPHysics form), would be first
    // order in c (tests/solver/integrator_test.cpp measures the order).
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P_.kind[i] == Kind::fluid || wall_density_evolves_) {
        const double eps = -P_.drho[i] / P_.rho[i] * dt;
        P_.rho[i] = P_.rho0[i] * (2.0 - eps) / (2.0 + eps);
      }
      if (P_.kind[i] == Kind::fluid) {
        const double un = P_.u0[i] + dt * P_.ax[i], wn = P_.w0[i] + dt * P_.az[i];
        P_.x[i] = P_.x0[i] + half * (P_.u0[i] + un) + dt * (P_.xu[i] - P_.u[i]);
        P_.z[i] = P_.z0[i] + half * (P_.w0[i] + wn) + dt * (P_.xw[i] - P_.w[i]);
        P_.u[i] = un;
        P_.w[i] = wn;
      }
    }
  }
  if (wall_density_evolves_) clamp_boundary_density();
  // k and epsilon over the step with the half step's production and diffusion
  if (turbulence_) turbulence_->advance(P_, dt);
  if (shifter_) {
    unshifted_time_ += dt;
    if (shift_now) {
      shifter_->apply(P_, grid_, unshifted_time_);
      unshifted_time_ = 0.0;
    }
  }
  if (par_.damping) {
    // the sponge layer (kern/damping.hpp) on the fluid velocity after every step
    const DampingZone d = *par_.damping;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (P_.kind[i] == Kind::fluid) {
        const double f = sponge_factor(d, P_.x[i], dt);
        P_.u[i] *= f;
        P_.w[i] *= f;
      }
  }
  t_ += dt;
  move_boundaries(t_);
  ++steps_;
  // between steps the halo is current too: the gauges and probes read it
  if (domain_) domain_->refresh_halo(P_, evolving_arrays());
  return rep;
}

}  // namespace sphflume
