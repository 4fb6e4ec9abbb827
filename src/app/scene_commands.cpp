// The commands that read a scene or a record and run no SPH: check, errors, keys, paddle, spectrum.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/csv_table.hpp"
#include "app/record_analysis.hpp"
#include "app/reference_errors.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/coupling/paddle_run.hpp"
#include "sphflume/io/scene_key_text.hpp"
#include "sphflume/io/scene_report.hpp"
#include "sphflume/solver/flume.hpp"

namespace sphflume::app {

int check_command(const std::string& scene_path, const std::vector<std::string>& sets) {
  const auto ls = load_or_exit(scene_path, sets);
  std::cout << scene_report(ls.scene, build_flume(ls.scene), flume_sections());
  return 0;
}

int errors_command(const std::string& scene_path, const std::vector<std::string>& sets, const std::string& out_dir) {
  const auto ls = load_or_exit(scene_path, sets);
  if (!std::filesystem::exists(std::filesystem::path(out_dir) / "run.json"))
    throw SceneError(out_dir + ": no run.json: allowed the output directory of a finished run (sphflume run --out)");
  if (ls.scene.references.empty())
    throw SceneError(scene_path + ": no [[reference]] table: nothing to compare the run with (docs/references.md)");
  for (const auto& e : evaluate_references(ls.scene, out_dir)) std::cout << e.line << "\n";
  return 0;
}

// `sphflume keys [PREFIX] [--markdown]`: the scene key table, every key or those at and under PREFIX.
int keys_command(const std::string& prefix, bool markdown) {
  const auto table = scene_key_table(flume_sections());
  const auto keys = keys_under(table, prefix);
  if (keys.empty()) {
    std::string top;
    for (const auto& k : table)
      if (k.path.find_first_of(".[") == std::string_view::npos) top += (top.empty() ? "" : ", ") + std::string(k.path);
    throw SceneError("sphflume keys: no scene key is '" + prefix + "' or under it; the top-level keys: " + top);
  }
  std::cout << (markdown ? key_markdown(keys) : key_listing(keys));
  return 0;
}

namespace {
const char* method_name(wavegen::OdeMethod m) {
  return m == wavegen::OdeMethod::bdf ? "BDF" : "Adams";
}

}  // namespace

int paddle_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir) {
  const auto ls = load_or_exit(scene_path, sets);
  const Scene& s = ls.scene;
  if (!s.paddle)
    throw SceneError(s.file + ": no [paddle] table: `sphflume paddle` needs one (see docs/scene_paddle.md)");
  if (out_dir.empty()) out_dir = "out/" + s.name;
  try {
    const auto r = run_paddle(s, out_dir);
    const auto& st = r.stats;
    std::printf("%s: paddle motion, %zu samples every %g s over [0, %g] s\n"
                "max |X| %.6g m at t = %g s, max |U| %.6g m/s at t = %g s, max |A| %.6g m/s^2 at t = %g s\n"
                "CVODE %s: %ld steps, %ld rhs evaluations, %ld error test failures, %ld nonlinear iterations, "
                "%ld nonlinear convergence failures\noutputs in %s (paddle.csv, target.csv)\n",
                s.name.c_str(), r.samples, r.dt, s.time.end, r.max_X, r.t_max_X, r.max_U, r.t_max_U, r.max_A,
                r.t_max_A, method_name(st.method), st.steps, st.rhs_evals, st.error_test_failures,
                st.nonlinear_iterations, st.nonlinear_failures, std::filesystem::absolute(out_dir).string().c_str());
    if (s.paddle->spec.awas.enabled)
      std::cerr << "warning: paddle.awas.enabled: without SPH there is no measured elevation; the motion above has "
                   "no absorption correction\n";
    return 0;
  } catch (const wavegen::PaddleLimitError& e) {
    std::cerr << "error: " << s.file << ": " << e.what() << "\n(the motion up to there is in "
              << std::filesystem::absolute(out_dir).string() << ")\n";
    return 3;
  }
}

int spectrum_command(const std::string& file, const std::string& column, std::string out_dir, double segment,
                     double start) {
  const auto table = read_csv(file);
  const std::size_t c = table.column(column);
  const double dt = uniform_step(table, 1e-3);
  const auto& t = table.values.front();
  std::vector<double> x;
  for (std::size_t i = 0; i < table.rows(); ++i)
    if (t[i] >= t.front() + start - 1e-9 * dt) x.push_back(table.values[c][i]);
  RecordAnalysis a;
  try {
    a = analyse_record(x, dt, segment);
  } catch (const std::invalid_argument& e) {
    throw CsvError(file + ", column '" + column + "'" +
                   (start > 0.0 ? " from --start " + std::to_string(start) + " s" : "") + ": " + e.what());
  }
  if (out_dir.empty()) {
    const std::filesystem::path parent = std::filesystem::path(file).parent_path();
    out_dir = (parent.empty() ? std::filesystem::path(".") : parent).string();
  }
  std::filesystem::create_directories(out_dir);
  const auto out = std::filesystem::path(out_dir) / "spectrum.csv";
  write_spectrum_csv(a.spectrum, out.string());
  std::cout << analysis_json(a, file, column, start) << "\n";
  std::cerr << "spectrum in " << std::filesystem::absolute(out).string() << "\n";
  return 0;
}

}  // namespace sphflume::app
