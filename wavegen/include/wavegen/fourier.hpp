#pragma once
// The discrete Fourier transform of a real series and its inverse (FFTW), for the inversion of records.
#include <complex>
#include <vector>

namespace sphflume::wavegen {

// c_k = sum_j x_j exp(-2 pi i j k / n), k = 0 .. n/2 (FFTW's r2c, unnormalised).
std::vector<std::complex<double>> real_fft(const std::vector<double>& x);
// x_j = (1/n) sum over the full spectrum of c_k exp(+2 pi i j k / n), from the n/2 + 1 coefficients of a real
// series (FFTW's c2r, normalised here): inverse_real_fft(real_fft(x), n) == x to round-off.
std::vector<double> inverse_real_fft(const std::vector<std::complex<double>>& c, int n);
// The smallest n' >= n whose prime factors are 2, 3 and 5 (FFTW is fastest there).
int fft_friendly_size(int n);

}  // namespace sphflume::wavegen
