#pragma once
// `sphflume transfer`: the piston paddle's transfer function measured in SPH. For each period the scene's
// numerics run a flat-bed tank with a sponge at the far end; a row of gauges beyond the evanescent near
// field gives the first harmonic of the generated wave, compared with Biesel's H/S, and (optionally) the
// bound and free second harmonics with first- and second-order generation.
#include <string>
#include <vector>

#include <wavegen/harmonic_analysis.hpp>

#include "app/csv_table.hpp"
#include "sphflume/run/run_status.hpp"
#include "sphflume/io/scene.hpp"

namespace sphflume::app {

struct TransferOptions {
  std::vector<double> periods;      // [s]
  double steepness = 0.0;           // target H / L; 0 = the scene's paddle.wave.height
  double max_steepness = 0.0;       // cap on H / L (small-steepness sweeps); 0 = none
  double per_height = 0.0;          // particles per wave height: dx = H / per_height, h / dx kept; 0 = the scene's dx
  double analysis_periods = 6.0;    // length of the analysis window, in periods
  double row_wavelengths = 1.5;     // length of the gauge row, in wavelengths (gauges every L / 16)
  bool second_harmonic = false;     // also run second-order generation and split the second harmonic
};

// One SPH run of the study, planned from the scene (pure: no files, no SPH).
struct TransferCase {
  double period = 0, omega = 0, k = 0, kd = 0, depth = 0, wavelength = 0;
  double k2 = 0;         // wavenumber of a free wave at 2 omega [rad/m]
  int order = 1;
  double height = 0;     // target H [m], which is also Biesel's S (H/S) for the stroke below
  double stroke = 0;     // first-order piston stroke S = H / (H/S)_Biesel [m]
  double ursell = 0;     // H L^2 / d^3
  std::vector<double> gauge_x;  // the row [m]
  double t0 = 0, t1 = 0;        // analysis window [s]
  Scene scene;                  // the tank, paddle, sponge, gauges and duration of this run
};

// The row starts 2 d from the paddle (the first evanescent mode has decayed to under e^-pi there) and spans
// row_wavelengths wavelengths with a gauge every L / 16 (1.5 by default: long enough to pin the decay along
// the tank down; half a wavelength is one period of a partial reflection's envelope), or, for the
// second-harmonic split, 16 gauges over half a wavelength or half the beat length 2 pi / (k(2w) - 2k).
// The sponge (scene's strength, or 10 1/s) covers the last 2 L; the ramp is 2 periods; the window opens
// once the ramp and the wave front have passed the row plus 3 periods. The height is the scene's (or --steepness times L), at most max_steepness times L; with
// per_height the particle spacing follows the height. Throws SceneError naming the key for a scene without
// [paddle], without fluid.level, or with a bed that is not flat.
TransferCase plan_transfer_case(const Scene& base, double period, int order, const TransferOptions& opt);

// The loader's particles-per-height warning for the period as planned (its height and dx, which the
// study may have replaced), or "" when it has at least min_particles_per_height spacings per height.
std::string few_particles_per_height_warning(const TransferCase& c);

// Periods [s] for `n` values of kd evenly spaced over [kd_from, kd_to] at the scene's paddle depth.
std::vector<double> periods_for_kd(const Scene& base, double kd_from, double kd_to, int n);

struct TransferPoint {
  double h_sph = 0;          // mean over the row of twice the first-harmonic amplitude [m]
  std::vector<double> row_heights;  // twice the first-harmonic amplitude at each gauge of the row [m]
  double ratio = 0;          // h_sph / height
  // The row's first harmonic split into the incident wave and its reflection, both decaying at one rate
  // (wavegen::split_incident_reflected): the incident wave's height at x = 0 is what the paddle generated.
  double h_at_paddle = 0;    // twice the incident amplitude at x = 0 [m]
  double decay_per_m = 0;    // spatial amplitude decay rate of the waves along the row [1/m]
  double reflection = 0;     // |reflected| / |incident|
  wavegen::IncidentReflectedSplit split;  // the split itself (row.csv's fit)
  double bound_sph = 0, free_sph = 0;  // second-harmonic split (amplitudes) [m]; 0 without the split
  double bound_theory = 0;   // Stokes second-order amplitude of the measured first harmonic [m]
  double wall_seconds = 0, particle_steps_per_second = 0;
  RunStatus status = RunStatus::ok;
  std::string stability = "ok";  // run.json's stability line: "ok", "stopped by user" or the cause
  std::string fingerprint;   // of the run's scene (run.json), to know a finished period of this study
};

// Analyses a run's gauges.csv over the case's window, or what a run that stopped early left of it. Throws
// CsvError naming the gauge for a dry sample, or when the record holds under 3 periods of the window.
TransferPoint analyse_transfer_run(const TransferCase& c, const CsvTable& gauges);

// The cost, stability and scene fingerprint of a finished run from its run.json (for re-analysing runs
// already made).
// Throws std::runtime_error naming the file when it is missing or lacks the keys.
void read_run_cost(const std::string& run_json, TransferPoint& p);

// row.csv of one run: x, H and the split's incident-plus-reflected fit at each gauge of the row.
void write_row_csv(const TransferCase& c, const TransferPoint& p, const std::string& path);

// transfer.csv: period,kd,S,H_sph,H_theory,ratio then the extras (order, H at the paddle, decay, cost).
void write_transfer_csv(const std::vector<TransferCase>& cases, const std::vector<TransferPoint>& points,
                        const std::string& path);

}  // namespace sphflume::app
