#pragma once
// The scene's [paddle] tables: the wavegen structs they fill, plus what the app needs around them.
// Kept apart from scene.hpp so that only these two plain-struct wavegen headers (no SUNDIALS, no FFTW)
// reach the core's users.
#include <optional>
#include <string>
#include <vector>

#include <wavegen/issue.hpp>
#include <wavegen/paddle_spec.hpp>
#include <wavegen/wave_input.hpp>

namespace sphflume {

// What a wave read from a file was made from ([paddle.wave] kind = "motion": a logged paddle motion; kind =
// "record": an elevation record at a gauge, inverted to the paddle motion), for the report and the outputs.
struct PaddleFileWave {
  std::string file;         // as the scene names it, resolved against the scene's folder
  std::string column;       // the column followed (displacement or elevation)
  std::size_t rows = 0;
  double time_offset = 0.0;  // motion: the file's time at simulation t = 0 [s]
  std::vector<wavegen::Issue> issues;  // the file's and the inversion's findings, reported by the paddle checks
  // kind = "record" only:
  bool is_record = false;
  double gauge_x = 0.0;  // where the record was measured [m]
  double lead = 0.0;     // simulation time at which the gauge is to see the record's first sample [s]
  double dt = 0.0;       // uniform step of the record as inverted [s]
  double record_duration = 0.0;  // of the record as inverted; the gauge sees it over [lead, lead + duration] [s]
  std::vector<double> target, predicted;  // the record and linear theory's elevation at gauge_x, at j dt
  double f_lo = 0.0, f_hi = 0.0;          // the band made [Hz]
  double record_peak_period = 0.0;        // [s]
  double variance_outside = 0.0;          // share of the record's variance outside the band
  int order = 1;                          // of the inversion
  double subharmonic_cut = 0.0;           // [Hz] order 2: the paddle's difference terms cut below
  // A record of whole periods repeated (paddle.wave.record_period):
  double record_period = 0.0;     // [s]; 0: played once as sampled
  int harmonics = 0;              // fitted
  double samples_period = 0.0;    // the samples' own period, stretched to record_period [s]
  int repeated_periods = 0;       // periods in the record as inverted
  double harmonic_residual = 0.0; // RMS the harmonics leave of the samples, over their std
};

// A piston paddle at the offshore wall, x = 0 at rest, moving in +x into the tank.
struct PaddleScene {
  wavegen::WaveInput wave;   // [paddle.wave]; depth and gravity resolved from the tank when not given
  wavegen::PaddleSpec spec;  // [paddle], [paddle.servo], [paddle.awas]
  double output_interval = 0.01;  // sampling of `sphflume paddle` [s], resolved (paddle.output_interval)
  bool depth_from_tank = true;    // paddle.wave.depth absent: fluid.level - bed z at x = 0
  bool gravity_from_fluid = true; // paddle.wave.gravity absent: fluid.gravity
  std::optional<PaddleFileWave> from_file;  // kind = "motion" or "record"
};

}  // namespace sphflume
