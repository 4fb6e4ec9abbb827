#include "wavegen/reflection_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "wavegen/dispersion.hpp"
#include "wavegen/fourier.hpp"

namespace sphflume::wavegen {

ReflectionAnalysis mansard_funke_1980(const std::vector<std::vector<double>>& records, const std::vector<double>& x,
                                      double depth, double dt, double f_lo, double f_hi, double g) {
  using C = std::complex<double>;
  const std::size_t P = records.size();
  if (P < 2 || x.size() != P) throw std::invalid_argument("reflection analysis: needs two or more gauges, each with its x");
  const std::size_t n = records.front().size();
  for (const auto& r : records)
    if (r.size() != n || n < 8) throw std::invalid_argument("reflection analysis: records of equal length, 8 samples or more");
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t q = p + 1; q < P; ++q)
      if (x[p] == x[q]) throw std::invalid_argument("reflection analysis: two gauges at the same x");
  std::vector<std::vector<C>> B;
  for (const auto& r : records) {
    double mean = 0.0;
    for (double v : r) mean += v;
    mean /= static_cast<double>(n);
    std::vector<double> z(r);
    for (double& v : z) v -= mean;
    B.push_back(real_fft(z));
  }
  ReflectionAnalysis out;
  out.df = 1.0 / (static_cast<double>(n) * dt);
  const double to_psd = 2.0 * dt / static_cast<double>(n);  // |c_k|^2 -> one-sided S(f_k) (periodogram)
  const double least = std::pow(std::sin(3.14159265358979323846 / 10.0), 2) * static_cast<double>(P * P);
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double f = static_cast<double>(k) * out.df;
    if (f < f_lo || f > f_hi) continue;
    const double kw = wavenumber(2.0 * pi * f, depth, g);
    // normal equations of min sum_p |B_p - Z_I e^{-ikx_p} - Z_R e^{ikx_p}|^2:
    //   [P  s2; conj(s2)  P] (Z_I, Z_R) = (sum B_p e^{ikx_p}, sum B_p e^{-ikx_p}),  s2 = sum e^{2ikx_p}
    C s2 = 0.0, r1 = 0.0, r2 = 0.0;
    for (std::size_t p = 0; p < P; ++p) {
      const C e = std::polar(1.0, kw * x[p]);
      s2 += e * e;
      r1 += B[p][k] * e;
      r2 += B[p][k] / e;
    }
    const double Pd = static_cast<double>(P);
    const double det = Pd * Pd - std::norm(s2);
    const C zi = (Pd * r1 - s2 * r2) / det, zr = (Pd * r2 - std::conj(s2) * r1) / det;
    const bool ok = det >= least;
    out.f.push_back(f);
    out.S_incident.push_back(to_psd * std::norm(zi));
    out.S_reflected.push_back(to_psd * std::norm(zr));
    out.resolved.push_back(ok);
    if (ok) {
      out.m0_incident += out.S_incident.back() * out.df;
      out.m0_reflected += out.S_reflected.back() * out.df;
      ++out.bins_resolved;
    }
  }
  out.Kr = out.m0_incident > 0.0 ? std::sqrt(out.m0_reflected / out.m0_incident) : 0.0;
  out.Hm0_incident = 4.0 * std::sqrt(out.m0_incident);
  out.Hm0_reflected = 4.0 * std::sqrt(out.m0_reflected);
  return out;
}

}  // namespace sphflume::wavegen
