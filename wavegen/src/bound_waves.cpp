#include <wavegen/bound_waves.hpp>

#include <cmath>
#include <stdexcept>

#include <wavegen/dispersion.hpp>
#include <wavegen/fourier.hpp>

namespace sphflume::wavegen {

BoundKernels sharma_dean_kernels(double km, double kn, double d) {
  const double Rm = km * std::tanh(km * d), Rn = kn * std::tanh(kn * d);
  const double sm = std::sqrt(Rm), sn = std::sqrt(Rn);
  const double kp = km + kn, kd = std::abs(km - kn);
  const double Dp = ((sm + sn) * (sm * (kn * kn - Rn * Rn) + sn * (km * km - Rm * Rm)) +
                     2.0 * (sm + sn) * (sm + sn) * (km * kn - Rm * Rn)) /
                    ((sm + sn) * (sm + sn) - kp * std::tanh(kp * d));
  double Dm = 0.0;  // at m = n numerator and denominator vanish together; the limit leaves K-_mm the set-down
  const double den = (sm - sn) * (sm - sn) - kd * std::tanh(kd * d);
  if (kd > 0.0 && den != 0.0)
    Dm = ((sm - sn) * (sn * (km * km - Rm * Rm) - sm * (kn * kn - Rn * Rn)) +
          2.0 * (sm - sn) * (sm - sn) * (km * kn + Rm * Rn)) / den;
  const double r = std::sqrt(Rm * Rn);
  return {0.25 * ((Dp - (km * kn - Rm * Rn)) / r + Rm + Rn), 0.25 * ((Dm - (km * kn + Rm * Rn)) / r + Rm + Rn)};
}

std::vector<double> bound_elevation(const std::vector<WaveComponent>& c, double depth, double x, int n, double dt) {
  using cd = std::complex<double>;
  const double df = 1.0 / (n * dt);
  std::vector<cd> C(static_cast<std::size_t>(n / 2 + 1), 0.0);  // eta2 = Re sum_b C_b exp(i w_b t)
  std::vector<long> bin(c.size());
  std::vector<cd> A(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    bin[i] = std::lround(c[i].f / df);
    if (std::abs(c[i].f - bin[i] * df) > 1e-9 * df)
      throw std::invalid_argument("bound_elevation: a component off the FFT grid");
    A[i] = std::polar(c[i].amplitude, c[i].phase - c[i].k * x);
  }
  // a_m a_n cos(psi_m + psi_n) = Re(A_m A_n e^{i(w_m + w_n) t}); cos(psi_m - psi_n) = Re(A_m conj(A_n) e^{i(w_m - w_n) t}).
  for (std::size_t m = 0; m < c.size(); ++m)
    for (std::size_t q = 0; q < c.size(); ++q) {
      const BoundKernels K = sharma_dean_kernels(c[m].k, c[q].k, depth);
      const long bs = bin[m] + bin[q], bd = bin[m] - bin[q];
      if (bs <= n / 2) C[bs] += K.sum * A[m] * A[q];
      const cd z = K.difference * A[m] * std::conj(A[q]);
      if (bd >= 0) C[bd] += z;  // the negative differences are the conjugates of the positive ones
      else C[-bd] += std::conj(z);
    }
  // To FFT coefficients of a real series: x_j = (1/n) sum c_k e^{...}; Re(C e^{i w t}) is c_k = n C / 2 off DC.
  std::vector<cd> coef(C.size());
  coef[0] = static_cast<double>(n) * C[0].real();
  for (std::size_t k = 1; k < C.size(); ++k) coef[k] = 0.5 * static_cast<double>(n) * C[k];
  if (n % 2 == 0) coef.back() = static_cast<double>(n) * C.back().real();
  return inverse_real_fft(coef, n);
}

std::vector<double> synthesise_record(const WaveInput& input, double x, int n, double dt, int order) {
  const double df = 1.0 / (n * dt);
  std::vector<WaveComponent> cs = wave_components(input);
  for (WaveComponent& c : cs) {
    c.f = std::round(c.f / df) * df;
    c.omega = 2.0 * pi * c.f;
    c.k = wavenumber(c.omega, input.depth, input.gravity);
    c.df = df;
  }
  std::vector<double> eta = order >= 2 ? bound_elevation(cs, input.depth, x, n, dt) : std::vector<double>(n, 0.0);
  for (int j = 0; j < n; ++j)
    for (const WaveComponent& c : cs) eta[j] += c.amplitude * std::cos(c.omega * j * dt - c.k * x + c.phase);
  return eta;
}

}  // namespace sphflume::wavegen
