#include "sphflume/run/output_room.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "sphflume/io/scene_loader.hpp"

namespace sphflume {

OutputEstimate estimate_output(const Scene& s, std::size_t particles) {
  OutputEstimate e;
  const double n = static_cast<double>(particles);
  if (s.output.particles) e.snapshots = (std::floor(s.time.end / s.output.interval + 1e-9) + 1.0) * n * 77.0;
  double columns = 1.0 + static_cast<double>(s.pressure_sensors.size());
  for (const auto& g : s.gauges) columns += 1.0 + 2.0 * static_cast<double>(g.velocity_heights.size());
  if (!s.gauges.empty() || !s.pressure_sensors.empty())
    e.gauges = (std::floor(s.time.end / s.gauge_settings.interval) + 1.0) * columns * 16.0;
  e.checkpoint = n * 120.0;
  return e;
}

namespace {

std::string megabytes(double bytes) {
  char buf[64];
  std::snprintf(buf, sizeof buf, bytes >= 1e9 ? "%.3g GB" : "%.3g MB", bytes >= 1e9 ? bytes / 1e9 : bytes / 1e6);
  return buf;
}

}  // namespace

void prepare_output_folder(const std::string& dir, const Scene& s, std::size_t particles) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw SceneError(dir + ": cannot make the output folder (" + ec.message() + "): allowed a folder that can be written (--out)");
  const auto probe = std::filesystem::path(dir) / ".sphflume_write_test";
  {
    std::ofstream f(probe);
    if (!(f << "x") || !f.flush())
      throw SceneError(dir + ": cannot write in the output folder: allowed a folder that can be written (--out)");
  }
  std::filesystem::remove(probe, ec);
  const OutputEstimate e = estimate_output(s, particles);
  const auto space = std::filesystem::space(dir, ec);
  if (!ec && static_cast<double>(space.available) < e.total())
    throw SceneError(dir + ": the run writes about " + megabytes(e.total()) + " (snapshots " + megabytes(e.snapshots) +
                     ", gauges.csv " + megabytes(e.gauges) + ", checkpoint " + megabytes(e.checkpoint) + "), its disk has " +
                     megabytes(static_cast<double>(space.available)) +
                     " free: raise output.interval, set output.particles = false or choose another --out");
}

}  // namespace sphflume
