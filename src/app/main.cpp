// sphflume: the command-line program. `check` validates and prints a scene; `run` runs it; `paddle` computes
// the scene's paddle motion without SPH; `spectrum` analyses a record; `transfer` measures the paddle's
// transfer function in SPH; `invert` turns a gauge record into the paddle motion; `synthesise` makes
// a gauge record of a wave input; `keys` prints the scene key
// table; `errors` judges a finished run against the scene's references; `study` runs every combination of
// varied keys. The commands are app/commands.hpp.
// Exit codes: 0 ok, 1 unexpected failure, 2 bad input (scene, option, record file), 3 a run that went
// unstable or a paddle that left its limits, 130 stopped by the user.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/csv_table.hpp"
#include "sphflume/io/hdf5_messages.hpp"
#include "sphflume/parallel/process_group.hpp"

namespace {

using sphflume::app::RunFlags;

// What the command line says, for whichever command it names.
struct Options {
  std::string scene_path, out_dir, record_path, column, key_prefix;
  std::vector<std::string> sets;
  RunFlags flags;
  double segment = 0.0, start = 0.0;
  bool markdown = false, no_plot = false;
  sphflume::app::TransferRequest transfer;
  sphflume::app::InvertRequest invert;
  sphflume::app::LoopRequest loop;
  sphflume::app::StudyRequest study;
  sphflume::app::SynthesiseRequest synthesise;
};

void add_scene(CLI::App* cmd, Options& o, const char* what = "scene file (.toml)") {
  cmd->add_option("scene", o.scene_path, what)->required();
  cmd->add_option("--set", o.sets, "override a scene key: key.path=value (repeatable)");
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

void add_spectrum(CLI::App* spectrum, Options& o) {
  spectrum->add_option("file", o.record_path, "CSV with a header; first column time [s], uniformly sampled")->required();
  spectrum->add_option("--column", o.column, "the column to analyse, by its header name")->required();
  spectrum->add_option("--out", o.out_dir, "directory for spectrum.csv (default: the record's directory)");
  spectrum->add_option("--segment", o.segment, "Welch segment length [s], 50 % overlap (default: the whole record)")
      ->check(CLI::PositiveNumber);
  spectrum->add_option("--start", o.start, "skip the record before first time + START [s] (e.g. the ramp)")
      ->check(CLI::NonNegativeNumber);
}

void add_synthesise(CLI::App* cmd, sphflume::app::SynthesiseRequest& q) {
  cmd->add_option("scene", q.scene, "scene file (.toml) whose [paddle.wave] is regular, jonswap or pierson_moskowitz")
      ->required();
  cmd->add_option("--set", q.sets, "override a scene key: key.path=value (repeatable)");
  cmd->add_option("--x", q.x, "the gauge's distance from the paddle at rest [m]")->required()->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", q.duration, "record length [s]: the record repeats after it")->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dt", q.dt, "sampling interval [s] (default 0.02)")->check(CLI::PositiveNumber);
  cmd->add_option("--order", q.order, "1 linear, 2 with the bound second-order waves (default paddle.wave.order)")
      ->check(CLI::Range(1, 2));
  cmd->add_option("--column", q.column, "the elevation column's name (default eta)");
  cmd->add_option("--out", q.out_file, "the record file (CSV: t and the elevation)")->required();
}

void add_transfer(CLI::App* transfer, Options& o) {
  sphflume::app::TransferOptions& t = o.transfer.options;
  add_scene(transfer, o, "scene file (.toml): flat bed, [paddle], the numerics to test");
  transfer->add_option("--periods", t.periods, "wave periods [s], comma separated")->delimiter(',');
  transfer->add_option("--kd", o.transfer.kd_range, "FROM:TO:N: N periods evenly spaced in kd at the paddle's depth");
  transfer->add_option("--steepness", t.steepness, "target H/L (default: the scene's paddle.wave.height)")
      ->check(CLI::Range(1e-6, 0.14));
  transfer->add_option("--max-steepness", t.max_steepness, "cap on H/L: small steepness for the short waves")
      ->check(CLI::PositiveNumber);
  transfer->add_option("--per-height", t.per_height, "particles per wave height: dx = H / N per period, h/dx kept")
      ->check(CLI::PositiveNumber);
  transfer->add_option("--periods-analysed", t.analysis_periods, "analysis window in periods (default 6)")
      ->check(CLI::Range(2.0, 1000.0));
  transfer->add_option("--row-length", t.row_wavelengths,
                       "length of the gauge row in wavelengths, a gauge every L/16 (default 1.5: pins the decay down)")
      ->check(CLI::Range(0.5, 8.0));
  transfer->add_flag("--second-harmonic", t.second_harmonic,
                     "also run second-order generation and split bound and free second harmonics along a longer row");
  transfer->add_option("--out", o.out_dir, "output directory (default out/<scene name>_transfer)");
  transfer->add_flag("--reanalyse", o.transfer.reanalyse,
                     "analyse the runs already in --out (their gauges.csv and run.json) without running SPH");
  add_run_flags(transfer, o.flags);
}

void add_invert(CLI::App* cmd, sphflume::app::InvertRequest& q, sphflume::app::LoopRequest& loop) {
  cmd->add_option("record", q.record, "elevation record: CSV or whitespace table with a time column [s]; with "
                                      "--iterate, a scene with [paddle.wave] kind = \"record\"")->required();
  cmd->add_option("--depth", q.depth, "still-water depth at the paddle [m] (required without --iterate)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--distance", q.distance, "the gauge's distance in front of the paddle at rest [m] (required without --iterate)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--iterate", loop.iterations, "closed loop: run the scene, correct the paddle by the ratio of the "
                                                "record to the tank's gauge, N times")->check(CLI::Range(1, 50));
  cmd->add_option("--gain-limit", loop.gain_limit, "closed loop: largest correction factor per band (default 2)")
      ->check(CLI::Range(1.0, 10.0));
  cmd->add_option("--relaxation", loop.relaxation, "closed loop: the fraction of each correction applied, in the "
                                                    "log of the transfer (default 1: all of it)")
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--set", loop.sets, "closed loop: override a scene key: key.path=value (repeatable)");
  cmd->add_option("--threads", loop.flags.threads, "closed loop: OpenMP threads (default: all)")->check(CLI::PositiveNumber);
  cmd->add_option("--order", q.order, "1 linear, 2 second order: the record's bound part removed, Schaffer's paddle")
      ->check(CLI::Range(1, 2));
  cmd->add_option("--subharmonic-cut", q.subharmonic_cut, "order 2: the paddle's difference-frequency terms left "
                                                          "out below this [Hz] (default 0: all)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--column", q.column, "the elevation column, by name or 1-based number (default eta)");
  cmd->add_option("--time-column", q.time_column, "the time column, by name or 1-based number (default t)");
  cmd->add_option("--band", q.band, "f_lo,f_hi [Hz]: the band made in full (default 0.5 fp, 3 fp)")
      ->delimiter(',')->expected(2);
  cmd->add_option("--taper", q.taper, "cosine roll-off outside the band, relative (default 0.2)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--ramp", q.ramp, "taper of the record's ends [s] (default its peak period)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--period", q.period, "the record holds whole periods of a regular wave of period T [s]: its "
                                       "harmonics fitted and repeated")->check(CLI::PositiveNumber);
  cmd->add_option("--harmonics", q.harmonics, "with --period: harmonics fitted (default 8)")->check(CLI::Range(1, 50));
  cmd->add_option("--period-search", q.period_search, "with --period: seek the samples' own period within T (1 +- this) "
                                                    "and stretch their times to T (default 0.03; 0: times as given)")
      ->check(CLI::Range(0.0, 0.1));
  cmd->add_option("--duration", q.duration, "with --period: the repeated record's least length [s] (default 30 periods)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--scale", q.scale, "multiplies the record into metres (0.01 for cm)")->check(CLI::PositiveNumber);
  cmd->add_option("--gravity", q.gravity, "[m/s^2] (default 9.81)")->check(CLI::PositiveNumber);
  cmd->add_option("--stroke-limit", q.stroke_limit, "refuse a motion with a larger |X| [m]")->check(CLI::PositiveNumber);
  cmd->add_option("--velocity-limit", q.velocity_limit, "refuse a motion with a larger |U| [m/s]")->check(CLI::PositiveNumber);
  cmd->add_option("--out", q.out_dir, "output directory (default out/invert)");
}

// CLI11's range checks compare, and every comparison with NaN is false: a number option must be finite
// ("nan", "inf" are numbers to the parser). Applied to every option that takes numbers, of every command.
void require_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && *end == '\0' && !std::isfinite(v)) return "'" + text + "': allowed a finite number";
        return std::string();
      },
      "FINITE");
  for (CLI::Option* opt : app.get_options())
    if (opt->get_type_name().find("FLOAT") != std::string::npos) opt->check(finite);
  for (CLI::App* sub : app.get_subcommands({})) require_finite_numbers(*sub);
}

// Bad input is exit 2 with its message; anything else unexpected is 1.
template <class F>
int exit_of(F&& command) {
  try {
    return command();
  } catch (const sphflume::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const sphflume::app::CsvError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (fewer particles: a larger particles.dx or a shorter tank; or fewer "
                 "--jobs)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "error: an unexpected failure that names no cause\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const sphflume::ProcessGroup processes(argc, argv);  // MPI, when built with it (docs/parallel.md)
  sphflume::silence_hdf5_error_stack();
  CLI::App app{"sphflume: a 2D SPH numerical wave flume"};
  app.require_subcommand(1);
  Options o;
  auto* check = app.add_subcommand("check", "validate a scene and print what it resolves to");
  add_scene(check, o);
  auto* run = app.add_subcommand("run", "run a scene");
  add_scene(run, o);
  run->add_option("--out", o.out_dir, "output directory (default out/<scene name>)");
  run->add_flag("--no-plot", o.no_plot, "no gauges.png at the end (tools/gauge_plot.py) for a scene with gauges");
  add_run_flags(run, o.flags);
  auto* paddle = app.add_subcommand("paddle", "compute the scene's paddle motion without SPH: paddle.csv, target.csv");
  add_scene(paddle, o, "scene file (.toml) with a [paddle] table");
  paddle->add_option("--out", o.out_dir, "output directory (default out/<scene name>)");
  auto* spectrum = app.add_subcommand("spectrum", "wave parameters (JSON on stdout) and spectrum.csv of a record");
  add_spectrum(spectrum, o);
  auto* transfer = app.add_subcommand("transfer", "paddle transfer function in SPH: transfer.csv, transfer.png");
  add_transfer(transfer, o);
  auto* invert = app.add_subcommand("invert", "the piston motion that makes a recorded elevation at a gauge: paddle.csv, predicted.csv");
  add_invert(invert, o.invert, o.loop);
  auto* synthesise = app.add_subcommand("synthesise", "the elevation record a gauge would show of the scene's wave input (order 1 or 2): a CSV for kind = \"record\"");
  add_synthesise(synthesise, o.synthesise);
  auto* errors = app.add_subcommand("errors", "the scene's [[reference]] comparisons against a finished run: run.json \"errors\"");
  add_scene(errors, o, "the scene file (.toml) the run was made from, with its [[reference]] tables");
  errors->add_option("out", o.out_dir, "the run's output directory (its run.json and gauges.csv)")->required();
  auto* study = app.add_subcommand("study", "every combination of the varied keys, one run each: study.csv, study.json, plots");
  study->add_option("scene", o.study.scene, "scene file (.toml), with the [[reference]] tables its errors come from")->required();
  study->add_option("--vary", o.study.vary, "key.path=v1,v2,...: a key as --set takes it and its values (repeatable)")->required();
  study->add_option("--set", o.study.sets, "override a scene key in every run: key.path=value (repeatable)");
  study->add_option("--jobs", o.study.jobs, "runs at a time (default 1)")->check(CLI::PositiveNumber);
  study->add_option("--threads", o.study.threads, "OpenMP threads per run (default: the cores / jobs)")->check(CLI::PositiveNumber);
  study->add_option("--out", o.study.out_dir, "output directory (default out/<scene name>_study)");
  auto* keys = app.add_subcommand("keys", "print the scene key table: path, type, default, unit, range, meaning");
  keys->add_option("prefix", o.key_prefix, "only the keys at and under this dotted path (e.g. paddle.wave, gauge)");
  keys->add_flag("--markdown", o.markdown, "as a markdown table (the key tables of docs/scene*.md)");
  require_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are exit 0; a bad option or value is bad input, exit 2, with CLI11's message
    return app.exit(e) == 0 ? 0 : 2;
  }

  namespace cmd = sphflume::app;
  if (sphflume::ProcessGroup::size() > 1 && !*run) {  // the others write their files from every process at once
    if (sphflume::ProcessGroup::rank() == 0)
      std::cerr << "error: under mpiexec sphflume shares `run` only; the other commands run in one process\n";
    return 2;
  }
  return exit_of([&] {
    if (*check) return cmd::check_command(o.scene_path, o.sets);
    if (*study) return cmd::study_command(o.study);
    if (*errors) return cmd::errors_command(o.scene_path, o.sets, o.out_dir);
    if (*keys) return cmd::keys_command(o.key_prefix, o.markdown);
    if (*paddle) return cmd::paddle_command(o.scene_path, o.sets, o.out_dir);
    if (*synthesise) return cmd::synthesise_command(o.synthesise);
    if (*spectrum) return cmd::spectrum_command(o.record_path, o.column, o.out_dir, o.segment, o.start);
    if (*invert && o.loop.iterations > 0) {
      o.loop.scene = o.invert.record;
      o.loop.out_dir = o.invert.out_dir == sphflume::app::InvertRequest{}.out_dir ? "" : o.invert.out_dir;
      return cmd::loop_command(o.loop);
    }
    if (*invert) {
      if (!(o.invert.depth > 0.0) || !(o.invert.distance > 0.0))
        throw sphflume::SceneError("sphflume invert: --depth and --distance are required (or --iterate N with a scene)");
      return cmd::invert_command(o.invert);
    }
    if (*transfer) return cmd::transfer_command(o.scene_path, o.sets, o.out_dir, o.transfer, o.flags);
    return cmd::run_command(o.scene_path, o.sets, o.out_dir, o.flags, !o.no_plot);
  });
}
