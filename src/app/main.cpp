// sphflume: the command-line program. `check` validates and prints a scene; `run` runs it; `paddle` computes
// the scene's paddle motion without SPH; `spectrum` analyses a record; `transfer` measures the paddle's
// transfer function in SPH; `keys` prints the scene key table.
// Exit codes: 0 ok, 1 unexpected failure, 2 bad input (scene, option, record file), 3 a run that went
// unstable or a paddle that left its limits, 130 stopped by the user.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/csv_table.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/coupling/paddle_run.hpp"
#include "app/record_analysis.hpp"
#include "app/transfer_study.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/io/scene_fingerprint.hpp"
#include "sphflume/io/scene_key_text.hpp"
#include "sphflume/io/scene_report.hpp"
#include "sphflume/run/run_scene.hpp"
#include "sphflume/coupling/wavegen_paddle.hpp"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

sphflume::LoadedScene load_or_exit(const std::string& path, const std::vector<std::string>& sets) {
  sphflume::LoadedScene ls = sphflume::load_flume_scene(path, sets);
  for (const auto& w : ls.warnings) std::cerr << "warning: " << w << "\n";
  return ls;
}

// `sphflume keys [PREFIX] [--markdown]`: the scene key table, every key or those at and under PREFIX.
int keys_command(const std::string& prefix, bool markdown) {
  const auto table = sphflume::scene_key_table(sphflume::flume_sections());
  const auto keys = sphflume::keys_under(table, prefix);
  if (keys.empty()) {
    std::string top;
    for (const auto& k : table)
      if (k.path.find_first_of(".[") == std::string_view::npos) top += (top.empty() ? "" : ", ") + std::string(k.path);
    throw sphflume::SceneError("sphflume keys: no scene key is '" + prefix + "' or under it; the top-level keys: " + top);
  }
  std::cout << (markdown ? sphflume::key_markdown(keys) : sphflume::key_listing(keys));
  return 0;
}

const char* method_name(sphflume::wavegen::OdeMethod m) {
  return m == sphflume::wavegen::OdeMethod::bdf ? "BDF" : "Adams";
}

int paddle_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir) {
  const auto ls = load_or_exit(scene_path, sets);
  const sphflume::Scene& s = ls.scene;
  if (!s.paddle)
    throw sphflume::SceneError(s.file + ": no [paddle] table: `sphflume paddle` needs one (see docs/scene_paddle.md)");
  if (out_dir.empty()) out_dir = "out/" + s.name;
  try {
    const auto r = sphflume::app::run_paddle(s, out_dir);
    const auto& st = r.stats;
    std::printf("%s: paddle motion, %zu samples every %g s over [0, %g] s\n"
                "max |X| %.6g m at t = %g s, max |U| %.6g m/s at t = %g s, max |A| %.6g m/s^2 at t = %g s\n"
                "CVODE %s: %ld steps, %ld rhs evaluations, %ld error test failures, %ld nonlinear iterations, "
                "%ld nonlinear convergence failures\noutputs in %s (paddle.csv, target.csv)\n",
                s.name.c_str(), r.samples, r.dt, s.time.end, r.max_X, r.t_max_X, r.max_U, r.t_max_U, r.max_A,
                r.t_max_A, method_name(st.method), st.steps, st.rhs_evals, st.error_test_failures,
                st.nonlinear_iterations, st.nonlinear_failures, std::filesystem::absolute(out_dir).string().c_str());
    if (s.paddle->spec.awas.enabled)
      std::cerr << "warning: paddle.awas.enabled: without SPH there is no measured elevation; the motion above has "
                   "no absorption correction\n";
    return 0;
  } catch (const sphflume::wavegen::PaddleLimitError& e) {
    std::cerr << "error: " << s.file << ": " << e.what() << "\n(the motion up to there is in "
              << std::filesystem::absolute(out_dir).string() << ")\n";
    return 3;
  }
}

int spectrum_command(const std::string& file, const std::string& column, std::string out_dir, double segment,
                     double start) {
  const auto table = sphflume::app::read_csv(file);
  const std::size_t c = table.column(column);
  const double dt = sphflume::app::uniform_step(table, 1e-3);
  const auto& t = table.values.front();
  std::vector<double> x;
  for (std::size_t i = 0; i < table.rows(); ++i)
    if (t[i] >= t.front() + start - 1e-9 * dt) x.push_back(table.values[c][i]);
  sphflume::app::RecordAnalysis a;
  try {
    a = sphflume::app::analyse_record(x, dt, segment);
  } catch (const std::invalid_argument& e) {
    throw sphflume::app::CsvError(file + ", column '" + column + "'" +
                                  (start > 0.0 ? " from --start " + std::to_string(start) + " s" : "") + ": " + e.what());
  }
  if (out_dir.empty()) out_dir = std::filesystem::path(file).parent_path().string();
  if (out_dir.empty()) out_dir = ".";
  std::filesystem::create_directories(out_dir);
  const auto out = std::filesystem::path(out_dir) / "spectrum.csv";
  sphflume::app::write_spectrum_csv(a.spectrum, out.string());
  std::cout << sphflume::app::analysis_json(a, file, column, start) << "\n";
  std::cerr << "spectrum in " << std::filesystem::absolute(out).string() << "\n";
  return 0;
}

std::unique_ptr<sphflume::BoundaryMotion> make_wavegen_paddle(const sphflume::Scene& sc) {
  return std::make_unique<sphflume::app::WavegenPaddle>(*sc.paddle);
}

// The options `run` and `transfer` share: how each SPH run goes.
struct RunFlags {
  int threads = 0;
  bool resume = false;
  double checkpoint_every = sphflume::RunOptions{}.checkpoint_every;  // wall seconds
};

sphflume::RunOptions run_options(const std::string& out_dir, const RunFlags& f) {
  sphflume::RunOptions ro;
  ro.out_dir = out_dir;
  ro.threads = f.threads;
  ro.stop = &g_stop;
  ro.make_paddle = make_wavegen_paddle;
  ro.resume = f.resume;
  ro.checkpoint_every = f.checkpoint_every;
  return ro;
}

// A period of a resumed study: finished when its run.json is this scene's and final (ok, or an instability,
// which a rerun would only repeat), else its checkpoint if it has one (run_scene checks it), else none.
enum class PeriodOnDisk { none, checkpoint, finished };
PeriodOnDisk period_on_disk(const std::string& dir, const sphflume::Scene& scene) {
  sphflume::app::TransferPoint p;
  try {
    sphflume::app::read_run_cost(dir + "/run.json", p);
    if (p.status != sphflume::RunStatus::stopped_by_user &&
        p.fingerprint == sphflume::scene_fingerprint(scene))
      return PeriodOnDisk::finished;
  } catch (const std::runtime_error&) {
    // no run.json (a period stopped by a kill, or never run)
  }
  return std::filesystem::exists(dir + "/checkpoint.h5") ? PeriodOnDisk::checkpoint : PeriodOnDisk::none;
}

// --threads, --resume and --checkpoint-every, the same for `run` and `transfer`.
void add_run_flags(CLI::App* cmd, RunFlags& f) {
  cmd->add_option("--threads", f.threads, "OpenMP threads (default: all)")->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", f.resume, cmd->get_name() == "run"
                    ? "go on from --out's checkpoint.h5 (same scene and --set options)"
                    : "periods with a checkpoint go on from it, finished ones are analysed again, the others run");
  cmd->add_option("--checkpoint-every", f.checkpoint_every,
                  "wall-clock seconds between checkpoints (default 600; 0: only when stopped)")
      ->check(CLI::NonNegativeNumber);
}

// "FROM:TO:N" -> periods at the scene's depth.
std::vector<double> parse_kd_range(const sphflume::Scene& s, const std::string& spec) {
  double a = 0, b = 0;
  int n = 0;
  char tail = 0;
  if (std::sscanf(spec.c_str(), "%lf:%lf:%d%c", &a, &b, &n, &tail) != 3 || !(a > 0) || !(b >= a) || n < 1)
    throw sphflume::SceneError("option --kd = '" + spec + "': allowed FROM:TO:N with 0 < FROM <= TO and N >= 1");
  return sphflume::app::periods_for_kd(s, a, b, n);
}

// The plot needs Debian's python3 with matplotlib; the CSV is written whatever happens to the plot.
void plot_transfer(const std::filesystem::path& csv) {
  const char* py = std::getenv("SPHFLUME_PYTHON");
  const std::string python = py ? py : (std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3");
  const std::string cmd = python + " '" SPHFLUME_TOOLS_DIR "/transfer_plot.py' '" + csv.string() + "' '" +
                          (csv.parent_path() / "transfer.png").string() + "'";
  if (std::system(cmd.c_str()) != 0)
    std::cerr << "warning: the plot failed (" << cmd << "); transfer.csv is complete\n";
}

int transfer_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir,
                     sphflume::app::TransferOptions opt, const std::string& kd_range, const RunFlags& flags,
                     bool reanalyse) {
  // The scene's warnings, less its particles-per-height one: the study may replace the height and the
  // spacing (--steepness, --max-steepness, --per-height), so each planned period is checked below instead.
  const auto ls = sphflume::load_flume_scene(scene_path, sets);
  for (const auto& w : ls.warnings)
    if (w.find(sphflume::few_particles_per_height_text) == std::string::npos) std::cerr << "warning: " << w << "\n";
  if (!kd_range.empty()) {
    const auto more = parse_kd_range(ls.scene, kd_range);
    opt.periods.insert(opt.periods.end(), more.begin(), more.end());
  }
  if (opt.periods.empty()) throw sphflume::SceneError("sphflume transfer: give --periods LIST or --kd FROM:TO:N");
  if (out_dir.empty()) out_dir = "out/" + ls.scene.name + "_transfer";
  std::filesystem::create_directories(out_dir);
  std::vector<sphflume::app::TransferCase> cases;
  for (double T : opt.periods)
    for (int order = 1; order <= (opt.second_harmonic ? 2 : 1); ++order)
      cases.push_back(sphflume::app::plan_transfer_case(ls.scene, T, order, opt));
  for (const auto& c : cases)
    if (const std::string w = sphflume::app::few_particles_per_height_warning(c); !w.empty() && c.order == 1)
      std::cerr << "warning: " << w << "\n";
  std::signal(SIGINT, on_sigint);
  std::vector<sphflume::app::TransferPoint> points;
  const auto csv = std::filesystem::path(out_dir) / "transfer.csv";
  bool unstable = false;
  for (const auto& c : cases) {
    std::fprintf(stderr, "transfer: T = %g s, kd = %.3f, H = %.4g m, S = %.4g m, dx = %.4g m, order %d, gauges "
                 "%.3g..%.3g m, tank %.3g m, window [%.3g, %.3g] s\n", c.period, c.kd, c.height, c.stroke,
                 c.scene.numerics.dx, c.order,
                 c.gauge_x.front(), c.gauge_x.back(), c.scene.tank.length, c.t0, c.t1);
    sphflume::RunOptions ro = run_options((std::filesystem::path(out_dir) / c.scene.name).string(), flags);
    // --resume: a period with a checkpoint goes on from it, a finished one is analysed again, the others run.
    const PeriodOnDisk on_disk = flags.resume ? period_on_disk(ro.out_dir, c.scene) : PeriodOnDisk::none;
    ro.resume = on_disk == PeriodOnDisk::checkpoint;
    if (flags.resume)
      std::fprintf(stderr, "transfer: %s\n", on_disk == PeriodOnDisk::checkpoint ? "going on from its checkpoint"
                                             : on_disk == PeriodOnDisk::finished ? "finished before: analysed again"
                                                                                 : "no checkpoint: run from the start");
    sphflume::app::TransferPoint cost;
    if (reanalyse || on_disk == PeriodOnDisk::finished) {
      sphflume::app::read_run_cost(ro.out_dir + "/run.json", cost);
    } else {
      const auto r = sphflume::run_scene(c.scene, ro);
      if (r.status == sphflume::RunStatus::stopped_by_user) {
        std::cerr << "stopped: T = " << c.period << " s (the periods done so far are in " << csv.string()
                  << "; --resume goes on from " << ro.out_dir << "/checkpoint.h5)\n";
        return 130;
      }
      cost.wall_seconds = r.wall_seconds;
      cost.particle_steps_per_second = r.particle_steps_per_second;
      cost.status = r.status;
      cost.stability = r.stability();
    }
    // An unstable period is analysed over what its record holds of the window (at least 3 periods, else
    // no height), marked in transfer.csv's stability column, and the study goes on with the next period.
    sphflume::app::TransferPoint p;
    p.h_sph = p.ratio = p.h_at_paddle = p.decay_per_m = p.reflection = std::nan("");
    if (cost.status != sphflume::RunStatus::ok) {
      unstable = true;
      std::cerr << "error: T = " << c.period << " s: " << cost.stability << " (outputs in " << ro.out_dir
                << "); going on with the other periods\n";
    }
    try {
      p = sphflume::app::analyse_transfer_run(c, sphflume::app::read_csv(ro.out_dir + "/gauges.csv"));
    } catch (const sphflume::app::CsvError& e) {
      if (cost.status == sphflume::RunStatus::ok) throw;
      std::cerr << "error: T = " << c.period << " s: no height: " << e.what() << "\n";
    }
    p.wall_seconds = cost.wall_seconds;
    p.particle_steps_per_second = cost.particle_steps_per_second;
    p.status = cost.status;
    p.stability = cost.stability;
    if (!p.row_heights.empty()) sphflume::app::write_row_csv(c, p, ro.out_dir + "/row.csv");
    points.push_back(p);
    sphflume::app::write_transfer_csv(cases, points, csv.string());  // each finished period is kept
    std::printf("T = %g s kd = %.3f order %d: H_sph = %.4g m, H_theory = %.4g m, ratio %.3f (at the paddle %.3f), "
                "decay %.4f 1/m, reflection %.3f, second harmonic bound %.3g m free %.3g m (Stokes %.3g m), %.0f s wall, %.3g "
                "particle-steps/s\n", c.period, c.kd, c.order, p.h_sph, c.height, p.ratio,
                p.h_at_paddle / c.height, p.decay_per_m, p.reflection, p.bound_sph, p.free_sph, p.bound_theory, p.wall_seconds,
                p.particle_steps_per_second);
    std::fflush(stdout);
  }
  if (opt.second_harmonic)
    for (std::size_t i = 0; i + 1 < points.size(); i += 2)
      if (points[i].free_sph > 0)
        std::printf("T = %g s: free second harmonic %.3g m (order 1) -> %.3g m (order 2): %.0f%% smaller\n",
                    cases[i].period, points[i].free_sph, points[i + 1].free_sph,
                    100.0 * (1.0 - points[i + 1].free_sph / points[i].free_sph));
  plot_transfer(csv);
  std::printf("outputs in %s (transfer.csv, transfer.png, one run directory per period)\n",
              std::filesystem::absolute(out_dir).string().c_str());
  return unstable ? 3 : 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphflume: a 2D SPH numerical wave flume"};
  app.require_subcommand(1);

  std::string scene_path, out_dir, record_path, column;
  std::vector<std::string> sets;
  RunFlags flags;
  double segment = 0.0, start = 0.0;

  auto* check = app.add_subcommand("check", "validate a scene and print what it resolves to");
  check->add_option("scene", scene_path, "scene file (.toml)")->required();
  check->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");

  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", scene_path, "scene file (.toml)")->required();
  run->add_option("--out", out_dir, "output directory (default out/<scene name>)");
  run->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  add_run_flags(run, flags);

  auto* paddle = app.add_subcommand("paddle", "compute the scene's paddle motion without SPH: paddle.csv, target.csv");
  paddle->add_option("scene", scene_path, "scene file (.toml) with a [paddle] table")->required();
  paddle->add_option("--out", out_dir, "output directory (default out/<scene name>)");
  paddle->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");

  auto* spectrum = app.add_subcommand("spectrum", "wave parameters (JSON on stdout) and spectrum.csv of a record");
  spectrum->add_option("file", record_path, "CSV with a header; first column time [s], uniformly sampled")->required();
  spectrum->add_option("--column", column, "the column to analyse, by its header name")->required();
  spectrum->add_option("--out", out_dir, "directory for spectrum.csv (default: the record's directory)");
  spectrum->add_option("--segment", segment, "Welch segment length [s], 50 % overlap (default: the whole record)")
      ->check(CLI::PositiveNumber);
  spectrum->add_option("--start", start, "skip the record before first time + START [s] (e.g. the ramp)")
      ->check(CLI::NonNegativeNumber);

  sphflume::app::TransferOptions topt;
  std::string kd_range;
  bool reanalyse = false;
  auto* transfer = app.add_subcommand("transfer", "paddle transfer function in SPH: transfer.csv, transfer.png");
  transfer->add_option("scene", scene_path, "scene file (.toml): flat bed, [paddle], the numerics to test")->required();
  transfer->add_option("--periods", topt.periods, "wave periods [s], comma separated")->delimiter(',');
  transfer->add_option("--kd", kd_range, "FROM:TO:N: N periods evenly spaced in kd at the paddle's depth");
  transfer->add_option("--steepness", topt.steepness, "target H/L (default: the scene's paddle.wave.height)")
      ->check(CLI::Range(1e-6, 0.14));
  transfer->add_option("--max-steepness", topt.max_steepness, "cap on H/L: small steepness for the short waves")
      ->check(CLI::PositiveNumber);
  transfer->add_option("--per-height", topt.per_height, "particles per wave height: dx = H / N per period, h/dx kept")
      ->check(CLI::PositiveNumber);
  transfer->add_option("--periods-analysed", topt.analysis_periods, "analysis window in periods (default 6)")
      ->check(CLI::Range(2.0, 1000.0));
  transfer->add_option("--row-length", topt.row_wavelengths,
                       "length of the gauge row in wavelengths, a gauge every L/16 (default 1.5: pins the decay down)")
      ->check(CLI::Range(0.5, 8.0));
  transfer->add_flag("--second-harmonic", topt.second_harmonic,
                     "also run second-order generation and split bound and free second harmonics along a longer row");
  transfer->add_option("--out", out_dir, "output directory (default out/<scene name>_transfer)");
  transfer->add_flag("--reanalyse", reanalyse,
                     "analyse the runs already in --out (their gauges.csv and run.json) without running SPH");
  transfer->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  add_run_flags(transfer, flags);

  std::string key_prefix;
  bool markdown = false;
  auto* keys = app.add_subcommand("keys", "print the scene key table: path, type, default, unit, range, meaning");
  keys->add_option("prefix", key_prefix, "only the keys at and under this dotted path (e.g. paddle.wave, gauge)");
  keys->add_flag("--markdown", markdown, "as a markdown table (the key tables of docs/scene*.md)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*check) {
      const auto ls = load_or_exit(scene_path, sets);
      std::cout << sphflume::scene_report(ls.scene, sphflume::build_flume(ls.scene), sphflume::flume_sections());
      return 0;
    }
    if (*keys) return keys_command(key_prefix, markdown);
    if (*paddle) return paddle_command(scene_path, sets, out_dir);
    if (*spectrum) return spectrum_command(record_path, column, out_dir, segment, start);
    if (*transfer) return transfer_command(scene_path, sets, out_dir, topt, kd_range, flags, reanalyse);
    if (*run) {
      const auto ls = load_or_exit(scene_path, sets);
      if (out_dir.empty()) out_dir = "out/" + ls.scene.name;
      std::signal(SIGINT, on_sigint);
      const sphflume::RunOptions opt = run_options(out_dir, flags);
      const auto r = sphflume::run_scene(ls.scene, opt);
      std::printf("%s: %ld steps, %.4f s simulated, %.2f s wall, %.3g particle-steps/s, %zu fluid + %zu boundary "
                  "particles, %d threads%s\nstability: %s\noutputs in %s (run.json, particles.h5, particles.xdmf%s)\n",
                  ls.scene.name.c_str(), r.steps, r.simulated_time, r.wall_seconds, r.particle_steps_per_second,
                  r.fluid, r.boundary, r.threads,
                  r.segments > 1 ? (", " + std::to_string(r.segments) + " segments (resumed)").c_str() : "",
                  r.stability().c_str(),
                  std::filesystem::absolute(out_dir).string().c_str(),
                  !ls.scene.gauges.empty()             ? ", gauges.csv, stats.csv"
                  : !ls.scene.pressure_sensors.empty() ? ", gauges.csv"
                                                       : "");
      if (!r.removed.empty())
        std::printf("removed: %zu fluid particles (stability.leaked = \"remove\"), the first id %d %s at t = %.4f s\n",
                    r.removed.size(), r.removed.front().id, r.removed.front().where.c_str(), r.removed.front().t);
      for (const auto& g : r.gauges)
        std::printf("gauge %-10s x = %7.3f m: H = %.4f m, T = %.3f s, mean %+.4f m, std %.4f m, skewness %+.3f (%d waves)\n",
                    g.name.c_str(), g.x, g.wave_height, g.wave_period, g.mean, g.std, g.skewness, g.waves);
      if (r.status == sphflume::RunStatus::stopped_by_user)
        std::printf("checkpoint: %s/checkpoint.h5 (`sphflume run %s --out %s --resume`, with the same --set options, goes on from it)\n",
                    out_dir.c_str(), scene_path.c_str(), out_dir.c_str());
      return sphflume::exit_code(r.status);
    }
  } catch (const sphflume::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const sphflume::app::CsvError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
