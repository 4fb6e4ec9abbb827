#pragma once
// A regular wave's height shoaled from one still-water depth to a shallower one, by linear theory and by
// Shuto's (1974) nonlinear long-wave laws, and where it breaks by Weggel's (1972) breaker index.
//
// Linear theory conserves the energy flux E cg (no reflection, no dissipation; Burnside 1915):
// H sqrt(cg) is constant. It holds while the wave is near sinusoidal; at an Ursell number U = g H T^2 / d^2
// past about 30 the wave's crest sharpens and it grows faster than linear theory says (Hansen & Svendsen's
// (1979) measured heights on a 1:34 slope reach 1.2-1.6 times linear shoaling before they break).
// Shuto (1974), "Nonlinear long waves in a channel of variable section", Coastal Engineering in Japan 17,
// 1-12 (as quoted in Goda 2010, "Random Seas and Design of Maritime Structures", 3rd ed., chapter 3):
//   U < 30:       linear shoaling, H sqrt(cg) constant;
//   30 <= U < 50: H d^(2/7) constant;
//   U >= 50:      H d^(5/2) (sqrt(g H T^2 / d^2) - 2 sqrt 3) constant.
// The height is carried from law to law as the depth falls (shuto_1974_shoaled_height).

namespace sphflume::wavegen {

// The Ursell number U = g H T^2 / d^2 of Shuto's laws (a long wave's height over depth times its length
// squared over depth squared, with L ~ T sqrt(g d)).
double shuto_ursell_number(double height, double period, double depth, double g = 9.81);

// H sqrt(cg(d0) / cg(d)): the height H0 at depth d0 shoaled to depth d by linear theory (Burnside 1915).
double linear_shoaled_height(double H0, double period, double d0, double d, double g = 9.81);

// Shuto's third law's invariant H d^(5/2) (sqrt(g H T^2 / d^2) - 2 sqrt 3), for U >= 50.
double shuto_1974_third_invariant(double height, double period, double depth, double g = 9.81);

// The height H0 at depth d0 shoaled to depth d <= d0 by Shuto's (1974) three laws, each applied over the
// depths where the wave's own Ursell number puts it, in steps of 0.1% of the depth (the laws' switch
// points are then met to within that). Throws std::invalid_argument for non-positive inputs or d > d0.
double shuto_1974_shoaled_height(double H0, double period, double d0, double d, double g = 9.81);

// Weggel's (1972) breaker index gamma_b = H_b / d_b = b - a H_b / (g T^2) on a plane slope m (rise over run),
// with a = 43.8 (1 - exp(-19 m)) and b = 1.56 / (1 + exp(-19.5 m)) ("Maximum breaker height", J. Waterways,
// Harbors and Coastal Eng. Div. 98 (WW4), 529-548; as in the Coastal Engineering Manual II-4). Fitted to
// laboratory breakers for m up to 0.1.
double weggel_1972_breaker_index(double breaker_height, double period, double slope, double g = 9.81);

// Where the wave H0 at depth d0 (regular, period T) first reaches Weggel's index, shoaled by Shuto's laws
// over a plane slope m: the still-water depth d_b and the height H_b there. Throws std::invalid_argument for
// non-positive inputs, or when the wave reaches the index already at d0.
struct BreakerPoint {
  double depth = 0.0, height = 0.0;
};
BreakerPoint shuto_weggel_breaker_point(double H0, double period, double d0, double slope, double g = 9.81);

}  // namespace sphflume::wavegen
