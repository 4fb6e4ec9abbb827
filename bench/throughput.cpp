// Throughput benchmark: the paper's regular-wave tank (docs/cases.md section 1: 22.5 m, 1:20 slope from
// x = 1.82 m, d = 0.70 m, dx = 0.022, h = 0.0305, dynamic boundaries, predictor-corrector) run for a fixed
// number of steps at 1 and 2 threads. Prints particles, steps, wall seconds, particle-steps/s and pair
// interactions/s, and writes them as JSON. Each predictor-corrector step (two rate evaluations) counts once.
// With more than 250 steps it also prints each window of 250 steps (rate, re-sorts, largest fluid speed): a
// short run overstates the sustained rate on this machine (docs/validation/performance.md).
// Usage: throughput [steps] [out.json]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <omp.h>

#include "sphflume/solver/flume.hpp"
#include "sphflume/solver/integrator.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace {
const char* kScene = R"(name = "paper_regular_wave_tank"
[tank]
length = 22.5
height = 0.97
bed = [[0.0, 0.0], [1.82, 0.0], [22.5, 1.034]]
[fluid]
level = 0.70
[particles]
dx = 0.022
[sph]
kernel = "cubic_spline"
h = 0.0305
[eos]
c0_coefficient = 10.0
[viscosity]
alpha = 0.055
[boundary]
model = "dynamic"
arrangement = "staggered"
[time]
end = 100.0
)";

// Pairs within the support, counted once per evaluation (each particle's gather visits them from both ends).
double count_pairs(const sphflume::Integrator& it, double h) {
  const auto& p = it.particles();
  const auto& g = it.grid();
  double pairs = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    sphflume::NeighbourGrid::Range r[3];
    g.stencil(static_cast<int>(g.cell_of[i]) / g.ncz, static_cast<int>(g.cell_of[i]) % g.ncz, r);
    for (auto& rg : r)
      for (auto j = rg.begin; j < rg.end; ++j) {
        const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
        if (j != i && dx * dx + dz * dz < 4 * h * h) pairs += 1.0;
      }
  }
  return pairs;  // ordered pairs i->j, the pair-loop iterations of one evaluation
}
}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::stol(argv[1]) : 400;
  const std::string out = argc > 2 ? argv[2] : "throughput.json";
  // an optional third argument runs one thread count only (A/B comparisons of two builds, one after the other)
  std::vector<int> thread_counts{1, 2};
  if (argc > 3) thread_counts = {std::stoi(argv[3])};
  const auto ls = sphflume::load_scene_text(kScene, "throughput");
  const sphflume::Scene& s = ls.scene;
  nlohmann::ordered_json j;
  j["scene"] = s.name;
  j["runs"] = nlohmann::json::array();
  for (int threads : thread_counts) {
    omp_set_num_threads(threads);
    sphflume::Integrator it(s, sphflume::build_flume(s));
    for (int k = 0; k < 20; ++k) it.step();  // warm-up: sorted, caches hot
    const double pairs = count_pairs(it, s.numerics.h);
    const double n = static_cast<double>(it.particles().size());
    // Windows of `window` steps: whether the rate holds over a long run, and whether the resting water has
    // started to move (re-sorts, largest fluid speed) while it does.
    const long window = 250;
    nlohmann::json windows = nlohmann::json::array();
    const auto t0 = std::chrono::steady_clock::now();
    auto tw = t0;
    long resorts = 0;
    for (long k = 0; k < steps; ++k) {
      resorts += it.step().resorted;
      if ((k + 1) % window == 0 || k + 1 == steps) {
        const auto now = std::chrono::steady_clock::now();
        const long done = (k % window) + 1;
        const double rate = n * static_cast<double>(done) / std::chrono::duration<double>(now - tw).count();
        double vmax = 0.0;
        for (std::size_t i = 0; i < it.particles().size(); ++i)
          if (it.particles().kind[i] == sphflume::Kind::fluid)
            vmax = std::max(vmax, std::hypot(it.particles().u[i], it.particles().w[i]));
        const double wpairs = count_pairs(it, s.numerics.h);
        windows.push_back({{"steps", done}, {"particle_steps_per_second", rate}, {"resorts", resorts},
                           {"max_fluid_speed", vmax}, {"pairs", wpairs}});
        if (steps > window)
          std::printf("  threads %d, steps %ld-%ld: %.4g particle-steps/s, %ld re-sorts, max fluid speed %.3g m/s, "
                      "%.0f pairs\n", threads, k + 1 - done, k + 1, rate, resorts, vmax, wpairs);
        tw = std::chrono::steady_clock::now();  // the diagnostics above are not timed
        resorts = 0;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double ps = n * static_cast<double>(steps) / wall;
    const double pair_rate = 2.0 * pairs * static_cast<double>(steps) / wall;
    const double bytes = static_cast<double>(it.bytes()) / n;
    std::printf("threads %d: particles %.0f, steps %ld, wall %.3f s, particle_steps_per_second %.4g, "
                "pair_interactions_per_second %.4g, bytes_per_particle %.0f (all solver arrays)\n",
                threads, n, steps, wall, ps, pair_rate, bytes);
    j["runs"].push_back({{"threads", threads}, {"particles", n}, {"steps", steps}, {"wall_seconds", wall},
                         {"particle_steps_per_second", ps}, {"pair_interactions_per_second", pair_rate},
                         {"bytes_per_particle", bytes}, {"windows", windows}});
  }
  j["particle_steps_per_second"] = j["runs"].back()["particle_steps_per_second"];
  if (j["runs"].size() == 2)
    j["speedup_2_over_1"] = j["runs"][1]["particle_steps_per_second"].get<double>() /
                            j["runs"][0]["particle_steps_per_second"].get<double>();
  std::ofstream(out) << j.dump(2) << "\n";
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
