#pragma once
// The commands of the command line, one function each; main.cpp parses the options and calls them. Each
// returns the exit code: 0 ok, 2 bad input (thrown as SceneError or CsvError, turned into 2 by main), 3 a run
// that went unstable or a paddle that left its limits, 130 stopped by the user.
#include <string>
#include <vector>

#include "app/transfer_study.hpp"
#include "sphflume/io/scene.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume::app {

// The options `run` and `transfer` share: how each SPH run goes.
struct RunFlags {
  int threads = 0;
  bool resume = false;
  double checkpoint_every = RunOptions{}.checkpoint_every;  // wall seconds
};

// The scene with every section (the paddle's too), its warnings printed on stderr.
LoadedScene load_or_exit(const std::string& path, const std::vector<std::string>& sets);
// A run's options from the flags: the paddle made by coupling/, Ctrl-C stopping it cleanly.
RunOptions run_options(const std::string& out_dir, const RunFlags& f);
// Ctrl-C sets the stop flag run_options hands to every run.
void stop_on_sigint();
// Whether Ctrl-C has been pressed since stop_on_sigint.
bool stop_requested();

int check_command(const std::string& scene_path, const std::vector<std::string>& sets);
// `sphflume errors SCENE OUT`: the scene's references against the run in OUT (its run.json "errors" rewritten).
int errors_command(const std::string& scene_path, const std::vector<std::string>& sets, const std::string& out_dir);
int keys_command(const std::string& prefix, bool markdown);
int paddle_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir);
int spectrum_command(const std::string& file, const std::string& column, std::string out_dir, double segment,
                     double start);
// `plot`: gauges.png of a scene with gauges (tools/gauge_plot.py).
int run_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir,
                const RunFlags& flags, bool plot);

// `sphflume synthesise SCENE --x X --duration T`: the record a gauge at X would show of the scene's wave input.
struct SynthesiseRequest {
  std::string scene, out_file, column = "eta";
  std::vector<std::string> sets;
  double x = 0.0, duration = 0.0, dt = 0.02;  // [m], [s], [s]
  int order = 0;                              // 1 or 2; 0: the scene's paddle.wave.order
};
int synthesise_command(const SynthesiseRequest& request);

// `sphflume invert RECORD.csv --depth d --distance D ...`: the options, in SI units.
struct InvertRequest {
  std::string record, out_dir = "out/invert";
  std::string time_column = "t", column = "eta";
  double depth = 0.0, distance = 0.0, gravity = 9.81, scale = 1.0, taper = 0.2, ramp = 0.0;
  int order = 1;
  double subharmonic_cut = 0.0;  // [Hz] order 2: the paddle's difference-frequency terms cut below
  std::vector<double> band;  // {f_lo, f_hi} [Hz]; empty: 0.5 fp, 3 fp
  double stroke_limit = 1e300, velocity_limit = 1e300;
  double period = 0.0, duration = 0.0;  // a record of whole periods repeated: T [s], at least `duration` [s]
  int harmonics = 8;
  double period_search = 0.03;
};
int invert_command(const InvertRequest& request);

// `sphflume invert --iterate N SCENE`: N closed-loop corrections of a record-driven scene.
struct LoopRequest {
  std::string scene, out_dir;
  std::vector<std::string> sets;
  int iterations = 0;
  double gain_limit = 2.0;
  double relaxation = 1.0;  // the fraction of each correction applied (wavegen::LoopCorrection)
  RunFlags flags;
};
int loop_command(const LoopRequest& request);

struct TransferRequest {
  TransferOptions options;
  std::string kd_range;  // FROM:TO:N, added to options.periods
  bool reanalyse = false;
};
int transfer_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir,
                     TransferRequest request, const RunFlags& flags);

// `sphflume study SCENE --vary key=v1,v2 [--vary ...]`: every combination, one `sphflume run` each.
struct StudyRequest {
  std::string scene, out_dir;  // out_dir empty: out/<scene name>_study
  std::vector<std::string> sets, vary;
  int jobs = 1;     // runs at a time
  int threads = 0;  // per run; 0: the machine's cores / jobs
};
int study_command(const StudyRequest& request);

}  // namespace sphflume::app
