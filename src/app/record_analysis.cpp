#include "app/record_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace sphflume::app {

namespace {
// The FFT and the zero-crossing count both need a few samples; below 16 no parameter means anything.
constexpr int min_samples = 16;
}  // namespace

RecordAnalysis analyse_record(const std::vector<double>& x, double dt, double segment_seconds) {
  const int n = static_cast<int>(x.size());
  if (n < min_samples)
    throw std::invalid_argument("the record has " + std::to_string(n) + " samples: at least " +
                                std::to_string(min_samples) + " are needed");
  RecordAnalysis a;
  a.samples = x.size();
  a.dt = dt;
  a.duration = n * dt;
  a.segment_samples = segment_seconds > 0.0 ? static_cast<int>(std::lround(segment_seconds / dt)) : n;
  if (a.segment_samples < min_samples || a.segment_samples > n) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "--segment %g s is %d samples: allowed [%g, %g] s (%d samples to the record length)",
                  segment_seconds, a.segment_samples, min_samples * dt, n * dt, min_samples);
    throw std::invalid_argument(buf);
  }
  a.spectrum = wavegen::welch(x, dt, a.segment_samples, 0.5);
  a.spectral = wavegen::spectral_stats(a.spectrum);
  a.crossing = wavegen::zero_crossing(x, dt, wavegen::Crossing::down);
  a.moments = wavegen::moments(x);
  return a;
}

std::string analysis_json(const RecordAnalysis& a, const std::string& file, const std::string& column,
                          double start) {
  // A flat record has no peak or period, a record without a crossing no wave: null, not a made-up number.
  auto v = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); };
  const bool has_energy = a.spectral.m0 > 0.0, has_waves = a.crossing.n_waves > 0;
  auto period = [&](double x, bool defined) { return defined ? v(x) : nlohmann::ordered_json(nullptr); };
  nlohmann::ordered_json j;
  j["file"] = file;
  j["column"] = column;
  j["start"] = start;
  j["samples"] = a.samples;
  j["dt"] = a.dt;
  j["duration"] = a.duration;
  j["segment"] = a.segment_samples * a.dt;
  j["segments"] = a.spectrum.segments;
  j["df"] = a.spectrum.df;
  j["Hm0"] = v(a.spectral.Hm0);
  j["Tp"] = period(a.spectral.Tp, has_energy);
  j["Tm01"] = period(a.spectral.Tm01, has_energy);
  j["Tm02"] = period(a.spectral.Tm02, has_energy);
  j["Tm_10"] = period(a.spectral.Tm_10, has_energy);
  j["m0"] = v(a.spectral.m0);
  j["mean"] = v(a.moments.mean);
  j["std"] = v(a.moments.std);
  j["skewness"] = v(a.moments.skewness);
  j["kurtosis"] = v(a.moments.kurtosis);
  j["H13"] = v(a.crossing.H13);
  j["Hmax"] = v(a.crossing.Hmax);
  j["Hmean"] = v(a.crossing.Hmean);
  j["Tz"] = period(a.crossing.Tz, has_waves);
  j["n_waves"] = a.crossing.n_waves;
  return j.dump(2);
}

void write_spectrum_csv(const wavegen::SpectrumEstimate& s, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the spectrum");
  std::fprintf(f, "f,S\n");
  for (std::size_t k = 0; k < s.S.size(); ++k) std::fprintf(f, "%.9g,%.9g\n", s.f[k], s.S[k]);
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace sphflume::app
