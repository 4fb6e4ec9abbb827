#pragma once
// The second-order bound elevation of an irregular sea: what the free linear components force at the sum and
// difference of their frequencies (Longuet-Higgins & Stewart 1960; Sharma & Dean 1981).
#include <complex>
#include <vector>

#include <wavegen/spectrum.hpp>

namespace sphflume::wavegen {

// eta2 = sum_m sum_n a_m a_n [K+_mn cos(psi_m + psi_n) + K-_mn cos(psi_m - psi_n)] over all ordered pairs,
// psi = omega t - k x + phase: the kernels of Sharma & Dean (1981) in the form of Dalzell (1999), with
// R = k tanh kd,
//   D+ = [(sR_m + sR_n)(sR_m (k_n^2 - R_n^2) + sR_n (k_m^2 - R_m^2)) + 2 (sR_m + sR_n)^2 (k_m k_n - R_m R_n)]
//        / [(sR_m + sR_n)^2 - k+ tanh k+ d],  k+ = k_m + k_n, sR = sqrt R,
//   D- = [(sR_m - sR_n)(sR_n (k_m^2 - R_m^2) - sR_m (k_n^2 - R_n^2)) + 2 (sR_m - sR_n)^2 (k_m k_n + R_m R_n)]
//        / [(sR_m - sR_n)^2 - k- tanh k- d],  k- = |k_m - k_n|  (0 at m = n),
//   K+ = [(D+ - (k_m k_n - R_m R_n)) / sqrt(R_m R_n) + R_m + R_n] / 4,
//   K- = [(D- - (k_m k_n + R_m R_n)) / sqrt(R_m R_n) + R_m + R_n] / 4.
// Limits (tested): K+_mm = the Stokes second harmonic per a^2, k cosh kd (2 + cosh 2kd) / (4 sinh^3 kd);
// K-_mm = -k / (2 sinh 2kd), the set-down under a uniform train (Longuet-Higgins & Stewart 1962).
struct BoundKernels {
  double sum = 0.0;         // K+ [1/m]
  double difference = 0.0;  // K- [1/m]
};
BoundKernels sharma_dean_kernels(double k_m, double k_n, double depth);

// The bound elevation of components given at x = 0 (eta1 = sum a cos(omega t - k x + phase)) at x, on the FFT
// grid of n samples at dt from t = 0: every component's frequency must be a multiple of 1/(n dt) (as FFT bins
// are), so each pair's sum and difference fall on bins; returns eta2 at j dt, j = 0 .. n-1.
std::vector<double> bound_elevation(const std::vector<WaveComponent>& components, double depth, double x, int n,
                                    double dt);

// An elevation record at x synthesised from a wave input: its components moved to the nearest bin of the FFT grid
// of n samples at dt (amplitudes and phases kept), the free linear sum, plus at order 2 their bound elevation.
// eta[j] at t = j dt. The record a laboratory gauge would show of that sea, to second order.
std::vector<double> synthesise_record(const WaveInput& input, double x, int n, double dt, int order);

}  // namespace sphflume::wavegen
