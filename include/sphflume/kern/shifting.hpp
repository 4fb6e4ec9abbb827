#pragma once
// Particle shifting, per particle and per pair: the Fickian shift of Lind et al. (2012), J. Comput. Phys.
// 231, 1499, with the velocity-scaled diffusion coefficient of Skillen et al. (2013), Comput. Methods Appl.
// Mech. Engrg. 265, 163, and the sums a shift is made from. The loop that gathers them is the rates pass
// (solver/pair_loop.hpp); the shift itself is solver/shifting.hpp.
#include <cmath>

namespace sphflume {

// D = A h |u| dt (Skillen et al. 2013): the shift is delta r = -D grad C.
inline double skillen_2013_shifting_diffusivity(double A, double h, double speed, double dt) { return A * h * speed * dt; }

// 1 + R (W_ij / W(dx))^n with R = 0.2, n = 4 (Lind et al. 2012, after Monaghan's 2000 tensile correction):
// weights close pairs more so that shifting also breaks up clumps.
inline double lind_2012_tensile_weight(double W, double W_dx) {
  const double q = W / W_dx;
  return 1.0 + 0.2 * (q * q) * (q * q);
}

// The velocity change of a Taylor step delta r . grad u with the renormalised gradient G L^-1 (Bonet & Lok
// 1999, Comput. Methods Appl. Mech. Engrg. 180, 97; G_ab = sum_j V_j (u_j - u_i)_a d_b W,
// L = sum_j V_j (r_j - r_i) (x) grad W, symmetric): exact for a linear field. Where L is near singular
// (det < 1/4: a particle with few neighbours) no correction.
inline void bonet_lok_1999_taylor_step(double sx, double sz, double gux, double guz, double gwx, double gwz,
                                       double lxx, double lxz, double lzz, double& du, double& dw) {
  du = dw = 0.0;
  const double det = lxx * lzz - lxz * lxz;
  if (!(det > 0.25)) return;
  // (G L^-1) . s with L^-1 = [lzz -lxz; -lxz lxx] / det
  const double tx = (lzz * sx - lxz * sz) / det, tz = (-lxz * sx + lxx * sz) / det;
  du = gux * tx + guz * tz;
  dw = gwx * tx + gwz * tz;
}

// delta r without its component along the unit normal (nx, nz).
inline void remove_normal_part(double& sx, double& sz, double nx, double nz) {
  const double sn = sx * nx + sz * nz;
  sx -= sn * nx;
  sz -= sn * nz;
}

// A particle's shifting sums, with grad_i W_ij = F r_ij and V_j = m / rho_j:
//   grad C_i = sum_j V_j w_ij grad_i W_ij (w_ij the tensile weight), div r_i = -sum_j V_j r_ij . grad_i W_ij,
//   grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij, and L_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij less its zz
//   entry (L_zz = div r - L_xx), which renormalises grad u (Bonet & Lok 1999).
struct ShiftSum {
  double gx = 0.0, gz = 0.0, div = 0.0;                // grad C, div r
  double udx = 0.0, udz = 0.0, wdx = 0.0, wdz = 0.0;   // grad u
  double lxx = 0.0, lxz = 0.0;                         // L

  // this += v s, field by field
  void add_scaled(const ShiftSum& s, double v) {
    gx += v * s.gx; gz += v * s.gz; div += v * s.div;
    udx += v * s.udx; udz += v * s.udz; wdx += v * s.wdx; wdz += v * s.wdz;
    lxx += v * s.lxx; lxz += v * s.lxz;
  }
  // v s, field by field
  ShiftSum scaled(double v) const { return {v * gx, v * gz, v * div, v * udx, v * udz, v * wdx, v * wdz, v * lxx, v * lxz}; }
  // The same pair seen from j: r_ji = -r_ij and grad_j W_ji = -grad_i W_ij flip the concentration gradient; the
  // other sums take the product of two flipped factors.
  ShiftSum seen_from_j() const { return {-gx, -gz, div, udx, udz, wdx, wdz, lxx, lxz}; }
};

// One pair's term of i's shifting sums per unit volume of j (the sums take it times V_j; j's take
// seen_from_j() times V_i), from the kernel W and F = dW/dr / r of the pair, r_ij = (dx, dz) and u_ij.
[[gnu::always_inline]] inline ShiftSum shift_pair_term(double W, double W_dx, double F, double dx, double dz, double r2,
                                                       double duij, double dwij) {
  const double t = lind_2012_tensile_weight(W, W_dx) * F;
  return {t * dx, t * dz, -(F * r2), -duij * F * dx, -duij * F * dz, -dwij * F * dx, -dwij * F * dz,
          -(F * dx * dx), -(F * dx * dz)};
}

}  // namespace sphflume
