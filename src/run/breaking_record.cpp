// The breaking model's record over the analysis window (run/breaking_record.hpp).
#include "sphflume/run/breaking_record.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace sphflume {

BreakingRecord::BreakingRecord(const BreakingViscosity& model, double window_start, double window_end)
    : window_start_(window_start), window_end_(window_end), onset_(model.constants().onset) {
  largest_rise_.assign(model.columns(), 0.0);
  seconds_breaking_.assign(model.columns(), 0.0);
}

void BreakingRecord::sample(const BreakingViscosity& model, double t, double dt) {
  if (t < window_start_ || t > window_end_) return;
  if (!sampled()) from_ = t;
  to_ = t + dt;
  for (std::size_t c = 0; c < largest_rise_.size(); ++c) {
    largest_rise_[c] = std::max(largest_rise_[c], model.rise_over_celerity(c));
    if (model.breaks(c)) seconds_breaking_[c] += dt;
  }
}

BreakingSummary BreakingRecord::summary(const BreakingViscosity& model) const {
  BreakingSummary s;
  s.from = from_;
  s.to = to_;
  s.onset = onset_;
  for (std::size_t c = 0; c < largest_rise_.size(); ++c) {
    s.x.push_back(model.column_centre(c));
    s.still_depth.push_back(model.still_depth(c));
    if (!model.offshore_of_shoreline(c)) continue;
    if (!s.broke && seconds_breaking_[c] > 0.0) {
      s.broke = true;
      s.break_x = s.x.back();
      s.break_depth = s.still_depth.back();
    }
    if (largest_rise_[c] > s.largest_rise) {
      s.largest_rise = largest_rise_[c];
      s.largest_rise_x = s.x.back();
    }
  }
  s.column_largest_rise = largest_rise_;
  s.seconds_breaking = seconds_breaking_;
  return s;
}

std::string breaking_summary_line(const BreakingSummary& s) {
  char head[80], where[120], rise[160];
  std::snprintf(head, sizeof head, "breaking model, t in [%.2f, %.2f] s: ", s.from, s.to);
  if (s.broke) std::snprintf(where, sizeof where, "waves broke from x = %.2f m (still-water depth %.3f m)", s.break_x, s.break_depth);
  else std::snprintf(where, sizeof where, "no column broke");
  std::snprintf(rise, sizeof rise, "; the largest eta_t / sqrt(g h) offshore of the still shoreline %.2f at x = %.2f m (onset %.2f)",
                s.largest_rise, s.largest_rise_x, s.onset);
  return std::string(head) + where + rise;
}

std::vector<double> BreakingRecord::saved() const {
  std::vector<double> v{from_, to_};
  v.insert(v.end(), largest_rise_.begin(), largest_rise_.end());
  v.insert(v.end(), seconds_breaking_.begin(), seconds_breaking_.end());
  return v;
}

void BreakingRecord::restore(const std::vector<double>& saved) {
  const std::size_t n = largest_rise_.size();
  if (saved.size() != 2 + 2 * n)
    throw std::runtime_error("the saved breaking record holds " + std::to_string(saved.size()) + " values, " +
                             std::to_string(2 + 2 * n) + " expected for the scene's " + std::to_string(n) + " columns");
  from_ = saved[0];
  to_ = saved[1];
  std::copy(saved.begin() + 2, saved.begin() + 2 + static_cast<std::ptrdiff_t>(n), largest_rise_.begin());
  std::copy(saved.begin() + 2 + static_cast<std::ptrdiff_t>(n), saved.end(), seconds_breaking_.begin());
}

void write_breaking_csv(const std::string& path, const BreakingSummary& s) {
  std::ofstream out(path + ".tmp");
  out << "x_m,still_depth_m,largest_rise_over_celerity,seconds_breaking\n";
  char row[160];
  for (std::size_t c = 0; c < s.x.size(); ++c) {
    std::snprintf(row, sizeof row, "%.4f,%.4f,%.4f,%.4f\n", s.x[c], s.still_depth[c], s.column_largest_rise[c],
                  s.seconds_breaking[c]);
    out << row;
  }
  out.close();
  if (!out) throw std::runtime_error(path + ".tmp: cannot write (disk full?): the breaking record is not written");
  std::filesystem::rename(path + ".tmp", path);
}

}  // namespace sphflume
