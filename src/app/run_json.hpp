#pragma once
// run.json after the run: what the app's analyses add to it (the record agreement, the reference errors),
// each as one top-level key, the file rewritten whole (to a temporary name, then renamed).
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <wavegen/record_comparison.hpp>

namespace sphflume::app {

// A run.json that does not parse (cut short by a kill or a full disk, or edited by hand).
struct RunJsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// out_dir/run.json as written by the run; an empty object when it is not there; RunJsonError naming the file
// when it does not parse.
nlohmann::ordered_json read_run_json(const std::string& out_dir);
// Sets `key` of out_dir/run.json to `value`; nothing when the file is not there.
void amend_run_json(const std::string& out_dir, const std::string& key, const nlohmann::ordered_json& value);

// A comparison of two records as run.json words it: samples, correlation, rms_error, rms_error_over_std,
// willmott_skill, lag, Hm0_sph, Hm0_<reference>, Hm0_error, Tp_sph, Tp_<reference>, Tp_error.
nlohmann::ordered_json comparison_json(const wavegen::RecordComparison& c, const std::string& reference);

}  // namespace sphflume::app
