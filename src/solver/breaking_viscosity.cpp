// The breaking model's columns and its pair sweep (solver/breaking_viscosity.hpp).
#include "sphflume/solver/breaking_viscosity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphflume/kern/k_epsilon.hpp"
#include "sphflume/solver/velocity_gradient.hpp"
#include "sphflume/sweep/pair_sweep.hpp"

namespace sphflume {
namespace {

// Fluid pairs where either particle breaks: the viscous term with each particle's eddy viscosity, equal
// and opposite on i and j.
template <class K>
struct BreakingPairLoop {
  static constexpr bool kBlocks = false;
  const double *u, *w, *rho, *nu;
  const Kind* kind;
  double *ax, *az;
  KernelF<K> F_of;
  double m, eta2;

  struct Acc {
    double u, w, rho, nu;
    bool fluid;
    double ax = 0.0, az = 0.0;
  };
  Acc open(std::size_t i) const { return {u[i], w[i], rho[i], nu[i], kind[i] == Kind::fluid}; }
  void close(const Acc& a, std::size_t i) const { ax[i] += a.ax; az[i] += a.az; }
  void pair(Acc& a, std::size_t, std::size_t j, double, double, double r2) const {
    if (!a.fluid || kind[j] != Kind::fluid || a.nu + nu[j] == 0.0) return;
    const double c = variable_viscosity_pair(m, a.nu, nu[j], a.rho, rho[j], F_of(r2), r2, eta2);
    const double fx = c * (a.u - u[j]), fz = c * (a.w - w[j]);
    a.ax += fx; a.az += fz;
    ax[j] -= fx; az[j] -= fz;
  }
};

}  // namespace

BreakingViscosity::BreakingViscosity(const BreakingParams& p, const Tank& tank, const Fluid& fluid, double min_depth)
    : p_(p), min_depth_(min_depth) {
  if (!(p.column_width > 0.0)) throw std::invalid_argument("the breaking model's columns need a positive width");
  const auto n = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(tank.length / p.column_width)));
  still_depth_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double x = column_centre(c);
    still_depth_[c] = std::max(fluid.surface_at(x) - tank.bed_z(x), min_depth);
  }
  depth_.assign(n, 0.0);
  flux_.assign(n, 0.0);
  eta_t_.assign(n, 0.0);
  nu_.assign(n, 0.0);
  term_.assign(n, 0.0);
  start_.assign(n, kNotBreaking);
}

void BreakingViscosity::update(const Particles& P, double t) {
  const std::size_t n = depth_.size();
  std::fill(depth_.begin(), depth_.end(), 0.0);
  std::fill(flux_.begin(), flux_.end(), 0.0);
  const double w = p_.column_width;
  // Each particle's volume shared between the two nearest column centres, in proportion to its distance
  // from them (cloud in cell): on a lattice of spacing dx a column 2h wide holds 3 or 4 particle columns by
  // turns, and counting whole particles would make a uniform stream's flux alternate from column to column.
  const double last = static_cast<double>(n - 1);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const double s = std::clamp(P.x[i] / w - 0.5, 0.0, last);
    const auto c = static_cast<std::size_t>(std::min(std::floor(s), last - 1.0));
    const double f = s - static_cast<double>(c);
    const double v = P.mass / P.rho[i] / w;
    depth_[c] += (1.0 - f) * v;
    flux_[c] += (1.0 - f) * v * P.u[i];
    depth_[c + 1] += f * v;
    flux_[c + 1] += f * v * P.u[i];
  }
  start_before_ = start_;  // the events of the last update (the assignment keeps the buffer)
  const std::vector<double>& before = start_before_;
  largest_ = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    eta_t_[c] = c == 0 || c + 1 == n ? 0.0 : sphflume::rate_of_rise(flux_[c - 1], flux_[c + 1], 2.0 * w);
    // the event of this column or of a neighbour breaking at the last update: the front that moved here
    double inherited = before[c];
    if (c > 0) inherited = std::min(inherited, before[c - 1]);
    if (c + 1 < n) inherited = std::min(inherited, before[c + 1]);
    const bool going_on = inherited != kNotBreaking;
    const double threshold = kennedy_2000_threshold(p_.c, p_.gravity, still_depth_[c], going_on ? t - inherited : 0.0);
    if (depth_[c] > 0.0 && eta_t_[c] > threshold) {
      start_[c] = going_on ? inherited : t;
      nu_[c] = kennedy_2000_eddy_viscosity(p_.c, kennedy_2000_breaking_share(eta_t_[c], threshold), depth_[c], eta_t_[c]);
    } else {
      start_[c] = kNotBreaking;
      nu_[c] = 0.0;
    }
    largest_ = std::max(largest_, nu_[c]);
  }
  if (p_.stress == BreakingStress::depth_integrated) depth_integrated_terms();
}

// Central differences over the two neighbours, as for the rate of rise: a column 2h wide holds 3 or 4
// lattice columns of particles by turns, and a difference between next columns would carry that alternation
// into R_b. The end columns have no rate of rise, so the columns' d R_b w sum to zero (momentum kept). A
// column's depth is taken at least min_depth: in the swash's last particle of water the stress's difference
// over a vanishing depth would be an unbounded acceleration.
void BreakingViscosity::depth_integrated_terms() {
  const std::size_t n = depth_.size();
  const auto stress = [&](std::size_t c) { return c >= n ? 0.0 : kennedy_2000_stress(nu_[c], -eta_t_[c]); };
  for (std::size_t c = 0; c < n; ++c) {
    const double before = c == 0 ? 0.0 : stress(c - 1), after = stress(c + 1);
    term_[c] = depth_[c] > 0.0
                   ? kennedy_2000_breaking_term(before, after, std::max(depth_[c], min_depth_), 2.0 * p_.column_width)
                   : 0.0;
  }
}

double BreakingViscosity::between_centres(const std::vector<double>& v, double s) {
  const double n1 = static_cast<double>(v.size() - 1);
  if (s <= 0.0) return v.front();
  if (s >= n1) return v.back();
  const auto c = static_cast<std::size_t>(s);
  const double f = s - static_cast<double>(c);
  return (1.0 - f) * v[c] + f * v[c + 1];
}

double BreakingViscosity::viscosity_at(double x) const { return between_centres(nu_, x / p_.column_width - 0.5); }

double BreakingViscosity::breaking_term_at(double x) const {
  return between_centres(term_, x / p_.column_width - 0.5);
}

void BreakingViscosity::particle_viscosities(const Particles& P, std::vector<double>& nu) const {
  const std::size_t n = P.size();
  nu.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) nu[i] = P.kind[i] == Kind::fluid ? viscosity_at(P.x[i]) : 0.0;
}

std::vector<double> BreakingViscosity::eddy_viscosities(const Particles& P) const {
  std::vector<double> nu;
  particle_viscosities(P, nu);
  return nu;
}

void BreakingViscosity::add_to_rates(Particles& P, const NeighbourGrid& g) {
  if (largest_ == 0.0) return;
  if (p_.stress == BreakingStress::depth_integrated) {
    const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (P.kind[i] == Kind::fluid) P.ax[i] += breaking_term_at(P.x[i]);
    return;
  }
  particle_viscosities(P, particle_nu_);
  with_kernel(p_.kernel, [&](auto kernel) {
    using K = decltype(kernel);
    BreakingPairLoop<K> loop{P.u.data(), P.w.data(), P.rho.data(), particle_nu_.data(), P.kind.data(),
                             P.ax.data(), P.az.data(), KernelF<K>(p_.h), P.mass, 0.01 * p_.h * p_.h};
    sweep_pairs(P, g, K::support * K::support * p_.h * p_.h, loop);
  });
}

void BreakingViscosity::restore(std::vector<double> event_start) {
  if (event_start.size() != start_.size())
    throw std::runtime_error("the saved breaking events cover " + std::to_string(event_start.size()) +
                             " columns, the scene has " + std::to_string(start_.size()));
  start_ = std::move(event_start);
}

std::size_t BreakingViscosity::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&still_depth_, &depth_, &flux_, &eta_t_, &nu_, &term_, &start_, &start_before_, &particle_nu_})
    b += v->capacity() * sizeof(double);
  return b;
}

}  // namespace sphflume
