#include "sphflume/sweep/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sphflume {

NeighbourGrid::NeighbourGrid(double x_lo, double x_hi, double z_lo, double z_hi, double cell_size)
    : x_min(x_lo), z_min(z_lo), cell(cell_size) {
  const double nx = std::ceil((x_hi - x_lo) / cell_size), nz = std::ceil((z_hi - z_lo) / cell_size);
  // The scene loader bounds the particles and h >= dx / 2, so a grid this large is a caller's error.
  if (!(nx * nz <= 2e9)) throw std::runtime_error("neighbour grid: " + std::to_string(nx) + " x " + std::to_string(nz) + " cells");
  ncx = std::max(1, static_cast<int>(nx));
  ncz = std::max(1, static_cast<int>(nz));
  cell_start.assign(static_cast<std::size_t>(ncx) * ncz + 1, 0);
}

int NeighbourGrid::cell_x(double x) const {
  const double c = std::floor((x - x_min) / cell);
  return c < 0 ? 0 : (c >= ncx ? ncx - 1 : static_cast<int>(c));  // NaN lands in cell 0
}
int NeighbourGrid::cell_z(double z) const {
  const double c = std::floor((z - z_min) / cell);
  return c < 0 ? 0 : (c >= ncz ? ncz - 1 : static_cast<int>(c));
}

namespace {
template <class T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& tmp) {
  tmp.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = v[order[k]];
  v.swap(tmp);
}
}  // namespace

bool NeighbourGrid::sort(Particles& p, const std::vector<std::vector<double>*>& extra) {
  const std::size_t n = p.size();
  const std::size_t ncell = static_cast<std::size_t>(ncx) * ncz;
  bool unchanged = cell_of.size() == n;
  std::vector<std::uint32_t>& fresh = fresh_;
  fresh.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    fresh[i] = cell_index(p.x[i], p.z[i]);
    if (unchanged && (i > 0 && fresh[i] < fresh[i - 1])) unchanged = false;
  }
  if (unchanged) {  // still sorted: only the offsets may need refreshing
    if (fresh == cell_of) return false;
    cell_of = fresh;
  } else {
    count_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++count_[fresh[i] + 1];
    for (std::size_t c = 0; c < ncell; ++c) count_[c + 1] += count_[c];
    order_.resize(n);
    std::vector<std::uint32_t>& next = next_;
    next.assign(count_.begin(), count_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[next[fresh[i]]++] = static_cast<std::uint32_t>(i);
    for (auto* v : {&p.x, &p.z, &p.u, &p.w, &p.rho}) permute(*v, order_, scratch_);
    for (auto* v : extra) permute(*v, order_, scratch_);
    std::vector<Kind> tk;
    permute(p.kind, order_, tk);
    std::vector<std::int32_t> ti;
    permute(p.id, order_, ti);
    cell_of.resize(n);
    for (std::size_t k = 0; k < n; ++k) cell_of[k] = fresh[order_[k]];
  }
  cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start[cell_of[i] + 1];
  for (std::size_t c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  return true;
}

}  // namespace sphflume
