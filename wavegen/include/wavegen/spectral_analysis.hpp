#pragma once
// Power spectral density of a record with FFTW, and the spectral wave parameters.
#include <limits>
#include <vector>

namespace sphflume::wavegen {

// One-sided PSD S(f) [unit^2/Hz] at f_k = k df, k = 0 .. n/2.
struct SpectrumEstimate {
  std::vector<double> f;
  std::vector<double> S;
  double df = 0.0;
  int segments = 0;
};

// Raw periodogram S_k = c dt/n |X_k|^2, c = 2 except at 0 and Nyquist, so that
// sum S_k df = mean of x^2 (Parseval); no window, no detrending (Schuster 1898).
SpectrumEstimate periodogram(const std::vector<double>& x, double dt);
// Welch (1967) estimate: segments of `segment_length` samples, overlapping by the fraction
// `overlap` in [0, 1), each mean-removed and Hann-windowed, normalised by sum w^2.
SpectrumEstimate welch(const std::vector<double>& x, double dt, int segment_length, double overlap = 0.5);

// Spectral moment m_n = sum f^n S df over f_lo <= f <= f_hi, f = 0 left out for n < 0.
double spectral_moment(const SpectrumEstimate& s, int n, double f_lo = 0.0,
                       double f_hi = std::numeric_limits<double>::infinity());
// Peak frequency from the largest bin refined by the vertex of the parabola through it and its
// two neighbours (parabolic interpolation).
double peak_frequency(const SpectrumEstimate& s, double f_lo = 0.0,
                      double f_hi = std::numeric_limits<double>::infinity());

// Peak frequency of a raw spectrum (a periodogram's bins are each a random draw for a sea): the bin with the
// largest sum of its neighbours within +-half_width [Hz], weighted by a triangle (a boxcar wider than a narrow
// peak is flat over it, and its first maximum lies low).
double smoothed_peak_frequency(const SpectrumEstimate& s, double half_width);

struct SpectralStats {
  double m_1 = 0, m0 = 0, m1 = 0, m2 = 0;  // m_{-1}, m0, m1, m2
  double Hm0 = 0;    // 4 sqrt(m0)
  double Tp = 0;     // 1 / peak frequency
  double Tm01 = 0;   // m0 / m1
  double Tm02 = 0;   // sqrt(m0 / m2)
  double Tm_10 = 0;  // m_{-1} / m0 (energy period)
};
// Wave parameters over the band [f_lo, f_hi] (IAHR 1989 list of sea state parameters).
SpectralStats spectral_stats(const SpectrumEstimate& s, double f_lo = 0.0,
                             double f_hi = std::numeric_limits<double>::infinity());

// Spectral significant wave height Hm0 = 4 sqrt(m0) (IAHR 1989).
double significant_height_m0(double m0);

}  // namespace sphflume::wavegen
