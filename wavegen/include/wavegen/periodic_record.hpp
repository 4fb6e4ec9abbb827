#pragma once
// A record of a few periods of a regular wave (a short measurement, or points digitised from a published
// figure at uneven times), made into a record as long as a run needs: its mean and harmonics fitted by least
// squares (fit_harmonics) and evaluated on a uniform grid holding whole periods, so that the inversion's FFT
// sees a signal that repeats exactly over its window.
#include <vector>

#include <wavegen/harmonic_analysis.hpp>
#include <wavegen/record_inversion.hpp>

namespace sphflume::wavegen {

struct PeriodicRecord {
  UniformRecord record;  // t0 = the first sample's time, dt = period / samples_per_period, whole periods
  HarmonicFit fit;       // the samples' mean and harmonics of 1 / period
  double span_in_periods = 0.0;  // how many periods the samples cover
  double sample_std = 0.0;       // standard deviation of the samples [m], to judge fit.residual_rms by
  double samples_period = 0.0;   // the period the samples repeat with best (= period without a search) [s]
};

// The period within period (1 +- search) whose harmonics fit the samples with the least residual: a scan of
// 200 steps refined by golden section. Points digitised from a figure carry its time axis's scale error (a
// few per cent), which a fit at the nominal period turns into a smeared, weaker wave.
double best_repeat_period(const std::vector<double>& t, const std::vector<double>& eta, double period, int harmonics,
                          double search);

// With search > 0 the samples' times are first stretched about the first one by period / best_repeat_period, so
// that their own period becomes `period`. Throws std::invalid_argument for period <= 0, fewer than 2 harmonics
// + 1 samples, samples spanning under one period, or periods or samples_per_period under 1.
PeriodicRecord periodic_record(const std::vector<double>& t, const std::vector<double>& eta, double period, int harmonics,
                               int periods, int samples_per_period, double search = 0.0);

}  // namespace sphflume::wavegen
