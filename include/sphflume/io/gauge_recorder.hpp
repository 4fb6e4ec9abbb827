#pragma once
// In-run gauges: free-surface elevation and velocity probes sampled at a fixed interval, written to
// gauges.csv while running (flushed at least every simulated second) and kept for the end-of-run statistics;
// pressure sensors sampled at the same times, written to the same rows (not kept: no statistics of them).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"
#include "sphflume/io/probes.hpp"
#include "sphflume/io/scene.hpp"

namespace sphflume {

// Statistics of one gauge's elevation over an analysis window.
struct GaugeStatistics {
  std::string name;
  double x = 0.0;
  double mean = 0.0;       // mean level relative to still water (set-up / set-down) [m]
  double std = 0.0;
  double skewness = 0.0;
  double wave_height = 0.0;  // mean zero-crossing (down-crossing) wave height [m]
  double wave_period = 0.0;  // mean zero-crossing period [s]
  double period_height = 0.0;  // regular waves: mean max - min over whole wave periods [m]; 0 without a period
  int waves = 0;
  std::size_t samples = 0;
};

class GaugeRecorder {
 public:
  // csv_path empty: keep the series in memory only.
  GaugeRecorder(std::vector<GaugeScene> gauges, std::vector<PressureSensorScene> sensors, ProbeContext ctx,
                const Tank& tank, double still_water_level, const std::string& csv_path);
  // Continue a resumed run's recording: the samples its checkpoint kept (times, and each gauge's elevation)
  // come back, and csv_path keeps its header and its first t.size() rows (later ones were written after the
  // checkpoint). Throws std::runtime_error naming the file when it holds fewer rows.
  GaugeRecorder(std::vector<GaugeScene> gauges, std::vector<PressureSensorScene> sensors, ProbeContext ctx,
                const Tank& tank, double still_water_level, const std::string& csv_path, const std::vector<double>& t,
                const std::vector<std::vector<double>>& eta);
  ~GaugeRecorder();
  GaugeRecorder(const GaugeRecorder&) = delete;
  GaugeRecorder& operator=(const GaugeRecorder&) = delete;

  void sample(double t, const Particles& p, const NeighbourGrid& g);
  // sample() in two halves, for a run shared among processes (each process probes where it holds the water,
  // and the rows are summed): one row's values in gauges.csv's order after t (each gauge's elevation, each
  // velocity probe's u and w, each sensor's pressure; `all_columns` false and no csv: the elevations only),
  // the x at which each is measured, and the row's recording.
  std::vector<double> probe(const Particles& p, const NeighbourGrid& g, bool all_columns) const;
  std::vector<double> probe_x() const;
  void record(double t, const std::vector<double>& row);
  void flush();

  std::size_t size() const { return gauges_.size(); }
  const GaugeScene& gauge(std::size_t k) const { return gauges_[k]; }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& eta(std::size_t k) const { return eta_[k]; }  // relative to still water; NaN dry
  // Statistics over [t0, t1]; dry samples are left out. `period` > 0 (a regular wave's) adds period_height.
  GaugeStatistics statistics(std::size_t k, double t0, double t1, double period = 0.0) const;

 private:
  std::vector<GaugeScene> gauges_;
  std::vector<PressureSensorScene> sensors_;
  ProbeContext ctx_;
  std::vector<double> bed_;
  double swl_, z_top_;
  std::FILE* csv_ = nullptr;
  double last_flush_ = 0.0;
  std::vector<double> t_;
  std::vector<std::vector<double>> eta_;
};

}  // namespace sphflume
