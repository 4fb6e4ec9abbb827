#include <wavegen/fourier.hpp>

#include <algorithm>
#include <memory>
#include <type_traits>
#include <stdexcept>

#include <fftw3.h>

namespace sphflume::wavegen {
namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
template <class T>
using FftwBuffer = std::unique_ptr<T, FftwFree>;

struct PlanDestroy {
  void operator()(fftw_plan p) const { fftw_destroy_plan(p); }
};
using Plan = std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanDestroy>;

}  // namespace

std::vector<std::complex<double>> real_fft(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  if (n < 1) throw std::invalid_argument("real_fft: an empty series");
  FftwBuffer<double> in(fftw_alloc_real(static_cast<std::size_t>(n)));
  FftwBuffer<fftw_complex> out(fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1)));
  if (!in || !out) throw std::bad_alloc();
  Plan plan(fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE));
  if (!plan) throw std::runtime_error("FFTW: plan creation failed");
  for (int j = 0; j < n; ++j) in.get()[j] = x[j];
  fftw_execute(plan.get());
  std::vector<std::complex<double>> c(static_cast<std::size_t>(n / 2 + 1));
  for (int k = 0; k <= n / 2; ++k) c[k] = {out.get()[k][0], out.get()[k][1]};
  return c;
}

std::vector<double> inverse_real_fft(const std::vector<std::complex<double>>& c, int n) {
  if (n < 1 || c.size() != static_cast<std::size_t>(n / 2 + 1))
    throw std::invalid_argument("inverse_real_fft: need n/2 + 1 coefficients for n samples");
  FftwBuffer<fftw_complex> in(fftw_alloc_complex(c.size()));
  FftwBuffer<double> out(fftw_alloc_real(static_cast<std::size_t>(n)));
  if (!in || !out) throw std::bad_alloc();
  // c2r overwrites its input: the plan is made before the coefficients are copied in.
  Plan plan(fftw_plan_dft_c2r_1d(n, in.get(), out.get(), FFTW_ESTIMATE));
  if (!plan) throw std::runtime_error("FFTW: plan creation failed");
  for (std::size_t k = 0; k < c.size(); ++k) in.get()[k][0] = c[k].real(), in.get()[k][1] = c[k].imag();
  fftw_execute(plan.get());
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) x[j] = out.get()[j] / n;
  return x;
}

int fft_friendly_size(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

}  // namespace sphflume::wavegen
