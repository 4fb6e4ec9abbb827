#pragma once
// Runs a dam-break case and records its surge front at every step: in metres against seconds, and as x/a
// against T = t sqrt(2 g / a) (a = the column's width, Martin & Moyce's scaling). The front is the largest
// fluid-particle x plus dx/2 (the edge of the particle's cell).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume::testing {

struct FrontHistory {
  std::vector<double> t, x;  // seconds, metres
  std::vector<double> T, Z;  // t sqrt(2 g / a), x / a: Martin & Moyce's variables, which the data sets use
  RunResult run;
  double a = 0.0, column_height = 0.0, gravity = 0.0, rho0 = 0.0, dx = 0.0, tank_length = 0.0;
  // The first time the front comes within `gap` of x_reached; NaN when it never does.
  double first_time_at(double x_reached, double gap) const {
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k] >= x_reached - gap) return t[k];
    return std::nan("");
  }
  double at(double Tq) const {  // linear interpolation
    auto it = std::lower_bound(T.begin(), T.end(), Tq);
    if (it == T.begin()) return Z.front();
    if (it == T.end()) return Z.back();
    const std::size_t k = static_cast<std::size_t>(it - T.begin());
    return Z[k - 1] + (Z[k] - Z[k - 1]) * (Tq - T[k - 1]) / (T[k] - T[k - 1]);
  }
};

// out_dir empty: nothing written (a case's pressure sensors then record nowhere).
inline FrontHistory run_dam_break(const std::string& case_name = "dam_break",
                                  const std::vector<std::string>& sets = {}, const std::string& out_dir = "") {
  // with every section: a case may judge itself with [[reference]] tables (coupling's reader)
  const auto ls = load_flume_scene(std::string(SPHFLUME_SOURCE_DIR) + "/cases/" + case_name + ".toml", sets);
  const Scene& s = ls.scene;
  FrontHistory f;
  const FluidBlock& column = s.fluid.blocks.at(0);
  f.a = column.x_max - column.x_min;
  f.column_height = column.z_max - std::max(column.z_min, s.tank.bed_z(column.x_min));  // the fill stops at the bed
  f.gravity = s.fluid.gravity;
  f.rho0 = s.fluid.rho0;
  f.dx = s.numerics.dx;
  f.tank_length = s.tank.length;
  const double scale = std::sqrt(2.0 * s.fluid.gravity / f.a), dx = s.numerics.dx;
  RunOptions opt;
  opt.progress = false;
  opt.out_dir = out_dir;
  opt.on_step = [&](const Integrator& it) {
    const Particles& p = it.particles();
    double xmax = -1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid) xmax = std::max(xmax, p.x[i]);
    f.t.push_back(it.time());
    f.x.push_back(xmax + 0.5 * dx);
    f.T.push_back(it.time() * scale);
    f.Z.push_back((xmax + 0.5 * dx) / f.a);
  };
  f.run = run_scene(s, opt);
  return f;
}

// Reads the first two columns (one header line) of a reference-data CSV (SPHFLUME_DATA_DIR); empty when the file is absent.
inline std::vector<std::pair<double, double>> read_front_data(const std::string& relative) {
  std::vector<std::pair<double, double>> out;
  std::ifstream in(std::string(SPHFLUME_DATA_DIR) + "/" + relative);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    double T, Z;
    if (ls >> T >> Z) out.push_back({T, Z});
  }
  return out;
}

}  // namespace sphflume::testing
