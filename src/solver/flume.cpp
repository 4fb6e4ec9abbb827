#include "sphflume/solver/flume.hpp"

#include "sphflume/kern/boundary_force.hpp"
#include "sphflume/kern/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <unordered_map>
#include <utility>

namespace sphflume {

BedTable::BedTable(const Tank& t, double spacing) : x0(-1.0), step(spacing) {
  const double x1 = t.length + 1.0;
  const std::size_t n = static_cast<std::size_t>(std::ceil((x1 - x0) / step)) + 2;
  z.resize(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = t.bed.empty() ? 0.0 : t.bed_z(x0 + static_cast<double>(i) * step);
}

double BedTable::at(double x) const {
  const double f = (x - x0) / step;
  if (!(f > 0.0)) return z.front();
  const std::size_t i = static_cast<std::size_t>(f);
  if (i + 1 >= z.size()) return z.back();
  const double a = f - static_cast<double>(i);
  return z[i] + a * (z[i + 1] - z[i]);
}

TaitEos scene_eos(const FlumeParameters& s) { return TaitEos{s.fluid.rho0, s.numerics.c0, s.numerics.gamma}; }

namespace {

double hydrostatic_density(const FlumeParameters& s, const TaitEos& eos, double surface, double z) {
  if (z >= surface) return s.fluid.rho0;
  return tait_density(eos, s.fluid.rho0 * s.fluid.gravity * (surface - z));
}

}  // namespace

namespace {

double deepest_bed(const FlumeParameters& s) {
  double zlo = 1e300;
  for (const auto& b : s.tank.bed) zlo = std::min(zlo, b.z);
  return zlo;
}

// The thickness of the fill's row whose upper edge is `upper`: dz, or with particles.rows = "hydrostatic"
// dz rho0 / rho (a fixed point: rho at the cell's centre).
double compressed_row(const FlumeParameters& s, const TaitEos& eos, double level, double upper, double dz) {
  double t = dz;
  if (s.numerics.fill_rows == FillRows::lattice) return t;
  for (int k = 0; k < 4; ++k) t = dz * s.fluid.rho0 / hydrostatic_density(s, eos, level, upper - 0.5 * t);
  return t;
}

}  // namespace

// The rows of the fill below a still-water level: round(depth / dx) rows fill the deepest water column
// exactly (with particles.rows = "hydrostatic" each as thick as its particle's volume at the hydrostatic
// density, column_rows); the spacing dz of uncompressed water, which sets the particle mass rho0 dx dz,
// is fitted to that. A square lattice of dx would leave the flat part up to dx/2 low (1.8 cm for d = 0.70 m,
// dx = 0.022); the change from dx is at most dx^2 / (2 d), plus the compression, p / (rho0 c0^2) at most.
double fill_row_spacing(const FlumeParameters& s) {
  const double dx = s.numerics.dx;
  if (!s.fluid.level) return dx;
  const double level = *s.fluid.level, depth = level - deepest_bed(s);
  const int rows = static_cast<int>(std::max(1.0, std::round(depth / dx)));
  double dz = depth / rows;
  if (s.numerics.fill_rows == FillRows::lattice) return dz;
  const TaitEos eos = scene_eos(s);
  for (int k = 0; k < 6; ++k) {  // the filled depth is linear in dz to first order: rescale
    double upper = level;
    for (int j = 0; j < rows; ++j) upper -= compressed_row(s, eos, level, upper, dz);
    dz *= depth / (level - upper);
  }
  return dz;
}

namespace {

// The heights of a column's particles hanging from `top`, as many rows as fill the column to within half a
// row. With particles.rows = "hydrostatic" each row is as thick as its particle's volume at the hydrostatic
// density, m / (rho dx) = dz rho0 / rho (m = rho0 dx dz): the rows close up with depth as the water
// compresses (by p / (rho0 c0^2), 1% at the bottom of a tank with c0 = 10 sqrt(g d)). The particles' number
// density then agrees with their density, and the symmetric pressure term balances gravity to first order;
// on a lattice carrying hydrostatic densities it misses about 2.6 P / (rho0 c0^2) of g (measured,
// docs/validation/still_water.md), and the still tank starts by sinking.
std::vector<double> column_rows(const FlumeParameters& s, const TaitEos& eos, double top, double bed, double dz) {
  std::vector<double> z;
  if (s.numerics.fill_rows == FillRows::lattice) {
    const int n = static_cast<int>(std::lround(std::max(top - bed, 0.0) / dz));
    for (int j = 0; j < n; ++j) z.push_back(top - (j + 0.5) * dz);
    return z;
  }
  for (double upper = top;;) {
    const double t = compressed_row(s, eos, top, upper, dz);
    if (upper - bed < 0.5 * t) break;
    z.push_back(upper - 0.5 * t);
    upper -= t;
  }
  return z;
}

// Below a still-water level each column of width dx holds round(depth / dz) particles in rows hanging from
// the level, so that its volume matches the water column above the bed to within dz/2 with no bias (cells
// that must lie wholly above a sloping bed leave it dz/2 low on average: 1.1 cm on the paper's slope, which
// the water then loses from its level). The lowest particle keeps at least dz/4 from the bed.
void add_level_fill(const FlumeParameters& s, const TaitEos& eos, Particles& p) {
  const double dx = s.numerics.dx, dz = fill_row_spacing(s), level = *s.fluid.level;
  // particles.jitter: each particle displaced by up to +-jitter/2 of the spacing in x and z (a fixed seed,
  // so runs repeat), kept dz/4 from the bed and from the level
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> offset(-0.5 * s.numerics.jitter, 0.5 * s.numerics.jitter);
  const int ni = static_cast<int>(std::floor(s.tank.length / dx + 1e-9));
  for (int i = 0; i < ni; ++i) {
    const double x = (i + 0.5) * dx;
    const double bed = s.tank.bed_z(x);
    const double top = std::min(level, s.tank.height);
    const std::vector<double> rows = column_rows(s, eos, top, bed, dz);
    const int n = static_cast<int>(rows.size());
    for (int j = 0; j < n; ++j) {
      double z = rows[j];
      if (j == n - 1) z = std::max(z, bed + 0.25 * dz);
      double xj = x;
      if (s.numerics.jitter > 0.0) {
        xj = std::clamp(x + offset(rng) * dx, 0.25 * dx, s.tank.length - 0.25 * dx);
        const double lo = s.tank.bed_z(xj) + 0.25 * dz, hi = top - 0.25 * dz, zj = z + offset(rng) * dz;
        if (lo < hi) z = std::clamp(zj, lo, hi);
      }
      p.add(xj, z, hydrostatic_density(s, eos, level, z), Kind::fluid);
    }
  }
}

// Blocks (a dam-break column): lattice cells of dx wholly inside the block and above the bed, and not
// below a still-water level that already filled them.
void add_block_fill(const FlumeParameters& s, const TaitEos& eos, Particles& p) {
  const double dx = s.numerics.dx, tol = 1e-9 * dx;
  const int ni = static_cast<int>(std::floor(s.tank.length / dx + 1e-9));
  const double zlo = deepest_bed(s);
  const int nj = static_cast<int>(std::ceil((s.tank.height - zlo) / dx)) + 1;
  for (int i = 0; i < ni; ++i) {
    const double x = (i + 0.5) * dx;
    const double bed = s.tank.bed_z(x);
    for (int j = 0; j <= nj; ++j) {
      const double z = zlo + (j + 0.5) * dx;
      if (z - 0.5 * dx < bed - tol || z + 0.5 * dx > s.tank.height + tol) continue;
      if (s.fluid.level && z - 0.5 * dx < *s.fluid.level - tol) continue;
      double surface = -1e300;
      for (const auto& b : s.fluid.blocks)
        if (x - 0.5 * dx >= b.x_min - tol && x + 0.5 * dx <= b.x_max + tol && z - 0.5 * dx >= b.z_min - tol &&
            z + 0.5 * dx <= b.z_max + tol)
          surface = std::max(surface, b.z_max);
      if (surface == -1e300) continue;
      p.add(x, z, hydrostatic_density(s, eos, surface, z), Kind::fluid);
    }
  }
}

void add_fluid(const FlumeParameters& s, const TaitEos& eos, Particles& p) {
  if (s.fluid.level) add_level_fill(s, eos, p);
  if (!s.fluid.blocks.empty()) add_block_fill(s, eos, p);
}

// The tank outline as one polyline walked with the fluid on its left: down the left wall, along the bed,
// up the right wall. With a paddle there is no left wall: the bed starts `back` behind the paddle's rest
// position so that the paddle never uncovers it. Each segment is (a, b).
std::vector<std::pair<BedPoint, BedPoint>> tank_outline(const Tank& t, double back) {
  std::vector<BedPoint> pts;
  if (back > 0.0) {
    pts.push_back({-back, t.bed_z(0.0)});
  } else {
    pts.push_back({0.0, t.height});
  }
  pts.push_back({0.0, t.bed_z(0.0)});
  for (const auto& b : t.bed)
    if (b.x > 0.0 && b.x < t.length) pts.push_back(b);
  pts.push_back({t.length, t.bed_z(t.length)});
  if (t.bed_z(t.length) < t.height) pts.push_back({t.length, t.height});
  std::vector<std::pair<BedPoint, BedPoint>> segs;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (std::hypot(pts[k].x - pts[k - 1].x, pts[k].z - pts[k - 1].z) > 1e-12) segs.push_back({pts[k - 1], pts[k]});
  return segs;
}

// How far behind its rest position the bed must reach under a paddle: its stroke limit when one is set,
// else the water depth (far more than any non-breaking wave needs), plus the wall rows; a whole number of
// spacings, so that the bed's rows behind the paddle continue the lattice of the rows in front of it. (A
// fractional length offset the two lattices where the segments' extensions overlap at x = 0: at an offset
// over the point set's 0.45 dx both were kept, a bed of twice the density under the paddle; under it the
// seam at x = 3 dx left a hole 1.3-1.5 dx wide. Either let a fluid particle through the paddle-bed corner
// within 0.05 s at kd 2.5 and dx = 0.00503 m: docs/validation/transfer.md, "The bed under the paddle".)
double paddle_back_travel(const FlumeParameters& s) {
  if (!s.piston) return 0.0;
  const double dx = s.numerics.dx;
  const double depth = std::max(s.fluid.level.value_or(s.surface_level()) - s.tank.bed_z(0.0), dx);
  const double stroke = std::min(s.piston->stroke_limit, depth);
  return std::ceil(stroke / dx - 1e-9) * dx + (s.numerics.boundary_layers + 1) * dx;
}

// Spatial hash that refuses a point closer than `min_dist` to one already accepted.
class PointSet {
 public:
  explicit PointSet(double min_dist) : d_(min_dist) {}
  bool insert(double x, double z) {
    const long cx = static_cast<long>(std::floor(x / d_)), cz = static_cast<long>(std::floor(z / d_));
    for (long a = cx - 1; a <= cx + 1; ++a)
      for (long b = cz - 1; b <= cz + 1; ++b) {
        auto it = cells_.find(key(a, b));
        if (it == cells_.end()) continue;
        for (const auto& q : it->second)
          if ((q.first - x) * (q.first - x) + (q.second - z) * (q.second - z) < d_ * d_) return false;
      }
    cells_[key(cx, cz)].push_back({x, z});
    return true;
  }

 private:
  static long long key(long a, long b) { return (static_cast<long long>(a) << 32) ^ (b & 0xffffffffLL); }
  double d_;
  std::unordered_map<long long, std::vector<std::pair<double, double>>> cells_;
};

// Rows of boundary particles behind each wall segment (the dynamic boundary of Dalrymple & Knio 2000, or
// the kernel-completion rows of the repulsive wall): lattice rows at (k+1/2) dx continue the fluid lattice,
// staggered rows (SPHysics) sit at (k+1) dx/2, shifted dx/2 along the wall from row to row. Segments are
// extended past their ends so convex corners fill; points that would sit inside the fluid region are dropped.
void add_boundary_rows(const FlumeParameters& s, const TaitEos& eos, Particles& p, int layers, bool lattice) {
  const double dx = s.numerics.dx;
  const double ext = layers * dx;
  PointSet seen(0.45 * dx);
  const double reach = 2.0 * s.numerics.h;
  for (int k = 0; k < layers; ++k) {
    const double off = lattice ? (k + 0.5) * dx : (k + 1) * 0.5 * dx;
    const double shift = lattice ? 0.0 : (k % 2) * 0.5 * dx;
    for (const auto& [a, b] : tank_outline(s.tank, paddle_back_travel(s))) {
      const double L = std::hypot(b.x - a.x, b.z - a.z);
      const double tx = (b.x - a.x) / L, tz = (b.z - a.z) / L;
      const double nx = tz, nz = -tx;  // outward (away from the fluid, which is on the left)
      const int m0 = static_cast<int>(std::floor((-ext - shift) / dx));
      const int m1 = static_cast<int>(std::ceil((L + ext - shift) / dx));
      for (int m = m0; m <= m1; ++m) {
        const double sp = (m + 0.5) * dx + shift;
        if (sp < -ext || sp > L + ext) continue;
        const double x = a.x + sp * tx + off * nx, z = a.z + sp * tz + off * nz;
        if (z > s.tank.height + 1e-9) continue;
        const bool inside_x = x > 0.0 && x < s.tank.length;
        if (inside_x && z > s.tank.bed_z(x) - 0.2 * dx) continue;  // would sit in the fluid region
        if (!seen.insert(x, z)) continue;
        p.add(x, z, hydrostatic_density(s, eos, s.fluid.surface_at(x, reach), z), Kind::boundary);
      }
    }
  }
}

// Particles added since the last normal (fluid, kernel-completion rows) get a zero normal.
void zero_normals_to_end(Flume& f) {
  f.normal_x.resize(f.particles.size(), 0.0);
  f.normal_z.resize(f.particles.size(), 0.0);
}

// Repulsive boundary (Monaghan & Kos 1999): one row of force particles at spacing db = dx/2, each with its
// inward normal, and (with layers > 0) rows of kernel-completion particles at zero normal between the row and
// the wall surface. The force row stands `repulsive_row_offset` behind the surface.
void add_repulsive_boundary(const FlumeParameters& s, Flume& f) {
  const int layers = s.numerics.boundary_layers;
  if (layers > 0) {
    add_boundary_rows(s, f.eos, f.particles, layers, true);
    zero_normals_to_end(f);
  }
  const double db = 0.5 * s.numerics.dx;
  f.wall_spacing = db;
  f.wall_offset = repulsive_row_offset(s, false);
  const double wall_offset = repulsive_row_offset(s, true);
  PointSet seen(0.45 * db);
  for (const auto& [a, b] : tank_outline(s.tank, paddle_back_travel(s))) {
    const double L = std::hypot(b.x - a.x, b.z - a.z);
    const double tx = (b.x - a.x) / L, tz = (b.z - a.z) / L;
    const double nx = -tz, nz = tx;  // inward: the fluid is on the left of the walk
    const double off = std::abs(tz) > std::abs(tx) ? wall_offset : f.wall_offset;
    const double ext = std::max(off, 0.0);  // reach the neighbouring segment's row at convex corners
    const int n = std::max(1, static_cast<int>(std::round((L + 2.0 * ext) / db)));
    const double step = (L + 2.0 * ext) / n;
    for (int m = 0; m <= n; ++m) {
      const double sp = -ext + m * step;
      const double x = a.x + sp * tx - off * nx, z = a.z + sp * tz - off * nz;
      if (z > s.tank.height + 1e-9) continue;
      if (!seen.insert(x, z)) continue;
      f.particles.add(x, z, s.fluid.rho0, Kind::boundary);
      f.normal_x.push_back(nx);
      f.normal_z.push_back(nz);
    }
  }
}

// Acceleration along the wall normal n of a fluid particle in the first row of a hydrostatic lattice that
// stands `psi` from a straight repulsive wall, with its centre at height zi: the SPH pressure force of its
// truncated neighbourhood, the weight's normal part, and the Monaghan & Kos (1999) wall force.
template <class K>
double first_row_acceleration(const FlumeParameters& s, double psi, double nx, double nz, double zi) {
  const double dx = s.numerics.dx, h = s.numerics.h, rho0 = s.fluid.rho0, g = s.fluid.gravity;
  const TaitEos eos = scene_eos(s);
  const double level = s.surface_level(), d0 = std::max(s.max_depth(), dx);
  const double tx = nz, tz = -nx;
  auto rho_at = [&](double z) { return tait_density(eos, rho0 * g * std::max(level - z, 0.0)); };
  const double rhoi = rho_at(zi), pri = tait_pressure(eos, rhoi) / (rhoi * rhoi), m = rho0 * dx * dx;
  const int reach = static_cast<int>(std::ceil(2.0 * h / dx)) + 1;
  double an = -g * nz;
  for (int k = 0; k <= reach; ++k)
    for (int c = -reach; c <= reach; ++c) {
      if (k == 0 && c == 0) continue;
      const double rx = -(k * dx * nx + c * dx * tx), rz = -(k * dx * nz + c * dx * tz);  // r_ij = r_i - r_j
      const double rhoj = rho_at(zi - rz), prj = tait_pressure(eos, rhoj) / (rhoj * rhoj);
      an += -m * (pri + prj) * K::dWdr_over_r(std::hypot(rx, rz), h) * (rx * nx + rz * nz);
    }
  const double db = 0.5 * dx;
  const double eps = monaghan_kos_1999_eps(zi - level, d0, 0.0, eos.c0);
  const int nw = static_cast<int>(std::ceil(2.0 * h / db));
  for (int k = -nw; k <= nw; ++k)
    an += monaghan_kos_1999_R(psi, h, tait_sound_speed(eos, rhoi)) * monaghan_kos_1999_P(k * db, db) * eps;
  return an;
}

}  // namespace

double repulsive_equilibrium_standoff(const FlumeParameters& s, bool vertical_wall) {
  const double level = s.surface_level(), d0 = std::max(s.max_depth(), s.numerics.dx);
  auto accel = [&](double psi) {
    // the bed at its deepest point; an end wall at mid-depth (its balance does not depend on depth)
    const double nx = vertical_wall ? 1.0 : 0.0, nz = vertical_wall ? 0.0 : 1.0;
    const double zi = vertical_wall ? level - 0.5 * d0 : level - d0 + psi;
    return with_kernel(s.numerics.kernel, [&](auto k) { return first_row_acceleration<decltype(k)>(s, psi, nx, nz, zi); });
  };
  // The wall force falls off with distance: bisect for the stand-off where the net acceleration vanishes.
  double lo = 0.05 * s.numerics.dx, hi = 2.0 * s.numerics.h * 0.999;
  if (!(accel(lo) > 0.0) || !(accel(hi) < 0.0)) return 0.5 * s.numerics.dx;  // no equilibrium: wall on the surface
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (accel(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double repulsive_row_offset(const FlumeParameters& s, bool vertical_wall) {
  const double dx = s.numerics.dx;
  // completed kernel: the first fluid row (dx/2 in front of the surface) stands 2h from the force row, so
  // the wall force is zero at rest and only acts on fluid that comes closer than its rest position
  if (s.numerics.boundary_layers > 0) return 2.0 * s.numerics.h - 0.5 * dx;
  return repulsive_equilibrium_standoff(s, vertical_wall) - 0.5 * dx;
}

namespace {
// The paddle: a vertical wall at x = 0 (its rest position) from the bed to the top of the tank, built like the
// end walls of the chosen boundary model, of kind `paddle` so that the motion moves it.
void add_paddle_rows(const FlumeParameters& s, const TaitEos& eos, Particles& p, int layers, bool lattice) {
  const double dx = s.numerics.dx, bed = s.tank.bed_z(0.0);
  for (int k = 0; k < layers; ++k) {
    const double x = lattice ? -(k + 0.5) * dx : -(k + 1) * 0.5 * dx;
    const double shift = lattice ? 0.0 : (k % 2) * 0.5 * dx;
    for (double z = bed + 0.5 * dx + shift; z <= s.tank.height + 1e-9; z += dx)
      p.add(x, z, hydrostatic_density(s, eos, s.fluid.surface_at(x, 2.0 * s.numerics.h), z), Kind::paddle);
  }
}

void add_repulsive_paddle(const FlumeParameters& s, Flume& f) {
  if (s.numerics.boundary_layers > 0) {
    add_paddle_rows(s, f.eos, f.particles, s.numerics.boundary_layers, true);
    zero_normals_to_end(f);
  }
  const double db = f.wall_spacing, off = repulsive_row_offset(s, true);
  for (double z = s.tank.bed_z(0.0) + 0.5 * db; z <= s.tank.height + 1e-9; z += db) {
    f.particles.add(-off, z, s.fluid.rho0, Kind::paddle);
    f.normal_x.push_back(1.0);
    f.normal_z.push_back(0.0);
  }
}

// mDBC (English et al. 2022): each wall particle's offset to its ghost node, twice the vector to the nearest
// point of the wall surface (the tank outline, or the paddle's face at its rest position x = 0), so that the
// node stands as far inside the water as the particle stands behind the wall. Behind a corner of the outline
// the nearest point is the corner and the node the particle's reflection through it. The offsets travel in
// Flume::normal_x, normal_z, zero for the fluid; a paddle particle's moves with it.
void add_ghost_offsets(const FlumeParameters& s, Flume& f) {
  const Particles& P = f.particles;
  const auto outline = tank_outline(s.tank, paddle_back_travel(s));
  f.normal_x.assign(P.size(), 0.0);
  f.normal_z.assign(P.size(), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid) continue;
    if (P.kind[i] == Kind::paddle) {
      f.normal_x[i] = -2.0 * P.x[i];
      continue;
    }
    double best = 1e300;
    for (const auto& [a, b] : outline) {
      const double ex = b.x - a.x, ez = b.z - a.z;
      const double t = std::clamp(((P.x[i] - a.x) * ex + (P.z[i] - a.z) * ez) / (ex * ex + ez * ez), 0.0, 1.0);
      const double vx = a.x + t * ex - P.x[i], vz = a.z + t * ez - P.z[i];
      if (vx * vx + vz * vz < best) {
        best = vx * vx + vz * vz;
        f.normal_x[i] = 2.0 * vx;
        f.normal_z[i] = 2.0 * vz;
      }
    }
  }
}

}  // namespace

Flume build_flume(const FlumeParameters& s) {
  Flume f;
  f.eos = scene_eos(s);
  add_fluid(s, f.eos, f.particles);
  if (has_wall_rows(s.numerics.boundary)) {
    const bool lattice = s.numerics.arrangement == BoundaryArrangement::lattice;
    add_boundary_rows(s, f.eos, f.particles, s.numerics.boundary_layers, lattice);
    if (s.piston) add_paddle_rows(s, f.eos, f.particles, s.numerics.boundary_layers, lattice);
    if (s.numerics.boundary == BoundaryModelKind::mdbc) add_ghost_offsets(s, f);
  } else {
    zero_normals_to_end(f);
    add_repulsive_boundary(s, f);
    if (s.piston) add_repulsive_paddle(s, f);
  }
  f.particles.mass = s.fluid.rho0 * s.numerics.dx * fill_row_spacing(s);
  f.particles.finalise();
  return f;
}

}  // namespace sphflume
