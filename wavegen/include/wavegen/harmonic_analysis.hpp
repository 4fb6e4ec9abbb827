#pragma once
// Harmonics of a regular-wave record by least squares, and the split of a row of gauges' second harmonic
// into its bound and free parts: the measurements of the paddle transfer-function study.
#include <complex>
#include <vector>

namespace sphflume::wavegen {

// x(t) ~ mean + Re(sum_n A_n e^{i n omega t}), n = 1..harmonics, fitted by least squares over the samples.
struct HarmonicFit {
  double mean = 0.0;
  std::vector<std::complex<double>> amplitude;  // A_n at index n - 1; |A_n| is the n-th harmonic's amplitude
  double residual_rms = 0.0;                    // rms of what the harmonics leave unexplained
};
// Throws std::invalid_argument for fewer samples than unknowns, non-finite samples or omega <= 0.
HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& x, double omega, int harmonics);

// A row of gauges at x_j with complex second-harmonic amplitudes A2_j (as fitted above, e^{+i 2 omega t}):
// A2(x) = B e^{-i 2 k1 x} + F e^{-i k2 x}, the bound wave travelling with the primary (2 k1) and the free
// one at its own wavenumber k2 = k(2 omega), as in the two-wave separation of Mansard & Funke (1980).
struct SecondHarmonicSplit {
  std::complex<double> bound;  // B [m], at x = 0
  std::complex<double> free;   // F [m], at x = 0
  double residual_rms = 0.0;   // rms misfit over the gauges [m]
};
// Beat length of the bound and free second harmonics, 2 pi / |k2 - 2 k1| [m]: the spatial period of
// their interference along the flume.
double second_harmonic_beat_length(double k1, double k2);

// The shortest row that tells the two apart: a tenth of the beat length.
inline constexpr double min_split_span_in_beats = 0.1;

// Throws std::invalid_argument for fewer than 3 gauges or a row too short to tell the two waves apart
// (span shorter than min_split_span_in_beats beat lengths).
SecondHarmonicSplit split_second_harmonic(const std::vector<double>& x, const std::vector<std::complex<double>>& a2,
                                          double k1, double k2);

// A row of gauges at x_j with complex first-harmonic amplitudes A1_j (e^{+i omega t}):
// A1(x) = I e^{-(i k + beta) x} + R e^{(i k + beta) x}, the incident wave and its reflection, both losing
// amplitude at the spatial rate beta as they travel (the two-wave separation of Mansard & Funke 1980 with a
// damping rate; beta is found by a scan and golden-section refinement over [beta_min, beta_max], the two
// amplitudes by linear least squares at each beta).
struct IncidentReflectedSplit {
  std::complex<double> incident;   // I [m], at x = 0
  std::complex<double> reflected;  // R [m], at x = 0
  double decay = 0.0;              // beta [1/m]
  double residual_rms = 0.0;       // rms misfit over the gauges [m]
};
// The split's model at x: I e^{-(i k + beta) x} + R e^{(i k + beta) x}.
std::complex<double> incident_reflected_amplitude(const IncidentReflectedSplit& s, double k, double x);

// Throws std::invalid_argument for fewer than 3 gauges or a row shorter than a tenth of a wavelength.
IncidentReflectedSplit split_incident_reflected(const std::vector<double>& x, const std::vector<std::complex<double>>& a1,
                                                double k, double beta_min = -0.2, double beta_max = 0.5);

// Second-order Stokes bound harmonic amplitude of a regular wave of amplitude a:
// a2 = k a^2 cosh kd (2 + cosh 2kd) / (4 sinh^3 kd) (Stokes 1847; Dean & Dalrymple 1991, eq. 11.28).
double stokes_second_harmonic_amplitude(double a, double k, double depth);

}  // namespace sphflume::wavegen
