#pragma once
// Wave spectra and their discretisation into components.
#include <functional>
#include <random>
#include <vector>

#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

// One linear component: eta(0,t) = amplitude cos(omega t + phase).
struct WaveComponent {
  double f = 0.0;          // [Hz]
  double omega = 0.0;      // [rad/s]
  double k = 0.0;          // [rad/m]
  double amplitude = 0.0;  // [m]
  double phase = 0.0;      // [rad]
  double df = 0.0;         // bin width [Hz]
};

// Pierson-Moskowitz in Hs, Tp form S(f) = 5/16 Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4) (Bretschneider 1959;
// Pierson & Moskowitz 1964); integrates to Hs^2/16 exactly.
double pierson_moskowitz_density(double f, double Hs, double Tp);
// JONSWAP peak enhancement gamma^exp(-(f/fp-1)^2 / (2 sigma^2)), sigma_a below fp, sigma_b above
// (Hasselmann et al. 1973).
double jonswap_peak_enhancement(double f, double Tp, double gamma, double sigma_a, double sigma_b);
// Variance over (0, inf) of the unnormalised shape PM(f; Hs=1) * enhancement (numerical quadrature).
double jonswap_unit_variance(double Tp, double gamma, double sigma_a, double sigma_b);
// JONSWAP S(f) = Hs^2/16 * PM(f;1) gamma^r / jonswap_unit_variance, so that m0 = Hs^2/16 exactly
// (Hasselmann et al. 1973 shape; normalised numerically instead of Goda's 1 - 0.287 ln gamma).
double jonswap_density(double f, double Hs, double Tp, double gamma = 3.3, double sigma_a = 0.07,
                       double sigma_b = 0.09);

// Uniform deviate in (0, 1) from 53 bits of a 64-bit Mersenne twister draw (portable across
// standard libraries, unlike std::uniform_real_distribution).
class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;  // its output sequence is fixed by the C++ standard
};

// Bin edges over [f_min, f_max]: equal width, or stretched (geometric, constant df/f).
std::vector<double> band_edges(double f_min, double f_max, int n, Spacing spacing);
// Components of S over the band: deterministic a = sqrt(2 S df) or Rayleigh a = sqrt(-2 S df ln u),
// phases uniform in [0, 2 pi); one (phase, u) pair drawn per component in that order, so the
// two amplitude modes share their phases for one seed.
std::vector<WaveComponent> discretise(const std::function<double(double)>& density,
                                      const SpectralBand& band, double Tp, double depth, double g);
// Components of any wave input (a regular wave is one component of amplitude H/2).
std::vector<WaveComponent> wave_components(const WaveInput& input);
// Variance carried by the components: sum a^2 / 2.
double component_variance(const std::vector<WaveComponent>& components);

}  // namespace sphflume::wavegen
