#include "sphflume/solver/integrator.hpp"

#include <map>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "sphflume/solver/flume.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

// Taking particles out (stability.leaked = "remove"): the arrays shrink, the grid indexes the new arrays at
// once (gauges read it before the next step), and the step-start copies stay with their particles.
TEST(Integrator, RemovedParticlesLeaveTheArraysTheGridAndTheStepStart) {
  const Scene s = load_scene_text(R"(
[tank]
length = 0.6
height = 0.4
[fluid]
level = 0.2
[particles]
dx = 0.02
[time]
end = 0.1
)", "i.toml").scene;
  Integrator it(s, build_flume(s));
  for (int k = 0; k < 3; ++k) it.step();
  const Particles& P = it.particles();
  const std::size_t n = P.size();
  std::map<int, double> x0_of_id;
  for (std::size_t i = 0; i < n; ++i) x0_of_id[P.id[i]] = P.x0[i];
  std::vector<std::size_t> out;
  std::set<int> gone;
  for (std::size_t i = 0; i < n && out.size() < 3; i += 37)
    if (P.kind[i] == Kind::fluid) { out.push_back(i); gone.insert(P.id[i]); }
  ASSERT_EQ(out.size(), 3u);
  it.remove_particles(out);

  ASSERT_EQ(P.size(), n - 3);
  for (const auto* v : {&P.z, &P.u, &P.w, &P.rho, &P.x0, &P.rho0, &P.ax, &P.c}) EXPECT_EQ(v->size(), n - 3);
  EXPECT_EQ(P.kind.size(), n - 3);
  const NeighbourGrid& g = it.grid();
  EXPECT_EQ(g.cell_start.back(), n - 3);
  for (std::size_t i = 0; i < P.size(); ++i) {
    EXPECT_EQ(gone.count(P.id[i]), 0u);
    EXPECT_EQ(g.cell_of[i], g.cell_index(P.x[i], P.z[i]));
    if (i > 0) {
      EXPECT_LE(g.cell_of[i - 1], g.cell_of[i]);
    }
  }
  it.restore_step_start();
  for (std::size_t i = 0; i < P.size(); ++i) EXPECT_DOUBLE_EQ(P.x[i], x0_of_id.at(P.id[i])) << P.id[i];
  it.step();  // and the run goes on
  EXPECT_EQ(P.size(), n - 3);
}

}  // namespace
}  // namespace sphflume
