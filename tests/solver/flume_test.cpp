#include "sphflume/solver/flume.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/solver/integrator.hpp"

namespace sphflume {
namespace {

Scene tank_scene(const std::string& extra = "", const std::vector<std::string>& sets = {}) {
  return load_scene_text(R"(
[tank]
length = 1.0
height = 0.6
bed = [[0.0, 0.0], [0.5, 0.0], [1.0, 0.1]]
[fluid]
level = 0.3
[particles]
dx = 0.02
[time]
end = 0.1
)" + extra, "f.toml", sets).scene;
}

TEST(Flume, FluidFillsBelowLevelAboveBedWithHydrostaticDensity) {
  const Scene s = tank_scene();
  const Flume f = build_flume(s);
  const Particles& p = f.particles;
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    area += s.numerics.dx * fill_row_spacing(s);
    EXPECT_LT(p.z[i], 0.3);
    EXPECT_GE(p.z[i], s.tank.bed_z(p.x[i]) + 0.25 * fill_row_spacing(s) - 1e-9);
    EXPECT_NEAR(tait_pressure(f.eos, p.rho[i]), 1000.0 * 9.81 * (0.3 - p.z[i]), 1e-6);
  }
  // wetted area: 0.5*0.3 + trapezoid 0.5 * (0.3 + 0.2)/2 = 0.275 m^2: each column holds its depth to within
  // dz/2 with no bias, so the total is within a few particles' area (a wholly-above-bed staircase fill
  // would be short by about 25 columns x dz/2 x dx = 0.005 m^2)
  EXPECT_NEAR(area, 0.275, 0.0012);
  EXPECT_DOUBLE_EQ(p.mass, 1000.0 * 0.02 * 0.02);
}

// particles.rows = "hydrostatic": each row as thick as its particle's volume at the hydrostatic density,
// so the spacing closes up with depth and the column still fills the depth of water exactly.
TEST(Flume, HydrostaticRowsAreAsThickAsTheirParticlesVolume) {
  const Scene s = tank_scene("", {"particles.rows=hydrostatic", "eos.c0_coefficient=5"});
  const Flume f = build_flume(s);
  const Particles& p = f.particles;
  std::vector<double> column;  // the deepest column, x = 0.01, top down
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && std::abs(p.x[i] - 0.01) < 1e-9) column.push_back(p.z[i]);
  std::sort(column.rbegin(), column.rend());
  ASSERT_EQ(column.size(), 15u);  // 0.3 m of water, dx = 0.02
  double filled = 0.0;
  for (std::size_t k = 0; k < column.size(); ++k) {
    const double rho = 1000.0 * std::pow(1.0 + 1000.0 * 9.81 * (0.3 - column[k]) / tait_B(f.eos), 1.0 / 7.0);
    const double thickness = p.mass / (rho * 0.02);
    filled += thickness;
    if (k + 1 < column.size()) {  // neighbouring rows stand the mean of their thicknesses apart
      const double rho_next = 1000.0 * std::pow(1.0 + 1000.0 * 9.81 * (0.3 - column[k + 1]) / tait_B(f.eos), 1.0 / 7.0);
      EXPECT_NEAR(column[k] - column[k + 1], 0.5 * (thickness + p.mass / (rho_next * 0.02)), 1e-6) << k;
    }
  }
  EXPECT_NEAR(filled, 0.3, 1e-6);
  EXPECT_LT(column[0] - column[1], column[13] - column[14] + 1e-3);
  EXPECT_GT(column[0] - column[1], column[13] - column[14]);  // closer at depth
}

// The still tank's first evaluation (cases/still_water.toml, c0 = 10 sqrt(g d)): the net vertical
// acceleration of the fluid away from the bed and the surface. On a lattice with hydrostatic densities the
// symmetric pressure term misses about 2.6 P / (rho0 c0^2) of g, so the water sinks, the more the deeper
// (0.026 g at the bottom); with hydrostatic rows the part that grows with depth is gone, what remains is
// under 0.01 g (the kernel's gradient moment on the lattice, docs/validation/still_water.md).
double interior_acceleration(const std::string& rows, double z_lo, double z_hi) {
  const auto ls = load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/cases/still_water.toml", {"particles.rows=" + rows});
  Integrator it(ls.scene, build_flume(ls.scene));
  it.step(1e-9);
  const Particles& p = it.particles();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && p.z[i] > z_lo && p.z[i] < z_hi && p.x[i] > 0.1 && p.x[i] < 0.9) {
      sum += p.az[i];
      ++n;
    }
  return sum / n / 9.81;
}

TEST(Flume, HydrostaticRowsStartTheStillTankInBalance) {
  const double lattice_deep = interior_acceleration("lattice", 0.06, 0.14), lattice_high = interior_acceleration("lattice", 0.34, 0.42);
  const double rows_deep = interior_acceleration("hydrostatic", 0.06, 0.14), rows_high = interior_acceleration("hydrostatic", 0.34, 0.42);
  std::printf("az / g at z = 0.06-0.14 m and 0.34-0.42 m: lattice %.4f %.4f, hydrostatic rows %.4f %.4f\n", lattice_deep,
              lattice_high, rows_deep, rows_high);
  EXPECT_LT(lattice_deep, -0.015);  // the defect this fill removes
  EXPECT_LT(std::abs(rows_deep), 0.01);
  EXPECT_LT(std::abs(rows_high), 0.01);
  EXPECT_LT(std::abs(rows_deep - rows_high), 0.25 * std::abs(lattice_deep - lattice_high));
}

TEST(Flume, JitterDisplacesTheFillWithinItsBoundsAndRepeats) {
  const Flume lattice = build_flume(tank_scene());
  const Scene js = tank_scene("", {"particles.jitter=0.3"});
  const Flume a = build_flume(js), b = build_flume(js);
  ASSERT_EQ(a.particles.size(), lattice.particles.size());
  const double dz = fill_row_spacing(js);
  double moved = 0.0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles.x[i], b.particles.x[i]);  // a fixed seed: the same fill every time
    if (a.particles.kind[i] != Kind::fluid) continue;
    const double ddx = std::abs(a.particles.x[i] - lattice.particles.x[i]);
    const double ddz = std::abs(a.particles.z[i] - lattice.particles.z[i]);
    EXPECT_LE(ddx, 0.15 * 0.02 + 1e-12);
    EXPECT_GE(a.particles.z[i], js.tank.bed_z(a.particles.x[i]) + 0.25 * dz - 1e-9);
    EXPECT_LE(a.particles.z[i], 0.3 - 0.25 * dz + 1e-9);
    moved = std::max(moved, std::max(ddx, ddz));
  }
  EXPECT_GT(moved, 0.1 * 0.02);
}

double distance_to_segment(double px, double pz, double ax, double az, double bx, double bz) {
  const double tx = bx - ax, tz = bz - az;
  const double s = std::clamp(((px - ax) * tx + (pz - az) * tz) / (tx * tx + tz * tz), 0.0, 1.0);
  return std::hypot(px - ax - s * tx, pz - az - s * tz);
}

double distance_to_outline(const Scene& s, double x, double z) {
  double d = std::min(distance_to_segment(x, z, 0.0, s.tank.height, 0.0, s.tank.bed_z(0.0)),
                      distance_to_segment(x, z, s.tank.length, s.tank.bed_z(s.tank.length), s.tank.length, s.tank.height));
  for (std::size_t k = 1; k < s.tank.bed.size(); ++k)
    d = std::min(d, distance_to_segment(x, z, s.tank.bed[k - 1].x, s.tank.bed[k - 1].z, s.tank.bed[k].x, s.tank.bed[k].z));
  return d;
}

TEST(Flume, DynamicBoundaryRowsLieBehindTheWalls) {
  const Scene s = tank_scene();
  const Flume f = build_flume(s);
  const Particles& p = f.particles;
  std::size_t nb = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::boundary) continue;
    ++nb;
    const bool behind_wall = p.x[i] < 0.0 || p.x[i] > 1.0;
    const bool below_bed = p.z[i] < s.tank.bed_z(p.x[i]);
    EXPECT_TRUE(behind_wall || below_bed) << p.x[i] << " " << p.z[i];
    // no boundary particle farther from the tank outline than the second row (1.5 dx), or than the corner
    // of that row's square fill around a convex corner (1.5 sqrt(2) dx)
    EXPECT_LT(distance_to_outline(s, p.x[i], p.z[i]), 1.5 * std::sqrt(2.0) * s.numerics.dx + 1e-9) << p.x[i] << " " << p.z[i];
  }
  // flat bed row: 50 columns x 2 rows; walls 2 x 2 x (0.6 / 0.02) rows: roughly 100 + 120 + slope
  EXPECT_GT(nb, 200u);
}

// mDBC: each wall particle's ghost node (the particle plus its offset) is its reflection through the nearest
// point of the wall surface, inside the tank; the flat bed's row k straight above at (k + 1/2) dx, a
// corner's particles reflected through the corner. Without a paddle the left wall is a wall like the others.
TEST(Flume, MirroredWallGhostNodesAreTheWallParticlesReflectedIntoTheTank) {
  const Scene s = tank_scene("[boundary]\nmodel = \"mdbc\"\nlayers = 3\n");
  const Flume f = build_flume(s);
  const Particles& p = f.particles;
  const double dx = s.numerics.dx;
  ASSERT_EQ(f.normal_x.size(), p.size());
  std::size_t flat = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) {
      EXPECT_EQ(f.normal_x[i], 0.0);
      EXPECT_EQ(f.normal_z[i], 0.0);
      continue;
    }
    const double xg = p.x[i] + f.normal_x[i], zg = p.z[i] + f.normal_z[i];
    EXPECT_GE(xg, -1e-9) << p.x[i] << " " << p.z[i];
    EXPECT_LE(xg, 1.0 + 1e-9) << p.x[i] << " " << p.z[i];
    EXPECT_GE(zg, s.tank.bed_z(xg) - 1e-9) << p.x[i] << " " << p.z[i];
    // the offset is twice the way to the nearest wall; the node is no farther from the walls than the particle
    // (nearer where it lands by another wall, in the corner of the bed and the end wall)
    const double behind = distance_to_outline(s, p.x[i], p.z[i]);
    EXPECT_NEAR(std::hypot(f.normal_x[i], f.normal_z[i]), 2.0 * behind, 1e-9) << p.x[i] << " " << p.z[i];
    EXPECT_LE(distance_to_outline(s, xg, zg), behind + 1e-9) << p.x[i] << " " << p.z[i];
    EXPECT_GT(behind, 0.45 * dx);  // the first row's node stands dx from it
    if (p.x[i] > 0.1 && p.x[i] < 0.4) {
      ++flat;
      EXPECT_NEAR(f.normal_x[i], 0.0, 1e-12);
      EXPECT_NEAR(f.normal_z[i], -2.0 * p.z[i], 1e-12);
    }
  }
  EXPECT_EQ(flat, 3u * 15u);  // three rows of the 15 columns between x = 0.1 and 0.4
}

// With a paddle, its rows mirror through its face at the rest position x = 0.
TEST(Flume, MirroredPaddleGhostNodesStandInFrontOfItsFace) {
  Scene s = tank_scene("[boundary]\nmodel = \"mdbc\"\n");
  s.piston = PistonPaddle{};
  const Flume f = build_flume(s);
  const Particles& p = f.particles;
  std::size_t paddle = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::paddle) continue;
    ++paddle;
    EXPECT_LT(p.x[i], 0.0);
    EXPECT_DOUBLE_EQ(f.normal_x[i], -2.0 * p.x[i]);
    EXPECT_EQ(f.normal_z[i], 0.0);
  }
  EXPECT_GT(paddle, 50u);
}

// The bed behind the paddle's rest position and the bed in front of it are one lattice, whatever the
// depth's ratio to dx: at dx = 0.00503 m (depth / dx = 99.5) the two overlapped offset by half a spacing and
// both were kept, and at dx = 0.00402 m the seam left a 1.38 dx hole; either let a fluid particle through the
// paddle-bed corner (docs/validation/transfer.md, "The bed under the paddle").
TEST(Flume, TheBedUnderAndBehindThePaddleIsOneLattice) {
  for (const double dx : {0.00502625, 0.00402, 0.006284, 0.00837758, 0.01}) {
    const std::string text = "[tank]\nlength = 0.3\nheight = 0.6\n[fluid]\nlevel = 0.5\n[particles]\ndx = " +
                             std::to_string(dx) + "\n[sph]\nh_over_dx = 2.0\n[time]\nend = 0.1\n";
    Scene s = load_scene_text(text, "f.toml").scene;
    s.piston = PistonPaddle{};  // what a [paddle] without a stroke limit gives the builder (coupling/ reads it)
    const Flume f = build_flume(s);
    const Particles& p = f.particles;
    const double d = s.numerics.dx;
    for (int row = 0; row < s.numerics.boundary_layers; ++row) {
      std::vector<double> xs;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::boundary && std::abs(p.z[i] + (row + 0.5) * d) < 1e-9 && std::abs(p.x[i]) < 10 * d)
          xs.push_back(p.x[i]);
      std::sort(xs.begin(), xs.end());
      ASSERT_GT(xs.size(), 15u) << "dx " << dx << " row " << row;
      for (std::size_t j = 1; j < xs.size(); ++j)
        EXPECT_NEAR(xs[j] - xs[j - 1], d, 1e-9 * d) << "dx " << dx << " row " << row << " at x = " << xs[j];
      // the fluid's columns stand at (i + 1/2) dx: the bed continues them
      EXPECT_NEAR(std::remainder(xs.front() / d - 0.5, 1.0), 0.0, 1e-9) << "dx " << dx;
    }
  }
}

TEST(Flume, RepulsiveWallHasAForceRowWithInwardNormalsAndKernelCompletionRows) {
  const Scene s = tank_scene("[boundary]\nmodel = \"repulsive\"\n");
  // h = 1.3 dx: the first fluid row's support reaches 2h - dx/2 = 2.1 dx behind the wall, two rows fill it
  EXPECT_EQ(s.numerics.boundary_layers, 2);
  const Flume f = build_flume(s);
  const Particles& p = f.particles;
  const double dx = s.numerics.dx;
  ASSERT_EQ(f.normal_x.size(), p.size());
  EXPECT_NEAR(f.wall_offset, 2.0 * s.numerics.h - 0.5 * dx, 1e-12);
  int force_row = 0, completion[2] = {0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::boundary) continue;
    const double n = std::hypot(f.normal_x[i], f.normal_z[i]);
    const bool flat_bed = p.x[i] > 0.05 && p.x[i] < 0.45;
    if (n > 0.0) {
      EXPECT_NEAR(n, 1.0, 1e-12);
      if (p.x[i] < 0.0 && p.z[i] > 0.05) {  // left wall
        EXPECT_NEAR(f.normal_x[i], 1.0, 1e-12);
      }
      if (flat_bed) {
        EXPECT_NEAR(p.z[i], -f.wall_offset, 1e-12);
        EXPECT_NEAR(f.normal_z[i], 1.0, 1e-12);
        ++force_row;
      }
    } else if (flat_bed) {  // completion rows continue the fluid lattice: (k + 1/2) dx behind the bed
      const int k = static_cast<int>(std::lround(-p.z[i] / dx - 0.5));
      ASSERT_TRUE(k == 0 || k == 1) << p.z[i];
      EXPECT_NEAR(p.z[i], -(k + 0.5) * dx, 1e-12);
      ++completion[k];
    }
  }
  EXPECT_DOUBLE_EQ(f.wall_spacing, 0.01);
  EXPECT_NEAR(force_row, 0.4 / f.wall_spacing, 2);  // spacing dx/2 along the flat bed, x in (0.05, 0.45)
  EXPECT_NEAR(completion[0], 0.4 / dx, 1);
  EXPECT_EQ(completion[0], completion[1]);
}

TEST(Flume, ForceOnlyRepulsiveWallStandsWhereTheFirstFluidRowIsInEquilibrium) {
  const Scene s = tank_scene("[boundary]\nmodel = \"repulsive\"\nlayers = 0\n");
  const double bed = repulsive_equilibrium_standoff(s, false), wall = repulsive_equilibrium_standoff(s, true);
  // The truncated kernel pushes the first row towards a force-only wall; the balance lies beyond dx/2
  // (measured 0.0183 m for dx = 0.02, h = 0.026) and inside the kernel support.
  EXPECT_GT(bed, 0.5 * s.numerics.dx);
  EXPECT_LT(bed, 2.0 * s.numerics.h);
  EXPECT_GT(wall, 0.5 * s.numerics.dx);
  const Flume f = build_flume(s);
  EXPECT_NEAR(f.wall_offset, bed - 0.5 * s.numerics.dx, 1e-12);
  bool found = false;
  for (std::size_t i = 0; i < f.particles.size(); ++i)
    if (f.particles.kind[i] == Kind::boundary) {
      EXPECT_NEAR(std::hypot(f.normal_x[i], f.normal_z[i]), 1.0, 1e-12);  // no completion rows
      if (f.particles.x[i] > 0.1 && f.particles.x[i] < 0.4) {
        EXPECT_NEAR(f.particles.z[i], -f.wall_offset, 1e-12);
        found = true;
      }
    }
  EXPECT_TRUE(found);
}

TEST(BedTable, InterpolatesTheProfile) {
  const Scene s = tank_scene();
  const BedTable t(s.tank, 0.005);
  for (double x : {0.0, 0.3, 0.5, 0.77, 1.0}) EXPECT_NEAR(t.at(x), s.tank.bed_z(x), 1e-12);
}

}  // namespace
}  // namespace sphflume
