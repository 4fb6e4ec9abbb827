#pragma once
// `sphflume spectrum`: the wave parameters of one uniformly sampled record (spectral, zero-crossing and
// moment statistics), the JSON it prints and the spectrum.csv it writes.
#include <cstddef>
#include <string>
#include <vector>

#include <wavegen/record_statistics.hpp>
#include <wavegen/spectral_analysis.hpp>

namespace sphflume::app {

struct RecordAnalysis {
  std::size_t samples = 0;
  double dt = 0.0;            // [s]
  double duration = 0.0;      // samples * dt [s]
  int segment_samples = 0;    // Welch segment length
  wavegen::SpectrumEstimate spectrum;
  wavegen::SpectralStats spectral;
  wavegen::ZeroCrossingStats crossing;  // zero down-crossing
  wavegen::MomentStats moments;
};

// Welch estimate with Hann-windowed segments of `segment_seconds` overlapping by half; 0 = one segment, the
// whole record (a Hann-windowed periodogram: the finest frequency step a short SPH record allows).
// Throws std::invalid_argument (naming --segment) when the segment does not fit the record.
RecordAnalysis analyse_record(const std::vector<double>& x, double dt, double segment_seconds = 0.0);

// The analysis as JSON: Hm0, Tp, Tm01, Tm02, Tm_10, m0, std, mean, skewness, kurtosis, H13, Hmax, Hmean, Tz,
// n_waves and the record's samples, dt, duration, segment, segments, df; `source` names file and column.
std::string analysis_json(const RecordAnalysis& a, const std::string& file, const std::string& column,
                          double start);

// f, S columns [Hz, unit^2/Hz].
void write_spectrum_csv(const wavegen::SpectrumEstimate& s, const std::string& path);

}  // namespace sphflume::app
