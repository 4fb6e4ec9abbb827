#pragma once
// The modified dynamic boundary (mDBC) of English, Dominguez, Vacondio, Crespo, Stansby, Lind, Chiapponi &
// Gomez-Gesteira (2022), Comput. Part. Mech. 9, 1-15: a wall particle's density is not integrated but taken
// each evaluation from the fluid at its ghost node, the wall particle mirrored through the wall surface into
// the water. At the ghost node g the density and its gradient come from a first-order consistent kernel
// interpolation (Liu & Liu 2006): each fluid neighbour f, with r = r_g - r_f, V_f = m / rho_f, W and
// grad_g W = F r (F = W'(r) / r), expands rho_f = rho_g - grad rho . r, and the sums
//   sum V_f W rho_f = m sum W,  sum V_f F r rho_f = m sum F r
// give three linear equations for (rho_g, -d rho/dx, -d rho/dz). The density has no memory: water that
// leaves and returns leaves the wall as it found it, where the integrated dynamic wall's density floor
// ratchets.
#include <algorithm>
#include <cmath>

namespace sphflume {

// The sums over a ghost node's fluid neighbours: the 3x3 matrix A (rows: W, F rx, F rz; columns: 1, rx, rz,
// each weighted by V_f) and the right-hand side m (W, F rx, F rz).
struct GhostNodeSums {
  double a[3][3] = {};
  double b[3] = {};
  double rho_max = -1e300;  // the neighbours' largest density bounds the interpolation

  // One fluid neighbour: its mass m and density rho_f, the kernel W and F = W'(r) / r at r, and r = r_g - r_f.
  void add(double m, double rho_f, double W, double F, double rx, double rz) {
    const double V = m / rho_f;
    const double row[3] = {W, F * rx, F * rz};
    const double col[3] = {1.0, rx, rz};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] += V * row[i] * col[j];
      b[i] += m * row[i];
    }
    rho_max = std::max(rho_max, rho_f);
  }
  bool empty() const { return !(a[0][0] > 0.0); }
};

// Below this |det A| the ghost node's neighbours do not determine a gradient (a node at the free surface or
// beside a dry wall); it then takes the Shepard mean, first row only. For a node with full support A is
// about diag(1, -1, -1) and |det A| about 1, and a node on a straight free surface, half its support filled,
// still far above the limit (tests/kern/mirrored_wall_density_test.cpp). 1e-3 is the 2-D limit English et
// al. use.
inline constexpr double kGhostDeterminantLimit = 1e-3;

// det A: its size says whether the node's neighbours determine a gradient.
inline double ghost_node_determinant(const GhostNodeSums& s) {
  const auto& a = s.a;
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) + a[0][1] * (a[1][2] * a[2][0] - a[1][0] * a[2][2]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

// The density at the ghost node: the first-order consistent interpolation (the first component of A^-1 b,
// by Cramer's rule), or the Shepard mean m sum W / sum V W where the matrix is near singular; `rest` (rho0)
// at a node with no fluid neighbour. The interpolation is kept at or under its neighbours' largest density:
// a node whose few neighbours lie to one side (a deep row's node near the surface of a shallow wedge) passes
// the determinant's limit with a fit that extrapolates far (to 1370 kg/m^3 on Hansen & Svendsen's slope,
// whose wall then threw the water off the bed). A fit under its neighbours' densities is let be: the node of
// a wall particle above the water extrapolates the surface's density under rho0, and that wall then pushes
// nothing, where the neighbours' least (rho0 and more) gave it the pressure of the water beside it and the
// still tank's surface fell 24 mm along the end walls.
inline double english_2022_ghost_density(const GhostNodeSums& s, double rest,
                                         double determinant_limit = kGhostDeterminantLimit) {
  if (s.empty()) return rest;
  const double det = ghost_node_determinant(s);
  if (!(std::abs(det) >= determinant_limit)) return s.b[0] / s.a[0][0];
  const auto& a = s.a;
  const double fit = (s.b[0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) +
                      s.b[1] * (a[0][2] * a[2][1] - a[0][1] * a[2][2]) +
                      s.b[2] * (a[0][1] * a[1][2] - a[0][2] * a[1][1])) / det;
  return std::min(fit, s.rho_max);
}

}  // namespace sphflume
