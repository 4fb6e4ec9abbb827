#include "sphflume/run/run_summary.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sphflume/io/break_point.hpp"

namespace sphflume {
namespace {

nlohmann::ordered_json removed_json(const std::vector<RemovedParticle>& removed) {
  nlohmann::ordered_json rm = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < std::min<std::size_t>(removed.size(), 100); ++k) {
    const auto& q = removed[k];
    rm.push_back({{"id", q.id}, {"t", q.t}, {"x", q.x}, {"z", q.z}, {"where", q.where}});
  }
  return rm;  // the first 100
}

nlohmann::ordered_json extreme_json(const DensityExtreme& e) {
  return {{"max_deviation", e.deviation}, {"t", e.t}, {"id", e.id}, {"x", e.x}, {"z", e.z}};
}

// The largest abs(rho - rho0) / rho0 of fluid and walls, and whether either passed stability.density_warning.
nlohmann::ordered_json density_json(const DensityExtremes& d, double warning) {
  return {{"fluid", extreme_json(d.fluid)}, {"walls", extreme_json(d.walls)}, {"warning_band", warning},
          {"past_warning", d.past(warning)}};
}

void add_gauges(nlohmann::ordered_json& j, const Scene& s, const std::vector<GaugeStatistics>& gauges) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (const auto& st : gauges)
    g[st.name] = {{"x", st.x}, {"mean", st.mean}, {"std", st.std}, {"skewness", st.skewness},
                  {"wave_height", st.wave_height}, {"wave_period", st.wave_period}, {"waves", st.waves},
                  {"samples", st.samples}, {"period_height", st.period_height}};
  j["gauges"] = g;
  j["gauge_window"] = {s.gauge_settings.analysis_start, s.gauge_settings.analysis_end};
  // on a beach, the break point (io/break_point.hpp); in a flat tank only where the row's height peaks
  if (const auto b = break_point(gauges))
    j["largest_height"] = {{"x", b->x}, {"height", b->height}, {"gauge", gauges[b->gauge].name},
                           {"bracketed", b->bracketed}, {"still_water_depth", s.surface_level() - s.tank.bed_z(b->x)}};
}

}  // namespace

void write_run_json(const std::string& dir, const Scene& s, const RunResult& r) {
  nlohmann::ordered_json j;
  j["scene"] = s.name;
  j["scene_file"] = s.file;
  j["scene_file_hash"] = "fnv1a64:" + s.file_hash;
  j["version"] = sphflume_version();
  j["build_type"] = build_description();
  j["threads"] = r.threads;
  j["processes"] = r.processes;
  j["particles"] = {{"fluid", r.fluid}, {"boundary", r.boundary}, {"total", r.fluid + r.boundary}};
  j["steps"] = r.steps;
  j["simulated_time"] = r.simulated_time;
  j["wall_seconds"] = r.wall_seconds;
  j["particle_steps_per_second"] = r.particle_steps_per_second;
  j["dt_min"] = r.dt_min;
  j["dt_mean"] = r.dt_mean;
  j["dt_max"] = r.dt_max;
  j["snapshots"] = r.snapshots;
  j["segments"] = r.segments;
  j["scene_fingerprint"] = r.fingerprint;
  j["status"] = run_status_word(r.status);
  j["stability"] = r.stability();
  j["particles_removed"] = r.removed.size();
  j["density"] = density_json(r.density, s.stability.density_warning);
  if (!r.removed.empty()) j["removed"] = removed_json(r.removed);
  if (!r.gauges.empty()) add_gauges(j, s, r.gauges);
  if (const auto& b = r.breaking) {
    j["breaking"] = {{"window", {b->from, b->to}}, {"onset", b->onset}, {"broke", b->broke},
                     {"largest_rise_over_celerity", b->largest_rise}, {"largest_rise_x", b->largest_rise_x}};
    if (b->broke) {
      j["breaking"]["break_x"] = b->break_x;
      j["breaking"]["break_still_depth"] = b->break_depth;
    }
  }
  std::ofstream out(dir + "/run.json.tmp");
  out << j.dump(2) << "\n";
  out.close();
  if (!out) throw std::runtime_error(dir + "/run.json.tmp: cannot write (disk full?): the run's summary is not written");
  std::filesystem::rename(dir + "/run.json.tmp", dir + "/run.json");
}

void write_stats_csv(const std::string& path, const std::vector<GaugeStatistics>& stats) {
  std::ofstream out(path);
  out << "gauge,x,mean,std,skewness,wave_height,wave_period,waves,samples,period_height\n";
  for (const auto& s : stats)
    out << s.name << ',' << s.x << ',' << s.mean << ',' << s.std << ',' << s.skewness << ',' << s.wave_height << ','
        << s.wave_period << ',' << s.waves << ',' << s.samples << ',' << s.period_height << '\n';
}

}  // namespace sphflume
