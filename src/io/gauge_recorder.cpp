#include "sphflume/io/gauge_recorder.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <wavegen/record_statistics.hpp>

namespace sphflume {

GaugeRecorder::GaugeRecorder(std::vector<GaugeScene> gauges, std::vector<PressureSensorScene> sensors,
                             ProbeContext ctx, const Tank& tank, double still_water_level, const std::string& csv_path)
    : gauges_(std::move(gauges)), sensors_(std::move(sensors)), ctx_(ctx), swl_(still_water_level), z_top_(tank.height), eta_(gauges_.size()) {
  for (const auto& g : gauges_) bed_.push_back(tank.bed_z(g.x));
  if (csv_path.empty()) return;
  csv_ = std::fopen(csv_path.c_str(), "w");
  if (!csv_) throw std::runtime_error(csv_path + ": cannot create the gauge file");
  std::fprintf(csv_,
               "# sphflume gauges: eta = free-surface elevation above still water [m] (fluid fraction 0.5 crossing);\n"
               "# u, w = Shepard-interpolated fluid velocity [m/s] at the given height above the bed [m];\n"
               "# nan = dry (fluid fraction below 0.5 at the probe, or no water at the gauge);\n"
               "# p = fluid pressure [Pa] at a pressure sensor (Shepard-interpolated; 0 = no fluid within 2h)\n");
  std::fprintf(csv_, "t");
  for (const auto& g : gauges_) std::fprintf(csv_, ",eta_%s", g.name.c_str());
  for (const auto& g : gauges_)
    for (double zh : g.velocity_heights) std::fprintf(csv_, ",u_%s_%g,w_%s_%g", g.name.c_str(), zh, g.name.c_str(), zh);
  for (const auto& q : sensors_) std::fprintf(csv_, ",p_%s", q.name.c_str());
  std::fprintf(csv_, "\n");
}

GaugeRecorder::GaugeRecorder(std::vector<GaugeScene> gauges, std::vector<PressureSensorScene> sensors,
                             ProbeContext ctx, const Tank& tank, double still_water_level, const std::string& csv_path,
                             const std::vector<double>& t, const std::vector<std::vector<double>>& eta)
    : GaugeRecorder(std::move(gauges), std::move(sensors), ctx, tank, still_water_level, std::string()) {
  if (eta.size() != gauges_.size())
    throw std::runtime_error(csv_path + ": the checkpoint holds " + std::to_string(eta.size()) +
                             " gauge series, the scene has " + std::to_string(gauges_.size()) + " gauges");
  t_ = t;
  eta_ = eta;
  if (!t_.empty()) last_flush_ = t_.back();
  if (csv_path.empty()) return;
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error(csv_path + ": cannot read the gauge file to go on with it");
  std::string kept, line, last_row;
  bool header = false;
  std::size_t rows = 0;
  while ((rows < t_.size() || !header) && std::getline(in, line)) {
    const bool comment = !line.empty() && line[0] == '#';
    if (header && !comment) { ++rows; last_row = line; }
    if (!comment && line.rfind("t,", 0) == 0) header = true;  // the column names
    kept += line + '\n';
  }
  if (!header) throw std::runtime_error(csv_path + ": no header line (t,eta_...): not a gauge file");
  if (rows < t_.size())
    throw std::runtime_error(csv_path + ": " + std::to_string(rows) + " rows, the checkpoint has " +
                             std::to_string(t_.size()) + " samples");
  // Rows carry t with 6 decimals: the last kept one must be the checkpoint's last sample (another run's file
  // of the same length would not be).
  if (!t_.empty() && std::abs(std::strtod(last_row.c_str(), nullptr) - t_.back()) > 1e-6)
    throw std::runtime_error(csv_path + ": row " + std::to_string(rows) + " has t = " + last_row.substr(0, last_row.find(',')) +
                             ", the checkpoint's sample " + std::to_string(t_.back()) + " s: another run's gauge file");
  in.close();
  {
    std::ofstream out(csv_path + ".tmp");
    out << kept;
    if (!out) throw std::runtime_error(csv_path + ".tmp: cannot write");
  }
  std::filesystem::rename(csv_path + ".tmp", csv_path);
  csv_ = std::fopen(csv_path.c_str(), "a");
  if (!csv_) throw std::runtime_error(csv_path + ": cannot append to the gauge file");
}

GaugeRecorder::~GaugeRecorder() {
  if (csv_) std::fclose(csv_);
}

std::vector<double> GaugeRecorder::probe(const Particles& p, const NeighbourGrid& g, bool all_columns) const {
  std::vector<double> row;
  for (std::size_t k = 0; k < gauges_.size(); ++k)
    row.push_back(free_surface_z(ctx_, p, g, gauges_[k].x, bed_[k], z_top_) - swl_);
  if (!csv_ && !all_columns) return row;  // only the elevations are kept
  for (std::size_t k = 0; k < gauges_.size(); ++k)
    for (double zh : gauges_[k].velocity_heights) {
      const ProbeSample s = sample_point(ctx_, p, g, gauges_[k].x, bed_[k] + zh);
      row.push_back(s.u);
      row.push_back(s.w);
    }
  for (const auto& q : sensors_) row.push_back(sensor_pressure(ctx_, p, g, q.x, q.z));
  return row;
}

std::vector<double> GaugeRecorder::probe_x() const {
  std::vector<double> x;
  for (const auto& gk : gauges_) x.push_back(gk.x);
  for (const auto& gk : gauges_) x.insert(x.end(), 2 * gk.velocity_heights.size(), gk.x);
  for (const auto& q : sensors_) x.push_back(q.x);
  return x;
}

void GaugeRecorder::record(double t, const std::vector<double>& row) {
  t_.push_back(t);
  for (std::size_t k = 0; k < gauges_.size(); ++k) eta_[k].push_back(row[k]);
  if (!csv_) return;
  std::fprintf(csv_, "%.6f", t);
  for (double v : row) std::fprintf(csv_, ",%.6g", v);
  std::fprintf(csv_, "\n");
  if (t - last_flush_ >= 1.0) { flush(); last_flush_ = t; }
}

void GaugeRecorder::sample(double t, const Particles& p, const NeighbourGrid& g) { record(t, probe(p, g, false)); }

void GaugeRecorder::flush() {
  if (csv_) std::fflush(csv_);
}

GaugeStatistics GaugeRecorder::statistics(std::size_t k, double t0, double t1, double period) const {
  GaugeStatistics s;
  s.name = gauges_[k].name;
  s.x = gauges_[k].x;
  std::vector<double> record;
  double dt = 0.0;
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] >= t0 && t_[i] <= t1 && std::isfinite(eta_[k][i])) {
      record.push_back(eta_[k][i]);
      if (i > 0) dt = t_[i] - t_[i - 1];
    }
  s.samples = record.size();
  if (record.size() < 4) return s;
  const auto m = wavegen::moments(record);
  s.mean = m.mean;
  s.std = m.std;
  s.skewness = m.skewness;
  const auto z = wavegen::zero_crossing(record, dt);
  s.wave_height = z.Hmean;
  s.wave_period = z.Tz;
  s.waves = z.n_waves;
  if (period > 0.0) s.period_height = wavegen::period_height(record, dt, period).H;
  return s;
}

}  // namespace sphflume
