#pragma once
// Irregular piston motion: sum of first-order components plus, as an option, the
// second-order sub- and super-harmonic control of Schaffer (1996).
#include <complex>
#include <vector>

#include <wavegen/kinematics.hpp>
#include <wavegen/spectrum.hpp>

namespace sphflume::wavegen {

// How the second-order free wave is measured at the paddle:
// progressive_mode: projection of the paddle condition on the free progressive mode
//   cosh kappa(z+d) of the second-order frequency (Schaffer 1996 criterion);
// depth_flux: depth-integrated volume flux (weight 1), which for n = m is exactly Madsen (1971).
enum class SecondOrderProjection { progressive_mode, depth_flux };

// Second-order paddle displacement per unit A_n A_m of an ordered pair (n, m): the pair adds
// Re(X+ A_n A_m exp(i(w_n + w_m) t)) / 2 to X(t), where A = a exp(i phase) (Schaffer 1996, first-order
// evanescent near field left out).
std::complex<double> schaffer_superharmonic(const WaveComponent& n, const WaveComponent& m, double depth,
                                            double g, SecondOrderProjection p = SecondOrderProjection::progressive_mode);
// Same for the difference frequency: adds Re(X- A_n conj(A_m) exp(i(w_n - w_m) t)) / 2, n != m (Schaffer 1996).
std::complex<double> schaffer_subharmonic(const WaveComponent& n, const WaveComponent& m, double depth,
                                          double g, SecondOrderProjection p = SecondOrderProjection::progressive_mode);
// Bound super-harmonic potential per unit A_n A_m at the surface, B+ of
// phi = Re(B+ cosh k+(z+d)/cosh k+d exp(i(w+ t - k+ x)))/2 (Longuet-Higgins & Stewart 1960; Sharma & Dean 1981).
std::complex<double> bound_superharmonic_potential(const WaveComponent& n, const WaveComponent& m, double depth,
                                                   double g);

// The weight of a difference-frequency pair at f = |f_n - f_m| under a low cut f_cut: 0 up to f_cut / 2, a raised
// cosine to 1 at f_cut, 1 above; 1 everywhere at f_cut = 0. Schaffer's subharmonic displacement grows as 1 / f
// as f -> 0 (its velocity stays finite): uncut, the nearest pairs of a long record move the paddle back while
// the large groups pass, which in a closed tank lowers the whole still-water level (docs/coupling.md).
double subharmonic_weight(double f, double f_cut);

class IrregularPaddleMotion {
 public:
  // subharmonic_cut [Hz]: the difference-frequency terms weighted by subharmonic_weight (0: all of them).
  IrregularPaddleMotion(std::vector<WaveComponent> components, double depth, double g, int order,
                        SecondOrderProjection p = SecondOrderProjection::progressive_mode, double subharmonic_cut = 0.0);
  Kinematics evaluate(double t) const;
  double highest_frequency() const;  // [Hz], 2 f_max with second order
  const std::vector<WaveComponent>& components() const { return components_; }

 private:
  std::vector<WaveComponent> components_;
  std::vector<std::complex<double>> first_;  // X_n = -i A_n / (H/S)_n
  // Lower triangle n >= m, row-major: super Re(sup E_n E_m), sub Re(sub E_n conj E_m).
  std::vector<std::complex<double>> sup_, sub_;
  int order_;
};

}  // namespace sphflume::wavegen
