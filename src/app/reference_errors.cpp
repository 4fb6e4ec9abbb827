// The [[reference]] comparisons of a finished run, kind by kind: a time series (a record from a file, or the
// paddle's wave by linear theory) against a gauge or sensor's series over a window; a shoaled height or the
// hydrostatic pressure against one number; measured points along the flume against the gauges' statistics
// interpolated between gauges; the first time a gauge or sensor passes a threshold against a measured arrival.
#include "app/reference_errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <variant>

#include <wavegen/record_comparison.hpp>
#include <wavegen/record_statistics.hpp>
#include <wavegen/reflection_analysis.hpp>
#include <wavegen/shoaling.hpp>
#include <wavegen/target_elevation.hpp>

#include "app/run_json.hpp"
#include "sphflume/io/number_table.hpp"

namespace sphflume::app {

double gauge_height(const nlohmann::ordered_json& g) {
  const double p = g.value("period_height", 0.0);
  return p > 0.0 ? p : g.value("wave_height", 0.0);
}

namespace {

using Json = nlohmann::ordered_json;
// A double NaN for json::value's default (NAN is a float: value() would return the number as a float).
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// y(x) linear between the samples (xs increasing); outside them NaN.
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty() || x < xs.front() || x > xs.back()) return NAN;
  const auto hi = std::upper_bound(xs.begin(), xs.end(), x);
  if (hi == xs.end()) return ys.back();
  const std::size_t j = static_cast<std::size_t>(hi - xs.begin());
  if (j == 0) return ys.front();
  const double w = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
  return (1.0 - w) * ys[j - 1] + w * ys[j];
}

double mean_of(const std::vector<double>& v) { return v.empty() ? 0.0 : wavegen::moments(v).mean; }

// The scene's gauge or sensor of that name (the loader checked that it is there).
template <class Named>
const Named& named(const std::vector<Named>& all, const std::string& name) {
  return *std::find_if(all.begin(), all.end(), [&](const Named& n) { return n.name == name; });
}

ReferenceError not_compared(const ReferenceScene& ref, const std::string& why) {
  return {ref.name, "reference " + ref.name + ": not compared: " + why, Json{{"compared", false}, {"why", why}}};
}

// The run's series of one gauges.csv column over [t0, t1], with the reference at the same times; samples where
// either is NaN (a dry gauge) are left out and counted.
struct Paired {
  std::vector<double> sph, ref;
  double t0 = 0.0, t1 = 0.0;
  int left_out = 0;
};
Paired pair_series(const NumberTable& csv, const std::string& column, double t0, double t1,
                   const std::function<double(double)>& reference) {
  const auto& t = csv.columns[column_index(csv, "t", "gauges.csv")];
  const auto& v = csv.columns[column_index(csv, column, "gauges.csv")];
  Paired p{{}, {}, t1, t0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 - 1e-9 || t[i] > t1 + 1e-9) continue;
    const double r = reference(t[i]);
    if (!std::isfinite(v[i]) || !std::isfinite(r)) {
      ++p.left_out;
      continue;
    }
    p.sph.push_back(v[i]);
    p.ref.push_back(r);
    p.t0 = std::min(p.t0, t[i]);
    p.t1 = std::max(p.t1, t[i]);
  }
  return p;
}

// A series against its reference: the record comparison, the means, and for an elevation the mean
// zero-crossing heights. The lag is sought within half the reference's mean zero-crossing period.
ReferenceError compare_series(const ReferenceScene& ref, const Paired& p, double dt, bool elevation) {
  if (p.sph.size() < 8)
    return not_compared(ref, std::to_string(p.sph.size()) + " samples in the window where both have a value: needs 8");
  const auto zc_ref = wavegen::zero_crossing(p.ref, dt), zc_sph = wavegen::zero_crossing(p.sph, dt);
  const double max_lag = zc_ref.Tz > 0.0 ? 0.5 * zc_ref.Tz : 0.25 * (p.t1 - p.t0);
  const wavegen::RecordComparison c = wavegen::compare_records(p.sph, p.ref, dt, max_lag);
  const double m_sph = mean_of(p.sph), m_ref = mean_of(p.ref);
  Json j{{"compared", true}, {"window", {p.t0, p.t1}}, {"left_out", p.left_out}};
  j.update(comparison_json(c, "reference"));
  j["mean_sph"] = m_sph;
  j["mean_reference"] = m_ref;
  j["mean_error"] = m_sph - m_ref;
  char line[320];
  if (elevation) {
    j["wave_height_sph"] = zc_sph.Hmean;
    j["wave_height_reference"] = zc_ref.Hmean;
    j["wave_height_error"] = zc_ref.Hmean > 0.0 ? zc_sph.Hmean / zc_ref.Hmean - 1.0 : NAN;
    std::snprintf(line, sizeof line,
                  "reference %s: t in [%.2f, %.2f] s: correlation %.3f, RMS error %.4f m (%.3f of its std), lag %+.3f s, "
                  "wave height %+.1f%%, Hm0 %+.1f%%, mean level %+.1f mm",
                  ref.name.c_str(), p.t0, p.t1, c.correlation, c.rms_error, c.relative_rms, c.lag,
                  100.0 * j["wave_height_error"].get<double>(), 100.0 * c.Hm0_error(), 1000.0 * (m_sph - m_ref));
  } else {
    std::snprintf(line, sizeof line,
                  "reference %s: t in [%.2f, %.2f] s: correlation %.3f, RMS error %.4g Pa (%.3f of its std), lag %+.3f s, "
                  "mean %+.4g Pa",
                  ref.name.c_str(), p.t0, p.t1, c.correlation, c.rms_error, c.relative_rms, c.lag, m_sph - m_ref);
  }
  return {ref.name, line, j};
}

const Json* gauge_stats(const Json& run, const std::string& name) {
  if (!run.contains("gauges") || !run["gauges"].contains(name)) return nullptr;
  return &run["gauges"][name];
}

ReferenceError shoaled_height(const Scene& s, const ReferenceScene& ref, const Json& run) {
  const Json* g = gauge_stats(run, ref.gauge);
  if (!g) return not_compared(ref, "run.json has no statistics of gauge " + ref.gauge);
  const auto& w = std::get<wavegen::RegularWave>(s.paddle->wave.wave);
  const double x = g->value("x", kNoValue), level = s.surface_level();
  const double d0 = level - s.tank.bed_z(0.0), d = level - s.tank.bed_z(x);
  const bool shuto = ref.kind == ReferenceKind::nonlinear_shoaling;
  const double gr = s.fluid.gravity, H = gauge_height(*g);
  const double Href = shuto ? wavegen::shuto_1974_shoaled_height(w.height, w.period, d0, d, gr)
                            : wavegen::linear_shoaled_height(w.height, w.period, d0, d, gr);
  const double mean = g->value("mean", kNoValue);
  Json j{{"compared", true}, {"x", x}, {"depth", d}, {"shoaling_coefficient", Href / w.height},
         {"height_sph", H}, {"height_reference", Href}, {"height_error", H / Href - 1.0}, {"mean_level", mean}};
  if (shuto) j["ursell_number"] = wavegen::shuto_ursell_number(Href, w.period, d, gr);
  char line[240];
  std::snprintf(line, sizeof line,
                "reference %s: height %.4f m against %.4f m by %s shoaling (%+.1f%%; depth %.3f m), mean level %+.1f mm",
                ref.name.c_str(), H, Href, shuto ? "Shuto's nonlinear" : "linear", 100.0 * (H / Href - 1.0), d,
                1000.0 * mean);
  return {ref.name, line, j};
}

ReferenceError hydrostatic(const Scene& s, const ReferenceScene& ref, const NumberTable& csv) {
  const auto& ps = named(s.pressure_sensors, ref.sensor);
  const double pref = s.fluid.rho0 * s.fluid.gravity * std::max(0.0, s.surface_level() - ps.z);
  const Paired p = pair_series(csv, "p_" + ref.sensor, ref.start, ref.end, [&](double) { return pref; });
  if (p.sph.size() < 2) return not_compared(ref, std::to_string(p.sph.size()) + " samples in the window: needs 2");
  double sq = 0.0;
  for (double v : p.sph) sq += (v - pref) * (v - pref);
  const double m = mean_of(p.sph), rms = std::sqrt(sq / static_cast<double>(p.sph.size()));
  const double rel = pref > 0.0 ? m / pref - 1.0 : NAN;
  Json j{{"compared", true}, {"window", {p.t0, p.t1}}, {"samples", p.sph.size()}, {"mean_sph", m},
         {"mean_reference", pref}, {"mean_error", rel}, {"rms_error", rms}, {"rms_error_over_reference", pref > 0.0 ? rms / pref : NAN}};
  char line[240];
  std::snprintf(line, sizeof line, "reference %s: mean pressure %.5g Pa against rho0 g (level - z) = %.5g Pa (%+.2f%%), RMS error %.4g Pa",
                ref.name.c_str(), m, pref, 100.0 * rel, rms);
  return {ref.name, line, j};
}

// Points along the flume: the gauges' values (by x) interpolated to each point between the first and the
// last gauge; the largest height measured and the largest at a gauge, each with its x.
ReferenceError points(const ReferenceScene& ref, const Json& run) {
  std::vector<std::pair<double, double>> by_x;
  if (run.contains("gauges"))
    for (const auto& [name, g] : run["gauges"].items())
      by_x.emplace_back(g.value("x", kNoValue), ref.quantity == PointsQuantity::height ? gauge_height(g) : g.value("mean", kNoValue));
  std::sort(by_x.begin(), by_x.end());
  std::vector<double> xs, vs;
  for (const auto& [x, v] : by_x) xs.push_back(x), vs.push_back(v);
  double sq = 0.0, worst = 0.0, worst_x = 0.0, lo = INFINITY, hi = -INFINITY;
  int n = 0;
  for (std::size_t i = 0; i < ref.at.size(); ++i) {
    const double v = interpolate(xs, vs, ref.at[i]);
    if (!std::isfinite(v)) continue;
    const double e = v - ref.value[i];
    sq += e * e;
    ++n;
    lo = std::min(lo, ref.at[i]), hi = std::max(hi, ref.at[i]);
    if (std::abs(e) > std::abs(worst)) worst = e, worst_x = ref.at[i];
  }
  if (n == 0) return not_compared(ref, "no point lies between two gauges");
  const double rms = std::sqrt(sq / n);
  Json j{{"compared", true}, {"points", n}, {"of", ref.at.size()}, {"x_range", {lo, hi}}, {"rms_error", rms}};
  if (ref.normal > 0.0) j["normal"] = ref.normal, j["rms_error_over_normal"] = rms / ref.normal;
  j["largest_error"] = {{"x", worst_x}, {"error", worst}};
  char line[320];
  int k = std::snprintf(line, sizeof line, "reference %s: %d of %zu points (x %.2f to %.2f m): RMS error %.4f m",
                        ref.name.c_str(), n, ref.at.size(), lo, hi, rms);
  if (ref.normal > 0.0)
    k += std::snprintf(line + k, sizeof line - static_cast<std::size_t>(k), " (%.3f of %.4f m)", rms / ref.normal, ref.normal);
  if (ref.quantity == PointsQuantity::height) {
    const auto r = std::max_element(ref.value.begin(), ref.value.end()) - ref.value.begin();
    const auto g = std::max_element(vs.begin(), vs.end()) - vs.begin();
    j["largest_reference"] = {{"x", ref.at[static_cast<std::size_t>(r)]}, {"height", ref.value[static_cast<std::size_t>(r)]}};
    j["largest_sph"] = {{"x", xs[static_cast<std::size_t>(g)]}, {"height", vs[static_cast<std::size_t>(g)]}};
    std::snprintf(line + k, sizeof line - static_cast<std::size_t>(k), "; largest %.4f m at x = %.2f m (measured %.4f m at %.2f m)",
                  vs[static_cast<std::size_t>(g)], xs[static_cast<std::size_t>(g)], ref.value[static_cast<std::size_t>(r)],
                  ref.at[static_cast<std::size_t>(r)]);
  }
  return {ref.name, line, j};
}

// The first crossing of the threshold from below in a gauges.csv column, interpolated between the two samples
// around it; the measured arrival is a laboratory's first sample past it, so the error carries up to one of its
// sampling intervals (said in docs/references.md).
ReferenceError arrival(const ReferenceScene& ref, const NumberTable& csv) {
  const std::string column = ref.gauge.empty() ? "p_" + ref.sensor : "eta_" + ref.gauge;
  const auto& t = csv.columns[column_index(csv, "t", "gauges.csv")];
  const auto& v = csv.columns[column_index(csv, column, "gauges.csv")];
  const char* unit = ref.gauge.empty() ? "Pa" : "m";
  double at = NAN;
  for (std::size_t i = 1; i < t.size() && std::isnan(at); ++i)
    if (std::isfinite(v[i - 1]) && std::isfinite(v[i]) && v[i - 1] < ref.threshold && v[i] >= ref.threshold)
      at = t[i - 1] + (ref.threshold - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1]);
  if (std::isnan(at)) {
    char why[160];
    std::snprintf(why, sizeof why, "%s never passes %.4g %s from below (the run ends at %.4g s)", column.c_str(),
                  ref.threshold, unit, t.empty() ? 0.0 : t.back());
    return not_compared(ref, why);
  }
  const double err = at - ref.arrival_time;
  const double rel = ref.arrival_time > 0.0 ? err / ref.arrival_time : NAN;
  Json j{{"compared", true}, {"threshold", ref.threshold}, {"arrival_sph", at}, {"arrival_reference", ref.arrival_time},
         {"arrival_error", err}, {"arrival_relative_error", rel}};
  char line[240];
  std::snprintf(line, sizeof line, "reference %s: %s passes %.4g %s at t = %.4f s against the measured %.4f s (%+.4f s, %+.1f%%)",
                ref.name.c_str(), column.c_str(), ref.threshold, unit, at, ref.arrival_time, err, 100.0 * rel);
  return {ref.name, line, j};
}

// A row of gauges split into incident and reflected waves over the window (a regular wave's cut to whole
// periods, so that its harmonics fall on bins); reflection_<name>.csv holds the two spectra.
ReferenceError reflection(const Scene& s, const ReferenceScene& ref, const NumberTable& csv, const std::string& out_dir) {
  const auto& t = csv.columns[column_index(csv, "t", "gauges.csv")];
  double t1 = ref.end;
  if (ref.period > 0.0) t1 = ref.start + std::floor((ref.end - ref.start) / ref.period + 1e-9) * ref.period;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= ref.start - 1e-9 && t[i] < t1 - 1e-9) rows.push_back(i);
  if (rows.size() < 8) return not_compared(ref, std::to_string(rows.size()) + " samples in the window: needs 8");
  std::vector<std::vector<double>> recs;
  std::vector<double> xs;
  for (const auto& name : ref.gauges) {
    const auto& v = csv.columns[column_index(csv, "eta_" + name, "gauges.csv")];
    std::vector<double> r;
    for (std::size_t i : rows) {
      if (!std::isfinite(v[i])) return not_compared(ref, "gauge " + name + " is dry at t = " + std::to_string(t[i]) + " s");
      r.push_back(v[i]);
    }
    recs.push_back(std::move(r));
    xs.push_back(named(s.gauges, name).x);
  }
  const double depth = s.surface_level() - s.tank.bed_z(xs.front());
  const auto a = wavegen::mansard_funke_1980(recs, xs, depth, s.gauge_settings.interval, ref.f_lo, ref.f_hi, s.fluid.gravity);
  if (a.bins_resolved == 0) return not_compared(ref, "no frequency in the band is resolved by the gauges' spacing");
  {
    std::FILE* f = std::fopen((std::filesystem::path(out_dir) / ("reflection_" + ref.name + ".csv")).c_str(), "w");
    if (f) {
      std::fprintf(f, "f,S_incident,S_reflected,resolved\n");
      for (std::size_t k = 0; k < a.f.size(); ++k)
        std::fprintf(f, "%.9g,%.9g,%.9g,%d\n", a.f[k], a.S_incident[k], a.S_reflected[k], a.resolved[k] ? 1 : 0);
      std::fclose(f);
    }
  }
  Json j{{"compared", true}, {"window", {t[rows.front()], t[rows.back()]}}, {"band", {ref.f_lo, ref.f_hi}},
         {"depth", depth}, {"bins_resolved", a.bins_resolved}, {"reflection_coefficient", a.Kr},
         {"Hm0_incident", a.Hm0_incident}, {"Hm0_reflected", a.Hm0_reflected}};
  if (ref.period > 0.0) j["height_incident"] = std::sqrt(8.0 * a.m0_incident), j["height_reflected"] = std::sqrt(8.0 * a.m0_reflected);
  char line[320];
  std::snprintf(line, sizeof line,
                "reference %s: reflection coefficient %.3f over %.3g-%.3g Hz (%d bins), Hm0 incident %.4f m, reflected %.4f m "
                "(reflection_%s.csv)",
                ref.name.c_str(), a.Kr, ref.f_lo, ref.f_hi, a.bins_resolved, a.Hm0_incident, a.Hm0_reflected, ref.name.c_str());
  return {ref.name, line, j};
}

}  // namespace

std::vector<ReferenceError> evaluate_references(const Scene& s, const std::string& out_dir) {
  std::vector<ReferenceError> out;
  if (s.references.empty()) return out;
  const Json run = read_run_json(out_dir);
  const auto csv_path = (std::filesystem::path(out_dir) / "gauges.csv").string();
  NumberTable csv;
  if (std::filesystem::exists(csv_path)) csv = read_number_table(csv_path, csv_path);
  const double dt = s.gauge_settings.interval;
  std::unique_ptr<wavegen::TargetElevation> target;
  if (s.paddle && !s.paddle->from_file) target = std::make_unique<wavegen::TargetElevation>(s.paddle->wave);
  for (const ReferenceScene& ref : s.references) {
    // all but the two that read run.json's gauge statistics read gauges.csv
    const bool series = ref.kind != ReferenceKind::linear_shoaling && ref.kind != ReferenceKind::nonlinear_shoaling &&
                        ref.kind != ReferenceKind::points;
    if (series && csv.rows() == 0) {
      out.push_back(not_compared(ref, "the run left no gauges.csv"));
      continue;
    }
    switch (ref.kind) {
      case ReferenceKind::record: {
        const std::string column = ref.gauge.empty() ? "p_" + ref.sensor : "eta_" + ref.gauge;
        const double t0 = std::max(ref.start, ref.at.front()), t1 = std::min(ref.end, ref.at.back());
        const Paired p = pair_series(csv, column, t0, t1, [&](double t) { return interpolate(ref.at, ref.value, t); });
        out.push_back(compare_series(ref, p, dt, !ref.gauge.empty()));
        break;
      }
      case ReferenceKind::linear_elevation: {
        const double x = named(s.gauges, ref.gauge).x;
        const Paired p = pair_series(csv, "eta_" + ref.gauge, ref.start, ref.end, [&](double t) { return (*target)(x, t); });
        out.push_back(compare_series(ref, p, dt, true));
        break;
      }
      case ReferenceKind::linear_shoaling:
      case ReferenceKind::nonlinear_shoaling: out.push_back(shoaled_height(s, ref, run)); break;
      case ReferenceKind::hydrostatic: out.push_back(hydrostatic(s, ref, csv)); break;
      case ReferenceKind::points: out.push_back(points(ref, run)); break;
      case ReferenceKind::reflection: out.push_back(reflection(s, ref, csv, out_dir)); break;
      case ReferenceKind::arrival: out.push_back(arrival(ref, csv)); break;
    }
  }
  Json refs = Json::object();
  for (const auto& e : out) refs[e.name] = e.json;
  amend_run_json(out_dir, "errors",
                 Json{{"wall_seconds", run.value("wall_seconds", 0.0)},
                      {"particle_steps_per_second", run.value("particle_steps_per_second", 0.0)},
                      {"particles", run.contains("particles") ? run["particles"].value("total", 0) : 0},
                      {"steps", run.value("steps", 0)},
                      {"references", refs}});
  return out;
}

}  // namespace sphflume::app
