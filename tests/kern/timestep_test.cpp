#include "sphflume/kern/timestep.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(MonaghanKosTimeStep, HandComputed) {
  // h = 0.03, |f| = 9.81: sqrt(0.03/9.81) = 0.0553001...; c = 25, max mu = 0.5: 0.03/25.5 = 0.00117647
  EXPECT_NEAR(dt_force(0.03, 9.81), std::sqrt(0.03 / 9.81), 1e-15);
  EXPECT_NEAR(dt_courant_viscous(0.03, 25.0, 0.5), 0.03 / 25.5, 1e-15);
  EXPECT_NEAR(monaghan_kos_1999_dt(0.2, dt_force(0.03, 9.81), dt_courant_viscous(0.03, 25.0, 0.5)), 0.2 * 0.03 / 25.5, 1e-15);
}

TEST(MonaghanKosTimeStep, ForceConditionGoverns) {
  // A violent force: sqrt(0.01/1e5) = 3.16e-4 < 0.01/10 = 1e-3
  EXPECT_NEAR(monaghan_kos_1999_dt(0.3, dt_force(0.01, 1e5), dt_courant_viscous(0.01, 10.0, 0.0)), 0.3 * std::sqrt(1e-7), 1e-15);
}

TEST(MonaghanKosTimeStep, NoForceNoLimit) { EXPECT_TRUE(std::isinf(dt_force(0.01, 0.0))); }

}  // namespace
}  // namespace sphflume
