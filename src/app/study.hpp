#pragma once
// `sphflume study`: every combination of the varied scene keys, one run each, and their table: the values,
// the run's cost (particles, steps, wall seconds, particle-steps/s) and every error metric of its references
// (run.json "errors", app/reference_errors.hpp), one row per run (study.csv, study.json). The runs themselves
// are study_command.cpp's.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sphflume::app {

// One --vary: a key as --set takes it and its values, in the order given.
struct StudyAxis {
  std::string key;
  std::vector<std::string> values;
};

// "key.path=v1,v2,...": throws SceneError naming the option for a missing key or value, an empty value, or a
// key varied twice.
std::vector<StudyAxis> parse_study_axes(const std::vector<std::string>& vary);

// One combination: its values (one per axis), its --set options and its folder under the study's.
struct StudyRun {
  std::vector<std::string> values;
  std::vector<std::string> sets;
  std::string folder;  // "key=value_key=value", characters other than letters, digits and . = - _ as '_'
};

// Every combination, the first axis varying slowest.
std::vector<StudyRun> study_runs(const std::vector<StudyAxis>& axes);

// A run's row: the varied values (numbers where they read as numbers), folder, status, particles, steps,
// simulated time, wall seconds, particle-steps/s, and each numeric metric of each reference as
// "<reference>.<metric>" (booleans and arrays left out). A run without run.json: status "not run".
nlohmann::ordered_json study_row(const std::vector<StudyAxis>& axes, const StudyRun& run, const nlohmann::ordered_json& run_json);

// study.csv: one row per run, the columns every row's keys in first-seen order; an absent value empty.
void write_study_csv(const std::string& path, const std::vector<nlohmann::ordered_json>& rows);

}  // namespace sphflume::app
