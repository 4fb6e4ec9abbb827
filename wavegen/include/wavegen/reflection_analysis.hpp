#pragma once
// Incident and reflected waves from a row of gauges: the least-squares method of Mansard & Funke (1980),
// Proc. 17th ICCE, 154-172, which for two gauges is Goda & Suzuki's (1976). How well a tank's beach or
// sponge absorbs, and what the paddle really sends.
#include <vector>

namespace sphflume::wavegen {

struct ReflectionAnalysis {
  double df = 0.0;                             // [Hz]
  std::vector<double> f;                       // the bins in the band [Hz]
  std::vector<double> S_incident, S_reflected; // one-sided spectra [m^2/Hz]
  std::vector<bool> resolved;                  // false: the gauges' spacing leaves the bin's system ill-posed
  double m0_incident = 0.0, m0_reflected = 0.0;  // over the resolved bins [m^2]
  double Kr = 0.0;                             // sqrt(m0_reflected / m0_incident)
  double Hm0_incident = 0.0, Hm0_reflected = 0.0;  // 4 sqrt(m0) [m]
  int bins_resolved = 0;
};

// Each record (all of n samples, dt apart, over one flat bed of depth d) at x[p] is, bin by bin of its
// Fourier transform, Z_I exp(-i k x_p) + Z_R exp(+i k x_p) with k from the dispersion relation: a wave
// travelling towards +x and one towards -x. The 2 x 2 least-squares system for (Z_I, Z_R) is solved per bin
// in [f_lo, f_hi]; a bin whose determinant is under sin^2(pi/10) of P^2 (P gauges; for two gauges, a spacing
// within a tenth of a half-wavelength of a multiple of it: Goda & Suzuki's 0.05 < spacing / L < 0.45) is
// left out as not resolved. Each record's mean is removed first. Throws std::invalid_argument for fewer
// than 2 gauges, records of unequal length or under 8 samples, or positions not all different.
ReflectionAnalysis mansard_funke_1980(const std::vector<std::vector<double>>& records, const std::vector<double>& x,
                                      double depth, double dt, double f_lo, double f_hi, double g = 9.81);

}  // namespace sphflume::wavegen
