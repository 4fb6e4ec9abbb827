#pragma once
// Particle storage: structure of arrays, kept in cell-sorted order by the neighbour grid.
#include <cstdint>
#include <array>
#include <cstddef>
#include <vector>

namespace sphflume {

// Drop the entries flagged in `drop` (one flag per entry), keeping the others' order; an empty vector (an
// array the scene does not use) stays empty.
template <class T>
void erase_flagged(std::vector<T>& v, const std::vector<char>& drop) {
  if (v.empty()) return;
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!drop[i]) v[k++] = v[i];
  v.resize(k);
}

enum class Kind : std::uint8_t { fluid = 0, boundary = 1, paddle = 2 };

struct Particles {
  // state that evolves
  std::vector<double> x, z, u, w, rho;
  // step-start copies (predictor-corrector / symplectic), also the last good state for the stability watch
  std::vector<double> x0, z0, u0, w0, rho0;
  // rates of the last evaluation
  std::vector<double> ax, az, drho, xu, xw;  // xu, xw: XSPH-corrected advection velocity
  std::vector<double> p;                      // pressure of the last evaluation (EOS of rho)
  std::vector<double> pr;                     // p / rho^2 of the last evaluation (pair-loop operand)
  std::vector<double> c;                      // sound speed of the last evaluation (pair-loop operand)
  std::vector<float> max_mu;                  // max_j |mu_ij| for the viscous time-step limit
  // the velocity the viscous term takes (the wall's mirrored fluid velocity): sized by the extrapolated wall
  // model's rates only, empty otherwise
  std::vector<double> uv, wv;
  std::vector<Kind> kind;
  std::vector<std::int32_t> id;
  double mass = 0.0;  // one particle mass for all (rho0 dx^2)

  std::size_t size() const { return x.size(); }
  std::size_t count(Kind k) const {
    std::size_t n = 0;
    for (Kind q : kind) n += q == k;
    return n;
  }
  void add(double xi, double zi, double rhoi, Kind k) {
    x.push_back(xi); z.push_back(zi); u.push_back(0.0); w.push_back(0.0); rho.push_back(rhoi);
    kind.push_back(k); id.push_back(static_cast<std::int32_t>(id.size()));
  }
  // The step-start copies and the rates: what the next step rebuilds.
  std::array<std::vector<double>*, 13> work_arrays() { return {&x0, &z0, &u0, &w0, &rho0, &ax, &az, &drho, &xu, &xw, &p, &pr, &c}; }
  // Size the work arrays after the last add().
  void finalise() {
    const std::size_t n = size();
    for (auto* v : work_arrays()) v->assign(n, 0.0);
    max_mu.assign(n, 0.0f);
  }
  // Follow a particle count that changed (arrivals and departures in a run shared among processes): the
  // work arrays (and the wall model's uv, wv where it has them) take the new size, values left to the step.
  void resize_work_arrays() {
    const std::size_t n = size();
    for (auto* v : work_arrays()) v->resize(n, 0.0);
    max_mu.resize(n, 0.0f);
    for (auto* v : {&uv, &wv})
      if (!v->empty()) v->resize(n, 0.0);
  }
  // Drop the particles flagged in `drop` (one flag per particle) from every array, keeping the others' order.
  void erase(const std::vector<char>& drop) {
    for (auto* v : {&x, &z, &u, &w, &rho, &x0, &z0, &u0, &w0, &rho0, &ax, &az, &drho, &xu, &xw, &p, &pr, &c, &uv, &wv})
      erase_flagged(*v, drop);
    erase_flagged(max_mu, drop);
    erase_flagged(kind, drop);
    erase_flagged(id, drop);
  }
  // Bytes held per particle (the memory figure of `check` and the benchmark).
  double bytes_per_particle() const {
    return static_cast<double>(18 * sizeof(double) + sizeof(float) + sizeof(Kind) + sizeof(std::int32_t));
  }
};

}  // namespace sphflume
