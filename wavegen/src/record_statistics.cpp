#include <wavegen/record_statistics.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace sphflume::wavegen {

ZeroCrossingStats zero_crossing(const std::vector<double>& x, double dt, Crossing crossing) {
  const std::size_t n = x.size();
  if (n < 3 || !(dt > 0.0)) throw std::invalid_argument("zero_crossing: need >= 3 samples and dt > 0");
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  const double sgn = crossing == Crossing::down ? 1.0 : -1.0;
  // sample i crosses between i and i+1 when sgn*y_i > 0 >= sgn*y_{i+1}
  std::vector<double> times;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double a = sgn * (x[i] - mean), b = sgn * (x[i + 1] - mean);
    if (a > 0.0 && b <= 0.0) {
      times.push_back((static_cast<double>(i) + a / (a - b)) * dt);
      index.push_back(i + 1);
    }
  }
  ZeroCrossingStats s;
  std::vector<double> heights;
  double tsum = 0.0;
  for (std::size_t w = 0; w + 1 < times.size(); ++w) {
    const auto first = x.begin() + static_cast<long>(index[w]);
    const auto last = x.begin() + static_cast<long>(index[w + 1]);
    const auto [lo, hi] = std::minmax_element(first, last);
    heights.push_back(*hi - *lo);
    tsum += times[w + 1] - times[w];
  }
  s.n_waves = static_cast<int>(heights.size());
  if (s.n_waves == 0) return s;
  std::sort(heights.begin(), heights.end(), std::greater<>());
  const std::size_t third = std::max<std::size_t>(1, heights.size() / 3);
  double h13 = 0.0, hsum = 0.0;
  for (std::size_t i = 0; i < heights.size(); ++i) {
    hsum += heights[i];
    if (i < third) h13 += heights[i];
  }
  s.H13 = h13 / static_cast<double>(third);
  s.Hmax = heights.front();
  s.Hmean = hsum / static_cast<double>(heights.size());
  s.Tz = tsum / s.n_waves;
  return s;
}

PeriodHeightStats period_height(const std::vector<double>& x, double dt, double period) {
  if (!(dt > 0.0) || !(period > 0.0))
    throw std::invalid_argument("period_height: dt and period must be > 0");
  const std::size_t w = static_cast<std::size_t>(std::llround(period / dt));
  PeriodHeightStats s;
  if (w == 0) return s;
  double sum = 0.0;
  for (std::size_t b = 0; b + w <= x.size(); b += w) {
    const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<std::ptrdiff_t>(b),
                                              x.begin() + static_cast<std::ptrdiff_t>(b + w));
    sum += *hi - *lo;
    ++s.periods;
  }
  if (s.periods) s.H = sum / s.periods;
  return s;
}

MomentStats moments(const std::vector<double>& x) {
  if (x.empty()) throw std::invalid_argument("moments: empty record");
  const double n = static_cast<double>(x.size());
  MomentStats m;
  for (double v : x) m.mean += v;
  m.mean /= n;
  double m2 = 0, m3 = 0, m4 = 0;
  for (double v : x) {
    const double d = v - m.mean, d2 = d * d;
    m2 += d2;
    m3 += d2 * d;
    m4 += d2 * d2;
  }
  m2 /= n, m3 /= n, m4 /= n;
  m.std = std::sqrt(m2);
  m.skewness = m2 > 0 ? m3 / std::pow(m2, 1.5) : 0.0;
  m.kurtosis = m2 > 0 ? m4 / (m2 * m2) : 0.0;
  return m;
}

}  // namespace sphflume::wavegen
