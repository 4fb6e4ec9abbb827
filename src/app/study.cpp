#include "app/study.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "app/reference_errors.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume::app {

std::vector<StudyAxis> parse_study_axes(const std::vector<std::string>& vary) {
  std::vector<StudyAxis> axes;
  std::set<std::string> keys;
  for (const auto& v : vary) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
      throw SceneError("option --vary '" + v + "': allowed key.path=v1,v2,... (the key as --set takes it)");
    StudyAxis a{v.substr(0, eq), {}};
    std::stringstream ss(v.substr(eq + 1));
    for (std::string value; std::getline(ss, value, ',');) {
      if (value.empty()) throw SceneError("option --vary '" + v + "': an empty value: allowed values separated by single commas");
      a.values.push_back(value);
    }
    if (v.back() == ',') throw SceneError("option --vary '" + v + "': an empty value: allowed values separated by single commas");
    if (!keys.insert(a.key).second) throw SceneError("option --vary '" + v + "': key '" + a.key + "' is varied twice");
    axes.push_back(std::move(a));
  }
  return axes;
}

namespace {

std::string folder_part(const std::string& key, const std::string& value) {
  std::string s = key + "=" + value;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '=' && c != '-' && c != '_') c = '_';
  return s;
}

// A value as JSON: a number where the whole text reads as one, else the text.
nlohmann::ordered_json value_json(const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (end && *end == '\0' && end != v.c_str()) return d;
  return v;
}

void add_metrics(nlohmann::ordered_json& row, const std::string& prefix, const nlohmann::ordered_json& j) {
  for (const auto& [k, v] : j.items()) {
    if (v.is_object()) add_metrics(row, prefix + "." + k, v);
    else if (v.is_number()) row[prefix + "." + k] = v;
  }
}

std::string csv_cell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    return s.find_first_of(",\"\n") == std::string::npos ? s : "\"" + s + "\"";
  }
  if (v.is_number_float()) {
    std::ostringstream o;
    o.precision(9);
    o << v.get<double>();
    return o.str();
  }
  return v.dump();
}

}  // namespace

std::vector<StudyRun> study_runs(const std::vector<StudyAxis>& axes) {
  std::vector<StudyRun> runs{StudyRun{}};
  for (const auto& a : axes) {
    std::vector<StudyRun> next;
    for (const auto& r : runs)
      for (const auto& v : a.values) {
        StudyRun n = r;
        n.values.push_back(v);
        n.sets.push_back(a.key + "=" + v);
        if (!n.folder.empty()) n.folder += '_';
        n.folder += folder_part(a.key, v);
        next.push_back(std::move(n));
      }
    runs = std::move(next);
  }
  return runs;
}

nlohmann::ordered_json study_row(const std::vector<StudyAxis>& axes, const StudyRun& run, const nlohmann::ordered_json& j) {
  nlohmann::ordered_json row;
  for (std::size_t i = 0; i < axes.size(); ++i) row[axes[i].key] = value_json(run.values[i]);
  row["folder"] = run.folder;
  if (!j.contains("status")) {
    row["status"] = "not run";
    return row;
  }
  row["status"] = j["status"];
  row["particles"] = j.contains("particles") ? j["particles"].value("total", 0) : 0;
  row["steps"] = j.value("steps", 0);
  row["simulated_time"] = j.value("simulated_time", 0.0);
  row["wall_seconds"] = j.value("wall_seconds", 0.0);
  row["particle_steps_per_second"] = j.value("particle_steps_per_second", 0.0);
  if (j.contains("errors") && j["errors"].contains("references"))
    for (const auto& [name, metrics] : j["errors"]["references"].items()) add_metrics(row, name, metrics);
  // Each gauge's statistics, what a flume comparison tabulates per section (the paper's std and skewness of
  // the elevation, the wave height, the mean level) whether or not a reference judges it.
  if (j.contains("gauges"))
    for (const auto& [name, g] : j["gauges"].items()) {
      const std::string at = "gauge." + name + ".";
      row[at + "height"] = gauge_height(g);
      for (const char* k : {"mean", "std", "skewness"})
        if (g.contains(k) && g[k].is_number()) row[at + k] = g[k];
    }
  return row;
}

void write_study_csv(const std::string& path, const std::vector<nlohmann::ordered_json>& rows) {
  std::vector<std::string> cols;
  std::set<std::string> seen;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.items())
      if (seen.insert(k).second) cols.push_back(k);
  std::ofstream out(path + ".tmp");
  for (std::size_t c = 0; c < cols.size(); ++c) out << (c ? "," : "") << cols[c];
  out << "\n";
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < cols.size(); ++c) out << (c ? "," : "") << (r.contains(cols[c]) ? csv_cell(r[cols[c]]) : "");
    out << "\n";
  }
  out.close();
  std::rename((path + ".tmp").c_str(), path.c_str());
}

}  // namespace sphflume::app
