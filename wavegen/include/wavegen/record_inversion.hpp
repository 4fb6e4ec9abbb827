#pragma once
// From an elevation record at a gauge to the piston motion that makes it there: linear inversion
// (the formulas and their limits: docs/coupling.md).
#include <functional>
#include <vector>

#include <wavegen/issue.hpp>
#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

// An elevation record sampled uniformly: eta[j] at t0 + j dt.
struct UniformRecord {
  double t0 = 0.0;  // [s]
  double dt = 0.0;  // [s]
  std::vector<double> eta;  // [m]
};

struct InversionSpec {
  double depth = 1.0;     // still-water depth at the paddle [m]
  double distance = 1.0;  // D: the gauge stands D in front of the paddle at rest [m]
  // Still-water depth at 0 <= x <= D; empty: flat (depth everywhere). A sloping bed carries each frequency with
  // the phase integral of k(x) and linear shoaling (WKB: a^2 cg constant, Burnside 1915).
  std::function<double(double)> depth_at;
  double f_lo = 0.0, f_hi = 0.0;  // band carried in full [Hz]; 0 = 0.5 fp and 3 fp of the record
  double taper = 0.2;             // cosine roll-off outside the band, over f_lo (1 - taper) .. f_hi (1 + taper)
  double ramp = 0.0;              // quintic taper of the record's first and last `ramp` seconds [s]; 0 = Tp
  int order = 1;                  // 1 linear; 2 the bound second-order part removed, Schaffer (1996) paddle
  double subharmonic_cut = 0.0;   // order 2: the paddle's difference-frequency terms cut below this [Hz]
                                  // (subharmonic_weight, irregular_wave.hpp); 0: all of them
  double gravity = default_gravity;
};

struct InvertedMotion {
  MeasuredMotion motion;  // X and its spectral derivative U at j dt, j = 0 .. n-1: simulation time
  double lead = 0.0;      // simulation time at which the gauge is to see the record's first sample [s]
  double dt = 0.0;
  std::vector<double> target;     // the record as the inversion used it (mean removed, tapered) at j dt
  std::vector<double> predicted;  // the elevation the motion makes at the gauge by the theory of `order`, at j dt
  double f_lo = 0.0, f_hi = 0.0;  // the band used [Hz]
  double peak_period = 0.0;       // of the record [s]
  double mean = 0.0;              // the record's mean, removed [m]
  double variance_outside = 0.0;  // fraction of the record's variance the band leaves out
  std::vector<Issue> issues;      // warnings (and errors: then motion is empty)
};

// Band weight: 1 on [f_lo, f_hi], a raised cosine to 0 at f_lo (1 - taper) and f_hi (1 + taper), 0 beyond.
double band_weight(double f, double f_lo, double f_hi, double taper);
// Phase k-integral from the paddle to the gauge and the amplitude ratio a_paddle / a_gauge of one frequency
// over the bed: flat, k D and 1; sloping, the trapezoidal integral of k(x) over 400 panels and
// sqrt(cg(gauge) / cg(paddle)) (linear shoaling).
struct Propagation {
  double phase = 0.0;
  double amplitude_ratio = 1.0;
};
Propagation propagate_to_paddle(double omega, const InversionSpec& spec);

// The inversion: the record's mean removed, its ends tapered over `ramp`, padded in front by the slowest band
// component's travel time from the paddle to the gauge plus the ramp (the paddle moves before the gauge sees
// anything) and behind by as much; band-limited by band_weight. Order 1: each FFT bin's elevation carried back to
// the paddle (times exp(+i phase) and the amplitude ratio) and turned into X = -i A / (H/S) of the piston
// (Biesel & Suquet 1951). Order 2: first the free part of the record, the record less the bound second-order
// elevation (sharma_dean_kernels, bound_waves.hpp) of its own free part, by fixed-point iteration; then the free
// part's first-order motion plus Schaffer's (1996) second-order paddle motion (IrregularPaddleMotion), so that
// the paddle makes the bound waves and no spurious free ones. Errors (a record under 3 peak periods, a band with
// f_lo >= f_hi) leave motion empty.
InvertedMotion invert_record(const UniformRecord& record, const InversionSpec& spec);

}  // namespace sphflume::wavegen
