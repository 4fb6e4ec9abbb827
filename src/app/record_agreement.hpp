#pragma once
// After a run driven from a record ([paddle.wave] kind = "record"): the SPH elevation at the gauge where the
// record was measured against the record, over the span the gauge sees it.
#include <optional>
#include <string>
#include <vector>

#include <wavegen/record_comparison.hpp>

#include "sphflume/io/scene.hpp"

namespace sphflume::app {

struct RecordAgreement {
  std::string gauge;   // the scene's [[gauge]] at paddle.wave.gauge_x (driving_gauge, coupling/file_wave.hpp)
  double x = 0.0;      // [m]
  double t0 = 0.0, t1 = 0.0;  // the window compared [s]
  std::vector<double> t, record, sph;  // the series compared (record.csv), every gauges.interval
  wavegen::RecordComparison c;
};

// Reads out_dir/gauges.csv, compares the driving gauge with the record over [lead, lead + duration] (clipped to
// the run), writes out_dir/record.csv (t, eta_record, eta_sph) and adds "record" to out_dir/run.json. nullopt
// (and nothing written) for a scene not driven from a record, without a gauge there, or with under 3 record
// peak periods of overlap.
std::optional<RecordAgreement> compare_with_record(const Scene& s, const std::string& out_dir);

}  // namespace sphflume::app
