// Integration: the wavegen paddle drives the SPH paddle particles, and the gauges see the wave arrive.
#include <cmath>

#include <gtest/gtest.h>
#include <wavegen/paddle_ode.hpp>

#include "sphflume/scene_loader.hpp"
#include "sphflume/simulation.hpp"
#include "app/wavegen_paddle.hpp"

namespace sphflume {
namespace {

TEST(PaddleCoupling, PaddleParticlesFollowTheCommandAndTheWaveArrivesAtTheGauges) {
  const auto ls = load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_regular_order1.toml",
                                  {"particles.dx=0.04", "time.end=4.0", "paddle.wave.ramp=1.5", "gauges.interval=0.02",
                                   "gauges.analysis_start=2", "gauges.analysis_end=4"});
  const Scene& s = ls.scene;
  // The reference motion: the same ideal paddle integrated on its own.
  wavegen::PaddleIntegrator reference(s.paddle->wave, s.paddle->spec);
  double worst = 0.0, max_x = 0.0;
  RunOptions opt;
  opt.progress = false;
  opt.make_paddle = [](const Scene& sc) -> std::unique_ptr<BoundaryMotion> {
    return std::make_unique<app::WavegenPaddle>(*sc.paddle);
  };
  double rest = 1e9;
  bool first = true;
  opt.on_step = [&](const Integrator& it) {
    const Particles& p = it.particles();
    double face = -1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::paddle) face = std::max(face, p.x[i]);
    if (first) { rest = face - it.paddle_state().x; first = false; }
    const double X = reference.advance_to(it.time()).X;
    worst = std::max(worst, std::abs(face - rest - X));
    max_x = std::max(max_x, std::abs(X));
  };
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.stability, "ok");
  EXPECT_GT(max_x, 0.005);          // the paddle did move
  EXPECT_LT(worst, 1e-6);          // and its particles with it (to the ODE tolerance)
  ASSERT_EQ(r.gauges.size(), 3u);
  // Statistics over [2, 4] s. g1 at 2 m: the wave (c_g about 1.6 m/s) has arrived; g3 at 8 m is still calm.
  EXPECT_GT(r.gauges[0].std, 0.002) << "no wave at g1";
  EXPECT_LT(r.gauges[2].std, 0.1 * r.gauges[0].std) << "g3 moved before the wave could reach it";
}

}  // namespace
}  // namespace sphflume
