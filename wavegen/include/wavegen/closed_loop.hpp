#pragma once
// One step of the closed-loop correction a laboratory makes to reproduce a target series at a gauge: the paddle's
// spectrum corrected by the complex ratio of the target to what the tank made, band by band.
#include <vector>

#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

struct LoopCorrection {
  double f_lo = 0.0, f_hi = 0.0;  // the band corrected [Hz]; outside it the motion is left as it is
  double band_width = 0.05;       // width of the frequency bands the ratio is estimated over [Hz]
  double gain_limit = 2.0;        // the ratio's magnitude is held within [1 / gain_limit, gain_limit]
  // Under-relaxation r in (0, 1]: R applied as |R|^r exp(i r arg R), a fraction r of the correction in the log
  // of the transfer. 1: the whole correction (a linear tank is then right after one step); below 1 for a tank
  // whose response is not linear in the stroke, which a whole correction overshoots.
  double relaxation = 1.0;
};

struct CorrectionReport {
  std::vector<double> f, gain, phase;  // per band: centre [Hz], |R|, arg R [rad] as applied (limited, relaxed)
  int clipped = 0;                     // bands whose gain reached the limit
};

// R_b = sum_b T_k conj(M_k) / sum_b |M_k|^2 over each band b of the measured (M) and target (T) records' FFT
// bins (least squares: the band's transfer from what the tank made to what it should have made; bands with under
// 1e-3 of the strongest band's measured power are skipped and their neighbours' ratio stands in), both records
// sampled at dt on one time base and Hann-windowed; R interpolated linearly in f between band centres, 1 outside
// [f_lo, f_hi]; the motion's displacement multiplied by R in the frequency domain (its FFT over the motion's own
// samples, uniformly spaced) and its velocity made again as the spectral derivative. Returns the new motion
// (t, X, U; peak_period, height and f_top left to describe_motion).
MeasuredMotion corrected_motion(const MeasuredMotion& motion, const std::vector<double>& measured,
                                const std::vector<double>& target, double dt, const LoopCorrection& spec,
                                CorrectionReport* report = nullptr);

}  // namespace sphflume::wavegen
