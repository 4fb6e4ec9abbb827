#pragma once
// Density diffusion terms added to the continuity equation (delta-SPH). Pure inline per-pair functions.
#include <cmath>

namespace sphflume {

enum class DiffusionKind { none, molteni_colagrossi_2009, fourtakas_2019 };

// Molteni & Colagrossi (2009), Comput. Phys. Commun. 180, 861: D_i += delta h c0 sum_j 2 (rho_j - rho_i) (r_ji . grad_i W_ij)/|r_ij|^2 V_j.
// With grad_i W_ij = F r_ij (F = dW/dr / r) and r_ji = -r_ij this is -2 (rho_j - rho_i) F r^2/(r^2+eta^2) V_j;
// the 0.01 h^2 guard of Monaghan (1992) keeps coincident particles finite. The pair loop passes
// r2_guarded = r^2 / (r^2 + 0.01 h^2) from the reciprocal it already holds.
inline double molteni_colagrossi_2009_pair(double delta_h_c0, double drho_ji, double F, double r2_guarded, double V_j) {
  return -delta_h_c0 * 2.0 * drho_ji * F * r2_guarded * V_j;
}

// Hydrostatic density difference rho^H_j - rho^H_i for the Tait law, Fourtakas et al. (2019), Comput. Fluids
// 190, 346:
// rho0 ((1 + x)^(1/gamma) - 1) with x = rho0 g (z_i - z_j) / B. x = gamma g dz / c0^2 is up to 0.03 for a pair
// 2h = 0.1 m apart at c0 = 15.5 m/s (the flat wave tank): the pair loop takes (1 + x)^a - 1 from its
// binomial series where |x| < 0.05 (10 terms: within 1e-15 of pow for a = 1/7), by Horner's rule with the
// coefficients computed once, and from pow beyond.
class Fourtakas2019Hydrostatic {
 public:
  Fourtakas2019Hydrostatic(double rho0, double g, double B, double gamma)
      : rho0_(rho0), x_per_dz_(rho0 * g / B), a_(1.0 / gamma) {
    double c = 1.0;
    for (int k = 0; k < kTerms; ++k) {
      c *= (a_ - k) / (k + 1);  // binomial(a, k + 1)
      c_[k] = c;
    }
  }
  double operator()(double zi_minus_zj) const {
    if (!in_series_range(zi_minus_zj)) return rho0_ * (std::pow(1.0 + x_per_dz_ * zi_minus_zj, a_) - 1.0);
    return series(zi_minus_zj);
  }
  // Where the series alone is exact to round-off, and the series itself (branch-free, for a vectorised loop).
  bool in_series_range(double zi_minus_zj) const { return std::abs(x_per_dz_ * zi_minus_zj) < 0.05; }
  double series(double zi_minus_zj) const {
    const double x = x_per_dz_ * zi_minus_zj;
    double s = c_[kTerms - 1];
    for (int k = kTerms - 2; k >= 0; --k) s = s * x + c_[k];
    return rho0_ * s * x;
  }

 private:
  static constexpr int kTerms = 10;
  double rho0_, x_per_dz_, a_;
  double c_[kTerms];
};

}  // namespace sphflume
