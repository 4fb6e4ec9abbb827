#pragma once
// How well a modelled elevation record reproduces a reference one at the same gauge: the agreement a coupled
// run reports at its driving gauge.
#include <vector>

namespace sphflume::wavegen {

struct RecordComparison {
  int samples = 0;
  double correlation = 0.0;     // Pearson's r
  double rms_error = 0.0;       // RMS(model - reference) [m]
  double relative_rms = 0.0;    // rms_error / std(reference)
  double willmott_skill = 0.0;  // d = 1 - sum (m - r)^2 / sum (|m - mean r| + |r - mean r|)^2 (Willmott 1981)
  double lag = 0.0;             // [s] by which the model lags the reference: the cross-correlation's peak
                                // within +-max_lag, refined by the parabola through it and its neighbours
  double Hm0_model = 0.0, Hm0_reference = 0.0;  // 4 std (IAHR 1989) [m]
  double Tp_model = 0.0, Tp_reference = 0.0;    // smoothed periodogram peaks (+-0.05 Hz) [s]
  double Hm0_error() const { return Hm0_model / Hm0_reference - 1.0; }  // relative
  double Tp_error() const { return Tp_model / Tp_reference - 1.0; }
};

// model and reference: the same number of samples, uniformly spaced by dt, on one time base. Throws
// std::invalid_argument for unequal or fewer than 8 samples, or dt <= 0.
RecordComparison compare_records(const std::vector<double>& model, const std::vector<double>& reference, double dt,
                                 double max_lag);

}  // namespace sphflume::wavegen
