#include <wavegen/irregular_wave.hpp>

#include <algorithm>
#include <cmath>

#include <wavegen/dispersion.hpp>
#include <wavegen/transfer_function.hpp>

namespace sphflume::wavegen {

namespace {
using cd = std::complex<double>;
constexpr cd I{0.0, 1.0};

// sinh(x d) / x, = d at x = 0.
double sinh_over(double x, double d) {
  const double y = x * d;
  if (std::abs(y) < 1e-6) return d * (1.0 + y * y / 6.0);
  return std::sinh(y) / x;
}
// Integral over (0, d) of cosh(a s) cosh(b s) ds.
double cosh_cosh_integral(double a, double b, double d) {
  return 0.5 * (sinh_over(a + b, d) + sinh_over(a - b, d));
}
// Integral over -d < z < 0 of cosh k(z+d)/cosh kd * cosh b(z+d).
double profile_projection(double k, double b, double d) { return cosh_cosh_integral(k, b, d) / std::cosh(k * d); }

struct Pair {
  double wn, wm, kn, km, cn, cm;
};
Pair pair_of(const WaveComponent& n, const WaveComponent& m, double d) {
  return {n.omega, m.omega, n.k, m.k, piston_height_to_stroke(n.k * d), piston_height_to_stroke(m.k * d)};
}
constexpr double max_exponent = 600.0;  // beyond, cosh overflows; the deep-water coefficient is ~0 anyway

// Second-order free-wave elimination: i w2 X I0 = <M, Psi> - i k2 B <D, Psi> (see docs/wavegen.md).
// mproj = <X1 du1/dx, Psi> per unit amplitude product, bound = B per unit amplitude product.
cd eliminate(double w2, double k2, cd bound, double mproj, double b, double d) {
  const double I0 = sinh_over(b, d);
  const double dproj = profile_projection(k2, b, d);
  return (mproj - I * k2 * bound * dproj) / (I * w2 * I0);
}
}  // namespace

cd bound_superharmonic_potential(const WaveComponent& n, const WaveComponent& m, double d, double g) {
  const double wn = n.omega, wm = m.omega, kn = n.k, km = m.k;
  const double w2 = wn + wm, k2 = kn + km;
  const double g2 = g * g;
  const cd q = -I * w2 * (g2 * kn * km / (wn * wm) - wn * wm) -
               0.5 * I * ((g2 * kn * kn - wn * wn * wn * wn) / wn + (g2 * km * km - wm * wm * wm * wm) / wm);
  return q / (g * k2 * std::tanh(k2 * d) - w2 * w2);
}

cd schaffer_superharmonic(const WaveComponent& n, const WaveComponent& m, double d, double g,
                          SecondOrderProjection proj) {
  const Pair p = pair_of(n, m, d);
  const double w2 = p.wn + p.wm, k2 = p.kn + p.km;
  const double b = proj == SecondOrderProjection::progressive_mode ? wavenumber(w2, d, g) : 0.0;
  if ((k2 + b) * d > max_exponent) return 0.0;
  const cd B = bound_superharmonic_potential(n, m, d, g);
  // <X1 du1/dx, Psi>: -(g/2)[km^2 <C_m,Psi>/(c_n w_m) + kn^2 <C_n,Psi>/(c_m w_n)]
  const double msum = g * (p.km * p.km * profile_projection(p.km, b, d) / (p.cn * p.wm) +
                           p.kn * p.kn * profile_projection(p.kn, b, d) / (p.cm * p.wn));
  return eliminate(w2, k2, B, -0.5 * msum, b, d);
}

cd schaffer_subharmonic(const WaveComponent& n, const WaveComponent& m, double d, double g,
                        SecondOrderProjection proj) {
  const Pair p = pair_of(n, m, d);
  const double w2 = p.wn - p.wm, k2 = p.kn - p.km;
  if (w2 == 0.0) return 0.0;  // the mean (zero-frequency) term is left to the drift control
  const double b = proj == SecondOrderProjection::progressive_mode ? wavenumber(std::abs(w2), d, g) : 0.0;
  if ((std::abs(k2) + b) * d > max_exponent) return 0.0;
  const double g2 = g * g;
  const cd q = -I * w2 * (g2 * p.kn * p.km / (p.wn * p.wm) + p.wn * p.wm) +
               0.5 * I * ((g2 * p.km * p.km - std::pow(p.wm, 4)) / p.wm - (g2 * p.kn * p.kn - std::pow(p.wn, 4)) / p.wn);
  const cd B = q / (g * k2 * std::tanh(k2 * d) - w2 * w2);
  const double msum = g * (p.km * p.km * profile_projection(p.km, b, d) / (p.cn * p.wm) +
                           p.kn * p.kn * profile_projection(p.kn, b, d) / (p.cm * p.wn));
  return eliminate(w2, k2, B, 0.5 * msum, b, d);
}

double subharmonic_weight(double f, double f_cut) {
  if (!(f_cut > 0.0) || f >= f_cut) return 1.0;
  if (f <= 0.5 * f_cut) return 0.0;
  return 0.5 * (1.0 - std::cos(2.0 * pi * (f - 0.5 * f_cut) / f_cut));
}

IrregularPaddleMotion::IrregularPaddleMotion(std::vector<WaveComponent> components, double depth, double g,
                                             int order, SecondOrderProjection proj, double subharmonic_cut)
    : components_(std::move(components)), order_(order) {
  const std::size_t N = components_.size();
  first_.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    const auto& c = components_[i];
    const cd A = std::polar(c.amplitude, c.phase);
    first_[i] = -I * A / piston_height_to_stroke(c.k * depth);
  }
  if (order_ < 2) return;
  sup_.resize(N * (N + 1) / 2);
  sub_.resize(N * (N + 1) / 2);
  std::size_t idx = 0;
  for (std::size_t n = 0; n < N; ++n) {
    const cd An = std::polar(components_[n].amplitude, components_[n].phase);
    for (std::size_t m = 0; m <= n; ++m, ++idx) {
      const cd Am = std::polar(components_[m].amplitude, components_[m].phase);
      const cd xp = schaffer_superharmonic(components_[n], components_[m], depth, g, proj) * An * Am;
      sup_[idx] = n == m ? 0.5 * xp : xp;  // ordered pairs (n,m) and (m,n) are equal
      const double w = subharmonic_weight(std::abs(components_[n].f - components_[m].f), subharmonic_cut);
      sub_[idx] = n == m || w == 0.0
                      ? cd{0.0}
                      : w * schaffer_subharmonic(components_[n], components_[m], depth, g, proj) * An * std::conj(Am);
    }
  }
}

Kinematics IrregularPaddleMotion::evaluate(double t) const {
  const std::size_t N = components_.size();
  std::vector<cd> e(N);
  Kinematics k;
  for (std::size_t i = 0; i < N; ++i) {
    const double w = components_[i].omega;
    e[i] = std::polar(1.0, w * t);
    const cd z = first_[i] * e[i];
    k.X += z.real();
    k.U += (I * w * z).real();
    k.A -= w * w * z.real();
  }
  if (order_ < 2) return k;
  std::size_t idx = 0;
  for (std::size_t n = 0; n < N; ++n) {
    const double wn = components_[n].omega;
    cd sx{0.0}, su{0.0}, sa{0.0};
    for (std::size_t m = 0; m <= n; ++m, ++idx) {
      const double wm = components_[m].omega;
      const cd zp = sup_[idx] * e[m];
      const cd zm = sub_[idx] * std::conj(e[m]);
      const double wp = wn + wm, wd = wn - wm;
      sx += zp + zm;
      su += I * (wp * zp + wd * zm);
      sa -= wp * wp * zp + wd * wd * zm;
    }
    k.X += (sx * e[n]).real();
    k.U += (su * e[n]).real();
    k.A += (sa * e[n]).real();
  }
  return k;
}

double IrregularPaddleMotion::highest_frequency() const {
  double f = 0.0;
  for (const auto& c : components_) f = std::max(f, c.f);
  return order_ >= 2 ? 2.0 * f : f;
}

}  // namespace sphflume::wavegen
