// sphflume: the command-line program. `check` validates and prints a scene; `run` runs it.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "sphflume/flume.hpp"
#include "sphflume/scene_loader.hpp"
#include "sphflume/scene_report.hpp"
#include "sphflume/simulation.hpp"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

sphflume::LoadedScene load_or_exit(const std::string& path, const std::vector<std::string>& sets) {
  sphflume::LoadedScene ls = sphflume::load_scene_file(path, sets);
  for (const auto& w : ls.warnings) std::cerr << "warning: " << w << "\n";
  return ls;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphflume: a 2D SPH numerical wave flume"};
  app.require_subcommand(1);

  std::string scene_path, out_dir;
  std::vector<std::string> sets;
  int threads = 0;

  auto* check = app.add_subcommand("check", "validate a scene and print what it resolves to");
  check->add_option("scene", scene_path, "scene file (.toml)")->required();
  check->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");

  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", scene_path, "scene file (.toml)")->required();
  run->add_option("--out", out_dir, "output directory (default out/<scene name>)");
  run->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all)")->check(CLI::PositiveNumber);

  CLI11_PARSE(app, argc, argv);
  try {
    if (*check) {
      const auto ls = load_or_exit(scene_path, sets);
      std::cout << sphflume::scene_report(ls.scene, sphflume::build_flume(ls.scene));
      return 0;
    }
    if (*run) {
      const auto ls = load_or_exit(scene_path, sets);
      if (out_dir.empty()) out_dir = "out/" + ls.scene.name;
      std::signal(SIGINT, on_sigint);
      sphflume::RunOptions opt;
      opt.out_dir = out_dir;
      opt.threads = threads;
      opt.stop = &g_stop;
      const auto r = sphflume::run_scene(ls.scene, opt);
      std::printf("%s: %ld steps, %.4f s simulated, %.2f s wall, %.3g particle-steps/s, %zu fluid + %zu boundary "
                  "particles, %d threads\nstability: %s\noutputs in %s (run.json, particles.h5, particles.xdmf)\n",
                  ls.scene.name.c_str(), r.steps, r.simulated_time, r.wall_seconds, r.particle_steps_per_second,
                  r.fluid, r.boundary, r.threads, r.stability.c_str(),
                  std::filesystem::absolute(out_dir).string().c_str());
      return r.stability == "ok" ? 0 : (r.stability == "stopped by user" ? 130 : 3);
    }
  } catch (const sphflume::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
