#include "app/record_agreement.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/run_json.hpp"
#include "sphflume/coupling/file_wave.hpp"
#include "sphflume/io/number_table.hpp"

namespace sphflume::app {

namespace {

// The record as inverted, at simulation time t: linear between its samples (fw.target[j] at t = j dt).
double record_at(const PaddleFileWave& fw, double t) {
  const double u = t / fw.dt;
  const auto j = static_cast<std::size_t>(std::floor(u));
  if (j + 1 >= fw.target.size()) return 0.0;
  const double w = u - static_cast<double>(j);
  return (1.0 - w) * fw.target[j] + w * fw.target[j + 1];
}

nlohmann::ordered_json agreement_json(const RecordAgreement& a, const PaddleFileWave& fw) {
  nlohmann::ordered_json j = {{"file", fw.file}, {"gauge", a.gauge}, {"x", a.x}, {"window", {a.t0, a.t1}}};
  j.update(comparison_json(a.c, "record"));
  return j;
}

}  // namespace

std::optional<RecordAgreement> compare_with_record(const Scene& s, const std::string& out_dir) {
  const GaugeScene* g = driving_gauge(s);
  if (!g) return std::nullopt;
  const PaddleFileWave& fw = *s.paddle->from_file;
  const auto csv = std::filesystem::path(out_dir) / "gauges.csv";
  const NumberTable tab = read_number_table(csv.string(), csv.string());
  const std::vector<double>& t = tab.columns[column_index(tab, "t", "gauges.csv")];
  const std::vector<double>& eta = tab.columns[column_index(tab, "eta_" + g->name, "gauges.csv")];
  RecordAgreement a;
  a.gauge = g->name;
  a.x = g->x;
  a.t0 = fw.lead;
  a.t1 = std::min(t.back(), fw.lead + fw.record_duration);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a.t0 && t[i] <= a.t1) a.t.push_back(t[i]), a.sph.push_back(eta[i]), a.record.push_back(record_at(fw, t[i]));
  if (a.t1 - a.t0 < 3.0 * fw.record_peak_period || a.sph.size() < 8) return std::nullopt;
  a.c = wavegen::compare_records(a.sph, a.record, s.gauge_settings.interval, 0.5 * fw.record_peak_period);
  {
    std::ofstream out(std::filesystem::path(out_dir) / "record.csv");
    out << "t,eta_record,eta_sph\n";
    out.precision(9);
    for (std::size_t i = 0; i < a.t.size(); ++i) out << a.t[i] << "," << a.record[i] << "," << a.sph[i] << "\n";
  }
  amend_run_json(out_dir, "record", agreement_json(a, fw));
  return a;
}

}  // namespace sphflume::app
