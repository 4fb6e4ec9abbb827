#include "sphflume/parallel/slabs.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace sphflume {

int Slabs::owner(double x) const {
  return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin());
}

double Slabs::left(int r) const { return r == 0 ? -std::numeric_limits<double>::infinity() : cuts[r - 1]; }

double Slabs::right(int r) const {
  return r + 1 == count() ? std::numeric_limits<double>::infinity() : cuts[r];
}

Slabs balanced_slabs(const std::vector<double>& x, const std::vector<double>& weight, int ranks, double min_width) {
  if (ranks < 1) throw std::invalid_argument("slabs: at least one rank");
  if (x.size() != weight.size()) throw std::invalid_argument("slabs: one weight per particle");
  Slabs s;
  if (ranks == 1) return s;
  if (x.size() < static_cast<std::size_t>(ranks)) throw std::invalid_argument("slabs: fewer particles than ranks");
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
  double sum = 0.0;
  std::size_t k = 0;
  for (int r = 1; r < ranks; ++r) {
    const double target = total * r / ranks;
    // the particles [0, k) lie left of the cut: the first whose running weight reaches the target, and any
    // at the same position as the last of them
    while (k < order.size() && sum < target) sum += weight[order[k++]];
    while (k > 0 && k < order.size() && x[order[k]] == x[order[k - 1]]) sum += weight[order[k++]];
    const std::size_t last = k > 0 ? k - 1 : 0;
    s.cuts.push_back(k < order.size() ? 0.5 * (x[order[last]] + x[order[k]]) : x[order[last]]);
  }
  const double lo = x[order.front()], hi = x[order.back()];
  for (int r = 0; r < ranks; ++r) {
    const double a = std::max(s.left(r), lo), b = std::min(s.right(r), hi);
    if (b - a < min_width) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "the flume (particles from x = %.4g to %.4g m) cut into %d slabs gives slab %d a width of %.4g m: "
                    "each needs at least the halo's %.4g m (use fewer ranks)",
                    lo, hi, ranks, r, b - a, min_width);
      throw std::invalid_argument(buf);
    }
  }
  return s;
}

Slabs rebalanced_slabs(const Slabs& now, const std::vector<double>& work, double x0, double w, double min_width) {
  const int ranks = now.count();
  if (ranks == 1 || work.empty()) return now;
  const double total = std::accumulate(work.begin(), work.end(), 0.0);
  if (!(total > 0.0)) return now;
  const double lo = x0, hi = x0 + w * static_cast<double>(work.size());
  Slabs next = now;
  double sum = 0.0;
  std::size_t b = 0;
  for (int r = 1; r < ranks; ++r) {
    const double target = total * r / ranks;
    while (b < work.size() && sum + work[b] <= target) sum += work[b++];
    // the edge of bin b, or the next one when the target lies in its nearer half
    double cut = x0 + w * static_cast<double>(b);
    if (b < work.size() && target - sum > 0.5 * work[b]) cut += w;
    const double was = now.cuts[r - 1];
    const double left = std::max(now.left(r - 1), lo), right = std::min(now.right(r), hi);
    cut = std::clamp(cut, was - 0.5 * (was - left), was + 0.5 * (right - was));
    next.cuts[r - 1] = cut;
  }
  // a cut that would leave a slab too narrow stays where it was; if one still would, nothing moves
  for (int r = 0; r + 1 < ranks; ++r) {
    const double a = r == 0 ? lo : next.cuts[r - 1], c = r + 2 == ranks ? hi : next.cuts[r + 1];
    if (next.cuts[r] - a < min_width || c - next.cuts[r] < min_width) next.cuts[r] = now.cuts[r];
  }
  for (int r = 1; r + 1 < ranks; ++r)
    if (next.cuts[r] - next.cuts[r - 1] < min_width) return now;
  return next;
}

HaloSides halo_sides(const Slabs& s, int r, double x, double width) {
  return {r > 0 && x < s.left(r) + width, r + 1 < s.count() && x >= s.right(r) - width};
}

}  // namespace sphflume
