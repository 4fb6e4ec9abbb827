#pragma once
// What the breaking model did over a run's analysis window (the gauges'), for run.json, breaking.csv and the
// run's summary line: for each column of the model, the largest rate of rise as a share of sqrt(g h) and the
// time it spent breaking; and where waves began to break, the most offshore column that broke. The share is
// the measure the onset is given in (Kennedy et al. 2000: 0.65), so a run that never reaches it says so:
// at a few particles per wave height the crest's rise is the kernel's mean over a few rows and can stay
// under the onset where a resolved crest would pass it.
#include <cstddef>
#include <string>
#include <vector>

#include "sphflume/solver/breaking_viscosity.hpp"

namespace sphflume {

struct BreakingSummary {
  double from = 0.0, to = 0.0;  // the first and last step recorded [s] (a resumed run's over all its segments)
  double onset = 0.0;           // the onset's eta_t / sqrt(g h)
  bool broke = false;           // any column offshore of the still shoreline broke within the window
  double break_x = 0.0;         // the most offshore such column's centre [m]
  double break_depth = 0.0;     // its still-water depth [m]
  double largest_rise = 0.0;    // the largest eta_t / sqrt(g h) offshore of the still shoreline
  double largest_rise_x = 0.0;  // where [m]
  std::vector<double> x, still_depth, column_largest_rise, seconds_breaking;  // per column
};

class BreakingRecord {
 public:
  // Records the steps that start within [window_start, window_end].
  BreakingRecord(const BreakingViscosity& model, double window_start, double window_end);
  // One step of length dt that began at t, with the model's columns as that step's start left them.
  void sample(const BreakingViscosity& model, double t, double dt);
  bool sampled() const { return to_ > from_; }
  // The columns' places and depths are the model's (the one sampled).
  BreakingSummary summary(const BreakingViscosity& model) const;
  // What a checkpoint keeps, so that a resumed run's record covers the whole window: from, to, then each
  // column's largest rise and seconds breaking. restore() throws std::runtime_error when the columns differ.
  std::vector<double> saved() const;
  void restore(const std::vector<double>& saved);

 private:
  double window_start_, window_end_, onset_;
  double from_ = 0.0, to_ = 0.0;  // to_ > from_ once a step in the window is sampled
  std::vector<double> largest_rise_, seconds_breaking_;  // per column
};

// The summary's line: where waves broke, and the largest rise against the onset.
std::string breaking_summary_line(const BreakingSummary& s);
// breaking.csv: x, still-water depth, the largest eta_t / sqrt(g h) and the seconds breaking of each column.
void write_breaking_csv(const std::string& path, const BreakingSummary& s);

}  // namespace sphflume
