// `sphflume transfer`: the paddle's transfer function in SPH, one run per period (app/transfer_study.hpp
// plans and analyses them), transfer.csv after each and transfer.png at the end.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <wavegen/validate.hpp>

#include "app/commands.hpp"
#include "app/python_tool.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/io/scene_fingerprint.hpp"
#include "sphflume/io/scene_keys.hpp"

namespace sphflume::app {
namespace {

// "FROM:TO:N" -> periods at the scene's depth.
std::vector<double> parse_kd_range(const Scene& s, const std::string& spec) {
  double a = 0, b = 0;
  int n = 0;
  char tail = 0;
  if (std::sscanf(spec.c_str(), "%lf:%lf:%d%c", &a, &b, &n, &tail) != 3 || !(a > 0) || !(b >= a) || n < 1)
    throw SceneError("option --kd = '" + spec + "': allowed FROM:TO:N with 0 < FROM <= TO and N >= 1");
  return periods_for_kd(s, a, b, n);
}

// The periods of the study, each a scene of its own. The scene's warnings, less its particles-per-height one:
// the study may replace the height and the spacing (--steepness, --max-steepness, --per-height), so each
// planned period is checked instead.
std::vector<TransferCase> plan_cases(const Scene& scene, const std::vector<std::string>& warnings, TransferRequest& rq) {
  for (const auto& w : warnings)
    if (w.find(few_particles_per_height_text) == std::string::npos) std::cerr << "warning: " << w << "\n";
  TransferOptions& opt = rq.options;
  if (!rq.kd_range.empty()) {
    const auto more = parse_kd_range(scene, rq.kd_range);
    opt.periods.insert(opt.periods.end(), more.begin(), more.end());
  }
  if (opt.periods.empty()) throw SceneError("sphflume transfer: give --periods LIST or --kd FROM:TO:N");
  std::vector<TransferCase> cases;
  for (double T : opt.periods) {
    if (!(T > 0.0)) throw SceneError("sphflume transfer: option --periods: " + fmt_num(T) + " s: allowed periods > 0");
    for (int order = 1; order <= (opt.second_harmonic ? 2 : 1); ++order)
      cases.push_back(plan_transfer_case(scene, T, order, opt));
  }
  // Each planned wave against the paddle before any run starts: a period the paddle cannot make (too short, a
  // stroke past its limit) is refused now, not after the periods before it have run.
  for (const auto& c : cases) {
    std::string errors;
    for (const auto& i : wavegen::validate(c.scene.paddle->wave, c.scene.paddle->spec, c.scene.time.end))
      if (i.is_error) errors += "; " + i.key + " = " + fmt_num(i.value) + ": allowed " + i.allowed;
    if (!errors.empty())
      throw SceneError("sphflume transfer: T = " + fmt_num(c.period) + " s (--periods or --kd): " + errors.substr(2));
  }
  for (const auto& c : cases)
    if (const std::string w = few_particles_per_height_warning(c); !w.empty() && c.order == 1)
      std::cerr << "warning: " << w << "\n";
  return cases;
}

// A period of a resumed study: finished when its run.json is this scene's and final (ok, or an instability,
// which a rerun would only repeat), else its checkpoint if it has one (run_scene checks it), else none.
enum class PeriodOnDisk { none, checkpoint, finished };
PeriodOnDisk period_on_disk(const std::string& dir, const Scene& scene) {
  TransferPoint p;
  try {
    read_run_cost(dir + "/run.json", p);
    if (p.status != RunStatus::stopped_by_user && p.fingerprint == scene_fingerprint(scene)) return PeriodOnDisk::finished;
  } catch (const std::runtime_error&) {
    // no run.json (a period stopped by a kill, or never run)
  }
  return std::filesystem::exists(dir + "/checkpoint.h5") ? PeriodOnDisk::checkpoint : PeriodOnDisk::none;
}

// The cost and status of a period: run now (going on from its checkpoint with --resume), or read from the
// run.json of a finished one. None when the user stopped it.
std::optional<TransferPoint> run_period(const TransferCase& c, RunOptions ro, const RunFlags& flags, bool reanalyse) {
  // --resume: a period with a checkpoint goes on from it, a finished one is analysed again, the others run.
  const PeriodOnDisk on_disk = flags.resume ? period_on_disk(ro.out_dir, c.scene) : PeriodOnDisk::none;
  ro.resume = on_disk == PeriodOnDisk::checkpoint;
  if (flags.resume)
    std::fprintf(stderr, "transfer: %s\n", on_disk == PeriodOnDisk::checkpoint ? "going on from its checkpoint"
                                           : on_disk == PeriodOnDisk::finished ? "finished before: analysed again"
                                                                               : "no checkpoint: run from the start");
  TransferPoint cost;
  if (reanalyse || on_disk == PeriodOnDisk::finished) {
    read_run_cost(ro.out_dir + "/run.json", cost);
    return cost;
  }
  const RunResult r = run_scene(c.scene, ro);
  if (r.status == RunStatus::stopped_by_user) return std::nullopt;
  cost.wall_seconds = r.wall_seconds;
  cost.particle_steps_per_second = r.particle_steps_per_second;
  cost.status = r.status;
  cost.stability = r.stability();
  return cost;
}

// An unstable period is analysed over what its record holds of the window (at least 3 periods, else no
// height), marked in transfer.csv's stability column, and the study goes on with the next period.
TransferPoint analyse_period(const TransferCase& c, const TransferPoint& cost, const std::string& dir) {
  TransferPoint p;
  p.h_sph = p.ratio = p.h_at_paddle = p.decay_per_m = p.reflection = std::nan("");
  if (cost.status != RunStatus::ok)
    std::cerr << "error: T = " << c.period << " s: " << cost.stability << " (outputs in " << dir
              << "); going on with the other periods\n";
  try {
    p = analyse_transfer_run(c, read_csv(dir + "/gauges.csv"));
  } catch (const CsvError& e) {
    if (cost.status == RunStatus::ok) throw;
    std::cerr << "error: T = " << c.period << " s: no height: " << e.what() << "\n";
  }
  p.wall_seconds = cost.wall_seconds;
  p.particle_steps_per_second = cost.particle_steps_per_second;
  p.status = cost.status;
  p.stability = cost.stability;
  if (!p.row_heights.empty()) write_row_csv(c, p, dir + "/row.csv");
  return p;
}

void print_period(const TransferCase& c, const TransferPoint& p) {
  std::printf("T = %g s kd = %.3f order %d: H_sph = %.4g m, H_theory = %.4g m, ratio %.3f (at the paddle %.3f), "
              "decay %.4f 1/m, reflection %.3f, second harmonic bound %.3g m free %.3g m (Stokes %.3g m), %.0f s wall, %.3g "
              "particle-steps/s\n", c.period, c.kd, c.order, p.h_sph, c.height, p.ratio, p.h_at_paddle / c.height,
              p.decay_per_m, p.reflection, p.bound_sph, p.free_sph, p.bound_theory, p.wall_seconds,
              p.particle_steps_per_second);
  std::fflush(stdout);
}

void print_second_harmonic_gain(const std::vector<TransferCase>& cases, const std::vector<TransferPoint>& points) {
  for (std::size_t i = 0; i + 1 < points.size(); i += 2)
    if (points[i].free_sph > 0)
      std::printf("T = %g s: free second harmonic %.3g m (order 1) -> %.3g m (order 2): %.0f%% smaller\n",
                  cases[i].period, points[i].free_sph, points[i + 1].free_sph,
                  100.0 * (1.0 - points[i + 1].free_sph / points[i].free_sph));
}

}  // namespace

int transfer_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir,
                     TransferRequest request, const RunFlags& flags) {
  const auto ls = load_flume_scene(scene_path, sets);
  const std::vector<TransferCase> cases = plan_cases(ls.scene, ls.warnings, request);
  if (out_dir.empty()) out_dir = "out/" + ls.scene.name + "_transfer";
  std::filesystem::create_directories(out_dir);
  stop_on_sigint();
  std::vector<TransferPoint> points;
  const auto csv = std::filesystem::path(out_dir) / "transfer.csv";
  bool unstable = false;
  for (const auto& c : cases) {
    std::fprintf(stderr, "transfer: T = %g s, kd = %.3f, H = %.4g m, S = %.4g m, dx = %.4g m, order %d, gauges "
                 "%.3g..%.3g m, tank %.3g m, window [%.3g, %.3g] s\n", c.period, c.kd, c.height, c.stroke,
                 c.scene.numerics.dx, c.order, c.gauge_x.front(), c.gauge_x.back(), c.scene.tank.length, c.t0, c.t1);
    const std::string dir = (std::filesystem::path(out_dir) / c.scene.name).string();
    const auto cost = run_period(c, run_options(dir, flags), flags, request.reanalyse);
    if (!cost) {
      std::cerr << "stopped: T = " << c.period << " s (the periods done so far are in " << csv.string()
                << "; --resume goes on from " << dir << "/checkpoint.h5)\n";
      return 130;
    }
    unstable |= cost->status != RunStatus::ok;
    points.push_back(analyse_period(c, *cost, dir));
    write_transfer_csv(cases, points, csv.string());  // each finished period is kept
    print_period(c, points.back());
  }
  if (request.options.second_harmonic) print_second_harmonic_gain(cases, points);
  run_python_tool("transfer_plot.py", {csv.string(), (csv.parent_path() / "transfer.png").string()},
                  "transfer.csv is complete");
  std::printf("outputs in %s (transfer.csv, transfer.png, one run directory per period)\n",
              std::filesystem::absolute(out_dir).string().c_str());
  return unstable ? 3 : 0;
}

}  // namespace sphflume::app
