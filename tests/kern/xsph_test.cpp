#include "sphflume/kern/xsph.hpp"

#include <gtest/gtest.h>

namespace sphflume {
namespace {

// Monaghan (1989): u^_i = u_i + eps sum_j (m_j / rho_ij) (u_j - u_i) W_ij, one pair by hand.
TEST(MonaghanXsph, OnePairByHand) {
  const double m = 0.4, rho_mean = 1000.0, W = 250.0, ui = 0.2, uj = 0.5;
  const double sum = monaghan_1989_xsph_pair(m * W / rho_mean, uj - ui);
  EXPECT_DOUBLE_EQ(sum, 0.1 * 0.3);
  EXPECT_DOUBLE_EQ(monaghan_1989_xsph_velocity(ui, 0.5, sum), 0.2 + 0.5 * 0.03);
  EXPECT_DOUBLE_EQ(monaghan_1989_xsph_velocity(ui, 0.0, sum), ui);  // epsilon 0: the particle moves with u
}

}  // namespace
}  // namespace sphflume
