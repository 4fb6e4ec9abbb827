// [paddle.wave] kind = "motion" or "record": the keys read into a FileWaveRequest (file_wave.hpp), whose errors
// are reported at the key's line in the scene.
#include <cmath>
#include <filesystem>

#include "paddle_section_parts.hpp"
#include "sphflume/coupling/file_wave.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {

wavegen::MeasuredMotion read_file_wave(SceneReader& r, const toml::table& w, bool record, const Scene& s,
                                       const wavegen::WaveInput& in, PaddleScene& ps) {
  const std::string kWave = "paddle.wave";
  FileWaveRequest q;
  const std::string name = r.string(w, kWave, "file");
  const auto dir = std::filesystem::path(r.file()).parent_path();
  q.file = (std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : dir / name).string();
  q.time_column = r.string(w, kWave, "time_column");
  q.column = r.string(w, kWave, "column", record ? "eta" : "X");
  q.scale = r.number(w, kWave, "scale");
  q.max_gap = r.number(w, kWave, "max_gap");
  if (record) {
    q.gauge_x = r.number(w, kWave, "gauge_x", {.hi = s.tank.length});
    q.f_lo = r.number(w, kWave, "f_min");
    q.f_hi = r.number(w, kWave, "f_max");
    q.taper = r.number(w, kWave, "taper");
    q.order = static_cast<int>(r.integer(w, kWave, "order"));
    q.subharmonic_cut = r.number(w, kWave, "subharmonic_cut");
    q.record_period = r.optional_number(w, kWave, "record_period").value_or(0.0);
    if (q.record_period > 0.0) {  // the fit's keys mean nothing for a record played once
      q.harmonics = static_cast<int>(r.integer(w, kWave, "harmonics"));
      q.period_search = r.number(w, kWave, "period_search");
    }
    q.duration = s.time.end;
    bool flat = true;
    for (int i = 0; i <= 100; ++i) flat &= std::abs(s.tank.bed_z(q.gauge_x * i / 100.0) - s.tank.bed_z(0.0)) < 1e-9;
    const double level = s.tank.bed_z(0.0) + in.depth;
    if (!flat) q.depth_at = [&s, level](double x) { return level - s.tank.bed_z(x); };
  } else {
    if (const toml::node* v = r.node(w, kWave, "velocity_column", KeyType::string)) {
      if (!v->is_string()) r.fail(v, "paddle.wave.velocity_column", "= " + node_text(*v) + ": expected a string");
      q.velocity_column = v->value<std::string>().value();
    }
    q.time_offset = r.optional_number(w, kWave, "time_offset");
  }
  PaddleFileWave fw;
  try {
    wavegen::MeasuredMotion m = record ? read_record_file(q, in, fw) : read_motion_file(q, in, fw);
    ps.from_file = std::move(fw);
    return m;
  } catch (const FileWaveError& e) {
    r.fail(node_at(r.root(), e.key()), e.key(), std::string("refused: ") + e.what());
  }
}

}  // namespace sphflume
