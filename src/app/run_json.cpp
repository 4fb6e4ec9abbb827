#include "app/run_json.hpp"

#include <filesystem>
#include <fstream>

namespace sphflume::app {

nlohmann::ordered_json read_run_json(const std::string& out_dir) {
  const auto path = std::filesystem::path(out_dir) / "run.json";
  std::ifstream in(path);
  if (!in) return nlohmann::ordered_json::object();
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw RunJsonError(path.string() + ": not a whole run.json (" + e.what() + "): run the scene again");
  }
}

void amend_run_json(const std::string& out_dir, const std::string& key, const nlohmann::ordered_json& value) {
  const auto path = std::filesystem::path(out_dir) / "run.json";
  if (!std::filesystem::exists(path)) return;
  nlohmann::ordered_json j = read_run_json(out_dir);
  j[key] = value;
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    out.close();
    if (!out) throw std::runtime_error(tmp + ": cannot write (disk full?): run.json kept as it was");
  }
  std::filesystem::rename(tmp, path);
}

nlohmann::ordered_json comparison_json(const wavegen::RecordComparison& c, const std::string& reference) {
  return {{"samples", c.samples},
          {"correlation", c.correlation},
          {"rms_error", c.rms_error},
          {"rms_error_over_std", c.relative_rms},
          {"willmott_skill", c.willmott_skill},
          {"lag", c.lag},
          {"Hm0_sph", c.Hm0_model},
          {"Hm0_" + reference, c.Hm0_reference},
          {"Hm0_error", c.Hm0_error()},
          {"Tp_sph", c.Tp_model},
          {"Tp_" + reference, c.Tp_reference},
          {"Tp_error", c.Tp_error()}};
}

}  // namespace sphflume::app
