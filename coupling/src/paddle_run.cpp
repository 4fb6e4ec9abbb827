#include "sphflume/coupling/paddle_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include <wavegen/target_elevation.hpp>

namespace sphflume::app {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_for_writing(const std::filesystem::path& p) {
  File f(std::fopen(p.string().c_str(), "w"));
  if (!f) throw std::runtime_error(p.string() + ": cannot write");
  return f;
}

void track(double v, double t, double& max, double& t_max) {
  if (std::abs(v) > max) max = std::abs(v), t_max = t;
}

}  // namespace

PaddleRunSummary run_paddle(const Scene& scene, const std::string& out_dir) {
  if (!scene.paddle) throw std::invalid_argument(scene.file + ": the scene has no [paddle] table");
  const PaddleScene& ps = *scene.paddle;
  std::filesystem::create_directories(out_dir);
  File motion = open_for_writing(std::filesystem::path(out_dir) / "paddle.csv");
  File target = open_for_writing(std::filesystem::path(out_dir) / "target.csv");
  std::fprintf(motion.get(), "t,X,U,A,X_cmd\n");
  std::fprintf(target.get(), "t,eta_paddle");
  for (const auto& g : scene.gauges) std::fprintf(target.get(), ",eta_%s", g.name.c_str());
  std::fprintf(target.get(), "\n");

  wavegen::PaddleIntegrator paddle(ps.wave, ps.spec);
  const wavegen::TargetElevation eta(ps.wave);
  PaddleRunSummary sum;
  sum.dt = ps.output_interval;
  // Times as i dt (not a running sum): the sampling stays exactly uniform for `sphflume spectrum`.
  const long n = static_cast<long>(std::floor(scene.time.end / sum.dt + 1e-9));
  for (long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * sum.dt;
    // No SPH, so no measured elevation: AWAS, if on, sees NaN and makes no correction.
    // A PaddleLimitError leaves here; the files close (and flush) on the way out.
    const wavegen::PaddleState s = paddle.advance_to(t);
    std::fprintf(motion.get(), "%.9g,%.9g,%.9g,%.9g,%.9g\n", t, s.X, s.U, s.A, s.X_cmd);
    std::fprintf(target.get(), "%.9g,%.9g", t, eta(0.0, t));
    for (const auto& g : scene.gauges) std::fprintf(target.get(), ",%.9g", eta(g.x, t));
    std::fprintf(target.get(), "\n");
    track(s.X, t, sum.max_X, sum.t_max_X);
    track(s.U, t, sum.max_U, sum.t_max_U);
    track(s.A, t, sum.max_A, sum.t_max_A);
    ++sum.samples;
  }
  sum.stats = paddle.stats();
  if (std::ferror(motion.get()) || std::ferror(target.get()))
    throw std::runtime_error(out_dir + ": writing paddle.csv or target.csv failed");
  return sum;
}

}  // namespace sphflume::app
