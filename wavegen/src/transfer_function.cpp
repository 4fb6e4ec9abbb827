#include <wavegen/transfer_function.hpp>

#include <cmath>

namespace sphflume::wavegen {

double piston_height_to_stroke(double kd) {
  if (kd > 300.0) return 2.0;
  // cosh 2kd - 1 = 2 sinh^2 kd avoids cancellation in shallow water.
  const double s = std::sinh(kd);
  return 4.0 * s * s / (std::sinh(2.0 * kd) + 2.0 * kd);
}

double flap_height_to_stroke(double kd) {
  if (kd > 300.0) return 2.0;
  // kd sinh kd - cosh kd + 1 by its series below 1e-2 (cancellation), exactly above.
  double bracket;
  if (kd < 1e-2) {
    const double x2 = kd * kd;
    bracket = x2 * (0.5 + x2 * (1.0 / 8.0 + x2 * (1.0 / 144.0 + x2 / 5760.0)));
  } else {
    bracket = kd * std::sinh(kd) - std::cosh(kd) + 1.0;
  }
  return 4.0 * std::sinh(kd) * bracket / (kd * (std::sinh(2.0 * kd) + 2.0 * kd));
}

}  // namespace sphflume::wavegen
