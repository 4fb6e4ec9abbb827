#pragma once
// Time-domain statistics of a surface elevation record.
#include <vector>

namespace sphflume::wavegen {

enum class Crossing { down, up };

struct ZeroCrossingStats {
  double H13 = 0;    // mean of the highest third of the waves [m]
  double Hmax = 0;   // [m]
  double Hmean = 0;  // [m]
  double Tz = 0;     // mean zero-crossing period [s]
  int n_waves = 0;
};
// Waves between successive zero down- (or up-) crossings of x - mean(x), crossing times by linear
// interpolation, H = max - min within the wave (IAHR 1989).
ZeroCrossingStats zero_crossing(const std::vector<double>& x, double dt, Crossing crossing = Crossing::down);

// Height of a regular wave of known period T: the mean over the record's whole periods (consecutive windows of
// round(T / dt) samples from the start) of max - min within each window. Unlike the zero-crossing height it
// is not lowered by secondary crests in the troughs (cnoidal and surf-zone waves) that add crossings.
// 0 for a record shorter than one period. Throws std::invalid_argument for T <= 0 or dt <= 0.
struct PeriodHeightStats {
  double H = 0;     // [m]
  int periods = 0;  // windows used
};
PeriodHeightStats period_height(const std::vector<double>& x, double dt, double period);

struct MomentStats {
  double mean = 0;
  double std = 0;       // population (1/n) standard deviation
  double skewness = 0;  // m3 / m2^1.5
  double kurtosis = 0;  // m4 / m2^2 (3 for a Gaussian; not the excess)
};
// Sample moments about the mean.
MomentStats moments(const std::vector<double>& x);

}  // namespace sphflume::wavegen
