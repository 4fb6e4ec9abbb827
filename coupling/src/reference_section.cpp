// [[reference]]: the keys of each kind, read into Scene::references with their files; the checks that need
// the paddle's wave after the unknown-key pass. Each kind reads only its own keys, so that another kind's key
// is an unknown key listing what this kind takes.
#include "sphflume/coupling/reference_section.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <optional>
#include <type_traits>
#include <variant>

#include "sphflume/io/number_table.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/io/scene_reader.hpp"

namespace sphflume {
namespace {

using T = KeyType;

std::vector<SceneKey> all_reference_keys() {
  return {
      {.path = "reference", .type = T::tables, .absent = "none",
       .meaning = "what a gauge or pressure sensor is compared with after the run; the error metrics go to run.json "
                  "\"errors\" beside the wall time (docs/references.md)"},
      {.path = "reference[].kind", .type = T::choice,
       .options = {"record", "linear_elevation", "linear_shoaling", "nonlinear_shoaling", "hydrostatic", "points",
                   "reflection", "arrival"},
       .meaning = "record: a time series from a file at a gauge or sensor; linear_elevation: the paddle's wave by "
                  "linear theory over a flat bed at a gauge; linear_shoaling: the paddle's regular wave height "
                  "shoaled to a gauge's depth by linear theory; nonlinear_shoaling: the same by Shuto's (1974) laws, "
                  "which follow a wave past Ursell number 30 as it steepens toward breaking; hydrostatic: rho0 g "
                  "(level - z) at a sensor; points: measured heights "
                  "or mean levels along the flume against the gauges'; reflection: a row of gauges split into "
                  "incident and reflected waves (Mansard & Funke 1980); arrival: the first time a gauge's elevation "
                  "or a sensor's pressure passes a threshold, against a measured time (a surge front, an impact)"},
      {.path = "reference[].name", .type = T::string,
       .derived = "<gauge or sensor>_<kind>; points: <quantity>_points; reflection: reflection_<first gauge>",
       .rule = "unique among the references", .meaning = "its key under run.json \"errors\""},
      {.path = "reference[].gauge", .type = T::string,
       .rule = "a [[gauge]]'s name; a record or an arrival takes gauge or sensor", .meaning = "record, linear_elevation, linear_shoaling, nonlinear_shoaling, arrival: the gauge judged"},
      {.path = "reference[].sensor", .type = T::string,
       .rule = "a [[pressure_sensor]]'s name; a record or an arrival takes gauge or sensor", .meaning = "record, hydrostatic, arrival: the pressure sensor judged"},
      {.path = "reference[].file", .type = T::string,
       .rule = "a table (CSV with a header, or whitespace columns with or without one; # comments); finite, "
               "strictly increasing times (record) or x (points), each fault named by its line",
       .meaning = "record, points: the file, relative to the scene's folder"},
      {.path = "reference[].time_column", .type = T::string, .value = std::string_view("t"),
       .meaning = "record: the time column [s], by header name or 1-based number"},
      {.path = "reference[].x_column", .type = T::string, .value = std::string_view("1"),
       .meaning = "points: the x column [m], by header name or 1-based number"},
      {.path = "reference[].column", .type = T::string,
       .derived = "\"eta\" for a gauge's record, \"p\" for a sensor's, \"2\" for points",
       .meaning = "record: the elevation [m] or pressure [Pa] column; points: the value column [m]; a cell that is "
                  "NaN or empty is left out"},
      {.path = "reference[].quantity", .type = T::choice, .options = {"height", "mean_level"},
       .meaning = "points: wave heights (against each gauge's period height for a regular wave, else its mean "
                  "zero-crossing height) or mean levels, over the gauges' analysis window"},
      {.path = "reference[].scale", .value = 1.0, .range = positive(),
       .meaning = "record, points: multiplies the file's values into metres or pascals (0.01 for cm)"},
      {.path = "reference[].time_offset", .value = 0.0, .unit = "s",
       .meaning = "record: the run's time at the file's t = 0 (run t = file t + offset)"},
      {.path = "reference[].x_offset", .value = 0.0, .unit = "m",
       .meaning = "points: the tank's x at the file's x = 0 (x from a slope's toe: the toe's x)"},
      {.path = "reference[].normalise", .absent = "height: the offshore-most point's value; mean_level: none",
       .unit = "m", .range = positive(), .meaning = "points: the RMS error is also given over this (a reference height H0)"},
      {.path = "reference[].gauges", .type = T::array,
       .rule = "two or more [[gauge]] names, over a flat bed; spacings of 0.05-0.45 of a wavelength resolve a "
               "frequency (Goda & Suzuki 1976)",
       .meaning = "reflection: the row of gauges"},
      {.path = "reference[].f_lo", .derived = "half the paddle wave's (peak) frequency", .unit = "Hz", .range = positive(),
       .meaning = "reflection: the band's lower end"},
      {.path = "reference[].f_hi", .derived = "1.5 times a regular wave's frequency, twice a spectrum's peak frequency",
       .unit = "Hz", .range = positive(), .rule = "> f_lo", .meaning = "reflection: the band's upper end"},
      {.path = "reference[].threshold", .unit = "m or Pa", .rule = "required for an arrival",
       .meaning = "arrival: the elevation (gauge) or pressure (sensor) whose first crossing from below is the arrival; "
                  "the run's time is interpolated between the two samples around it"},
      {.path = "reference[].arrival_time", .unit = "s", .range = non_negative(), .rule = "required for an arrival",
       .meaning = "arrival: the measured arrival (the laboratory record's first sample past the threshold)"},
      {.path = "reference[].start", .derived = "gauges.analysis_start", .unit = "s", .range = non_negative(),
       .rule = "leaving nothing of the run: the gauges' window, with a warning",
       .meaning = "record, linear_elevation, hydrostatic, reflection: start of the window compared (a regular "
                  "wave's reflection: cut to whole periods)"},
      {.path = "reference[].end", .derived = "gauges.analysis_end", .unit = "s", .range = non_negative(),
       .rule = "> start; past time.end: time.end, with a warning", .meaning = "end of that window"},
  };
}

struct Entry {
  const toml::table& t;
  std::string at;  // "reference[i]"
};

// A named gauge or sensor: its name, or an error listing the names there are.
template <class Named>
std::string existing_name(SceneReader& r, const Entry& e, const std::string& key, const std::vector<Named>& named,
                          const std::string& table) {
  const std::string name = r.string(e.t, e.at, key);
  std::string names;
  for (const auto& n : named) {
    if (n.name == name) return name;
    names += (names.empty() ? "" : ", ") + n.name;
  }
  r.fail(e.t.get(key), e.at + "." + key,
         "= \"" + name + "\": allowed the name of a [[" + table + "]]" + (names.empty() ? " (the scene has none)" : ": " + names));
}

// The file's two columns, its rows in file order with their lines; times or x finite and strictly increasing.
void read_columns(SceneReader& r, const Entry& e, const std::string& first_key, const std::string& column,
                  double scale, double offset, ReferenceScene& ref) {
  const std::string name = r.string(e.t, e.at, "file");
  const auto dir = std::filesystem::path(r.file()).parent_path();
  ref.file = (std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : dir / name).string();
  const std::string first = r.string(e.t, e.at, first_key);
  try {
    const NumberTable tab = read_number_table(ref.file, ref.file);
    const auto& a = tab.columns[column_index(tab, first, e.at + "." + first_key)];
    const auto& v = tab.columns[column_index(tab, column, e.at + ".column")];
    for (std::size_t i = 0; i < tab.rows(); ++i) {
      const std::string line = ref.file + ":" + std::to_string(tab.lines[i]) + ": ";
      if (!std::isfinite(a[i])) throw TableError(line + "the " + first_key + " cell is not a number");
      if (!ref.at.empty() && !(a[i] + offset > ref.at.back()))
        throw TableError(line + fmt_num(a[i]) + " is not after the previous row's: allowed strictly increasing values");
      if (!std::isfinite(v[i])) continue;
      ref.at.push_back(a[i] + offset);
      ref.value.push_back(v[i] * scale);
    }
  } catch (const TableError& err) {
    r.fail(e.t.get("file"), e.at + ".file", "= \"" + name + "\": " + err.what());
  }
  if (ref.at.size() < 2)
    r.fail(e.t.get("file"), e.at + ".file", "= \"" + name + "\": " + std::to_string(ref.at.size()) +
                                                " rows with a value: allowed 2 or more");
}

// The window of a time-series comparison: [start, end]; one past a shorter run is clipped to it by the
// checks (check_references), as the gauges' analysis window is.
void read_window(SceneReader& r, const Entry& e, const Scene& s, ReferenceScene& ref) {
  ref.start = r.number(e.t, e.at, "start", {.def = s.gauge_settings.analysis_start});
  ref.end = r.number(e.t, e.at, "end", {.def = s.gauge_settings.analysis_end});
  if (!(ref.end > ref.start))
    r.fail(e.t.get("end") ? e.t.get("end") : &e.t, e.at + ".end",
           "= " + fmt_num(ref.end) + ": must exceed " + e.at + ".start = " + fmt_num(ref.start));
}

// The paddle wave's (peak) period: the default band of a reflection analysis is set from it.
double paddle_peak_period(const Scene& s) {
  if (!s.paddle) return 0.0;
  return std::visit([](const auto& w) -> double {
    using W = std::decay_t<decltype(w)>;
    if constexpr (std::is_same_v<W, wavegen::RegularWave>) return w.period;
    else if constexpr (std::is_same_v<W, wavegen::MeasuredMotion>) return w.peak_period;
    else return w.Tp;
  }, s.paddle->wave.wave);
}

// reflection: two or more named gauges, sorted by x, over a flat bed; the band and the window.
void read_reflection(SceneReader& r, const Entry& e, const Scene& s, ReferenceScene& ref) {
  const toml::node* n = r.node(e.t, e.at, "gauges", KeyType::array);
  const std::string key = e.at + ".gauges";
  if (!n) r.fail(&e.t, key, "is missing: an array of two or more [[gauge]] names is required");
  const auto* arr = n->as_array();
  if (!arr || arr->size() < 2) r.fail(n, key, "= " + node_text(*n) + ": allowed an array of two or more [[gauge]] names");
  std::vector<std::pair<double, std::string>> row;
  for (std::size_t k = 0; k < arr->size(); ++k) {
    const toml::node* g = arr->get(k);
    const auto it = g->is_string() ? std::find_if(s.gauges.begin(), s.gauges.end(),
                                                  [&](const GaugeScene& gs) { return gs.name == g->value<std::string>().value(); })
                                   : s.gauges.end();
    if (it == s.gauges.end())
      r.fail(g, key + "[" + std::to_string(k) + "]", "= " + node_text(*g) + ": allowed the name of a [[gauge]]");
    row.emplace_back(it->x, it->name);
  }
  std::sort(row.begin(), row.end());
  for (std::size_t k = 1; k < row.size(); ++k)
    if (row[k].first == row[k - 1].first) r.fail(n, key, "= " + node_text(*n) + ": gauges " + row[k - 1].second + " and " +
                                                              row[k].second + " stand at the same x: allowed gauges at different x");
  const double z0 = s.tank.bed_z(row.front().first);
  for (const auto& [x, name] : row)
    if (std::abs(s.tank.bed_z(x) - z0) > 1e-9)
      r.fail(n, key, "= " + node_text(*n) + ": the bed under gauge " + name + " (z = " + fmt_num(s.tank.bed_z(x)) +
                         ") differs from that under " + row.front().second + " (z = " + fmt_num(z0) +
                         "): allowed a row over a flat bed (one depth for the dispersion relation)");
  for (const auto& [x, name] : row) ref.gauges.push_back(name);
  const double Tp = paddle_peak_period(s);
  const bool regular = s.paddle && std::holds_alternative<wavegen::RegularWave>(s.paddle->wave.wave);
  const std::optional<double> lo_def = Tp > 0.0 ? std::optional<double>(0.5 / Tp) : std::nullopt;
  const std::optional<double> hi_def = Tp > 0.0 ? std::optional<double>((regular ? 1.5 : 2.0) / Tp) : std::nullopt;
  if (!lo_def && (!r.has(e.t, "f_lo") || !r.has(e.t, "f_hi")))
    r.fail(&e.t, key, "needs " + e.at + ".f_lo and .f_hi: the scene has no paddle wave to take the band from");
  // Without a paddle wave both are given (checked above): the defaults are then never taken.
  ref.f_lo = r.number(e.t, e.at, "f_lo", {.def = lo_def.value_or(0.0)});
  ref.f_hi = r.number(e.t, e.at, "f_hi", {.def = hi_def.value_or(0.0)});
  if (!(ref.f_hi > ref.f_lo))
    r.fail(e.t.get("f_hi") ? e.t.get("f_hi") : &e.t, e.at + ".f_hi", "= " + fmt_num(ref.f_hi) + ": must exceed " + e.at +
                                                                          ".f_lo = " + fmt_num(ref.f_lo));
  ref.period = regular ? Tp : 0.0;
  read_window(r, e, s, ref);
}

ReferenceScene read_reference(SceneReader& r, const Entry& e, const Scene& s) {
  ReferenceScene ref;
  ref.kind = r.choice(e.t, e.at, "kind",
                      {ReferenceKind::record, ReferenceKind::linear_elevation, ReferenceKind::linear_shoaling,
                       ReferenceKind::nonlinear_shoaling, ReferenceKind::hydrostatic, ReferenceKind::points,
                       ReferenceKind::reflection, ReferenceKind::arrival});
  const bool either = ref.kind == ReferenceKind::record || ref.kind == ReferenceKind::arrival;
  const bool by_gauge = ref.kind == ReferenceKind::linear_elevation || ref.kind == ReferenceKind::linear_shoaling ||
                        ref.kind == ReferenceKind::nonlinear_shoaling ||
                        (either && r.has(e.t, "gauge"));
  const bool by_sensor = ref.kind == ReferenceKind::hydrostatic || (either && !by_gauge);
  if (either && r.has(e.t, "gauge") && r.has(e.t, "sensor"))
    r.fail(e.t.get("sensor"), e.at + ".sensor", "conflicts with " + e.at + ".gauge: " +
                                                    std::string(ref.kind == ReferenceKind::record ? "a record" : "an arrival") +
                                                    " judges one of them");
  if (by_gauge) ref.gauge = existing_name(r, e, "gauge", s.gauges, "gauge");
  if (by_sensor) ref.sensor = existing_name(r, e, "sensor", s.pressure_sensors, "pressure_sensor");
  std::string kind_word;
  switch (ref.kind) {
    case ReferenceKind::record: {
      kind_word = "record";
      const std::string column = r.string(e.t, e.at, "column", by_gauge ? "eta" : "p");
      const double scale = r.number(e.t, e.at, "scale"), offset = r.number(e.t, e.at, "time_offset");
      read_columns(r, e, "time_column", column, scale, offset, ref);
      read_window(r, e, s, ref);
      break;
    }
    case ReferenceKind::linear_elevation: kind_word = "linear_elevation"; read_window(r, e, s, ref); break;
    case ReferenceKind::linear_shoaling: kind_word = "linear_shoaling"; break;
    case ReferenceKind::nonlinear_shoaling: kind_word = "nonlinear_shoaling"; break;
    case ReferenceKind::hydrostatic: kind_word = "hydrostatic"; read_window(r, e, s, ref); break;
    case ReferenceKind::reflection: kind_word = "reflection"; read_reflection(r, e, s, ref); break;
    case ReferenceKind::arrival:
      kind_word = "arrival";
      ref.threshold = r.number(e.t, e.at, "threshold");
      ref.arrival_time = r.number(e.t, e.at, "arrival_time");
      break;
    case ReferenceKind::points: {
      ref.quantity = r.choice(e.t, e.at, "quantity", {PointsQuantity::height, PointsQuantity::mean_level});
      kind_word = ref.quantity == PointsQuantity::height ? "height" : "mean_level";
      const std::string column = r.string(e.t, e.at, "column", "2");
      const double scale = r.number(e.t, e.at, "scale"), offset = r.number(e.t, e.at, "x_offset");
      read_columns(r, e, "x_column", column, scale, offset, ref);
      const auto normal = r.optional_number(e.t, e.at, "normalise");
      ref.normal = normal ? *normal : ref.quantity == PointsQuantity::height ? ref.value.front() : 0.0;
      break;
    }
  }
  const std::string target = !ref.gauge.empty() ? ref.gauge : !ref.sensor.empty() ? ref.sensor : "";
  const std::string derived = ref.kind == ReferenceKind::points       ? kind_word + "_points"
                              : ref.kind == ReferenceKind::reflection ? "reflection_" + ref.gauges.front()
                                                                      : target + "_" + kind_word;
  ref.name = r.string(e.t, e.at, "name", derived);
  return ref;
}

void read_references(SceneReader& r, Scene& s) {
  const toml::array* arr = r.tables(r.root(), "", "reference");
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const Entry e{*arr->get(i)->as_table(), "reference[" + std::to_string(i) + "]"};
    ReferenceScene ref = read_reference(r, e, s);
    for (std::size_t k = 0; k < s.references.size(); ++k)
      if (s.references[k].name == ref.name)
        r.fail(e.t.get("name") ? e.t.get("name") : &e.t, e.at + ".name",
               "= \"" + ref.name + "\": already the name of reference[" + std::to_string(k) +
                   "]: allowed a name unique among the references (give reference[].name)");
    s.references.push_back(std::move(ref));
  }
}

// The linear references are the paddle's wave: a regular one for the shoaled height, any generated wave
// (not one from a file) for the elevation, over a bed flat from the paddle to the gauge.
// Key `key` of the i-th [[reference]] in the file, or the table itself when the key is absent.
const toml::node* entry_node(const SceneReader& r, std::size_t i, const std::string& key) {
  const toml::table& entry = *r.root()["reference"][i].as_table();
  return entry.get(key) ? entry.get(key) : &entry;
}

// A gauge the reader found by name (existing_name checked it is there).
const GaugeScene& gauge_named(const Scene& s, const std::string& name) {
  return *std::find_if(s.gauges.begin(), s.gauges.end(), [&](const GaugeScene& gs) { return gs.name == name; });
}

// A window past the run's end: clipped to it, or the gauges' window when nothing of it is left.
void clip_window(const SceneReader& r, const Scene& s, std::size_t i, ReferenceScene& ref,
                 std::vector<std::string>& warnings) {
  const std::string at = "reference[" + std::to_string(i) + "]";
  const double end = s.time.end;
  if (ref.end > end) {
    warnings.push_back(r.where(entry_node(r, i, "end")) + ": key '" + at + ".end' = " + fmt_num(ref.end) +
                       " lies past time.end = " + fmt_num(end) + ": the comparison ends at " + fmt_num(end));
    ref.end = end;
  }
  if (ref.start >= ref.end) {
    warnings.push_back(r.where(entry_node(r, i, "start")) + ": key '" + at + ".start' = " + fmt_num(ref.start) +
                       " leaves nothing of the run: the comparison takes the gauges' window [" +
                       fmt_num(s.gauge_settings.analysis_start) + ", " + fmt_num(s.gauge_settings.analysis_end) + "]");
    ref.start = s.gauge_settings.analysis_start;
    ref.end = s.gauge_settings.analysis_end;
  }
}

void check_references(const SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  for (std::size_t i = 0; i < s.references.size(); ++i) {
    ReferenceScene& ref = s.references[i];
    const std::string at = "reference[" + std::to_string(i) + "]";
    if (ref.end > 0.0) clip_window(r, s, i, ref, warnings);
    const toml::node* kind = entry_node(r, i, "kind");
    const bool shoaling = ref.kind == ReferenceKind::linear_shoaling || ref.kind == ReferenceKind::nonlinear_shoaling;
    const bool linear = ref.kind == ReferenceKind::linear_elevation || shoaling;
    if (linear && (!s.paddle || s.paddle->from_file))
      r.fail(kind, at + ".kind", "= " + node_text(*kind) + ": needs a paddle whose [paddle.wave] is generated "
                                                          "(regular, jonswap or pierson_moskowitz), not read from a file");
    if (shoaling && !std::holds_alternative<wavegen::RegularWave>(s.paddle->wave.wave))
      r.fail(kind, at + ".kind", "= " + node_text(*kind) + ": needs [paddle.wave] kind = \"regular\"");
    // Linear theory and the reflection analysis need water under the gauge at rest (a wavenumber).
    const std::vector<std::string> need_water = linear ? std::vector<std::string>{ref.gauge} : ref.gauges;
    for (const auto& name : need_water) {
      const GaugeScene& g = gauge_named(s, name);
      const double depth = s.surface_level() - s.tank.bed_z(g.x);
      if (!(depth > 0.0))
        r.fail(kind, at + ".kind", "= " + node_text(*kind) + ": gauge " + name + " (x = " + fmt_num(g.x) +
                                       " m) stands where the bed is above the still water (depth " + fmt_num(depth) +
                                       " m): allowed a gauge in water at rest");
    }
    if (ref.kind == ReferenceKind::linear_elevation) {
      const GaugeScene& g = gauge_named(s, ref.gauge);
      const double z0 = s.tank.bed_z(0.0);
      std::vector<double> xs{g.x};
      for (const auto& b : s.tank.bed)
        if (b.x > 0.0 && b.x < g.x) xs.push_back(b.x);
      for (double x : xs)
        if (std::abs(s.tank.bed_z(x) - z0) > 1e-9)
          r.fail(kind, at + ".kind", "= \"linear_elevation\": the bed between the paddle and gauge " + ref.gauge +
                                         " (x = " + fmt_num(g.x) + " m) is not flat (z = " + fmt_num(s.tank.bed_z(x)) +
                                         " at x = " + fmt_num(x) + " m): allowed a flat bed there (linear_shoaling takes a slope)");
    }
    // Shuto's laws carry the height as the depth falls: a bed that deepens on the way (a bar's lee) is outside them.
    if (ref.kind == ReferenceKind::nonlinear_shoaling) {
      const GaugeScene& g = gauge_named(s, ref.gauge);
      double highest = s.tank.bed_z(0.0);
      for (const auto& b : s.tank.bed) {
        if (!(b.x > 0.0 && b.x < g.x)) continue;
        if (s.tank.bed_z(b.x) < highest - 1e-9)
          r.fail(kind, at + ".kind", "= \"nonlinear_shoaling\": the bed between the paddle and gauge " + ref.gauge +
                                         " (x = " + fmt_num(g.x) + " m) deepens at x = " + fmt_num(b.x) +
                                         " m (z = " + fmt_num(s.tank.bed_z(b.x)) +
                                         "): allowed a bed that does not fall from the paddle to the gauge");
        highest = std::max(highest, s.tank.bed_z(b.x));
      }
    }
    if (ref.kind == ReferenceKind::points) {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& g : s.gauges) lo = std::min(lo, g.x), hi = std::max(hi, g.x);
      const auto inside = std::count_if(ref.at.begin(), ref.at.end(), [&](double x) { return x >= lo && x <= hi; });
      if (s.gauges.size() < 2 || inside == 0)
        warnings.push_back(r.where(entry_node(r, i, "file")) + ": " + at + " (" + ref.name + "): none of its " +
                           std::to_string(ref.at.size()) + " points lies between two gauges (they span x = " +
                           fmt_num(ref.at.front()) + " to " + fmt_num(ref.at.back()) + " m): nothing to compare");
    }
  }
}

std::string reference_report(const Scene& s) {
  std::string out;
  for (const auto& ref : s.references) {
    std::string target = !ref.gauge.empty() ? "gauge " + ref.gauge : !ref.sensor.empty() ? "sensor " + ref.sensor : "the gauges";
    if (ref.kind == ReferenceKind::reflection) {
      target = "incident and reflected waves at";
      for (const auto& g : ref.gauges) target += " " + g;
    }
    out += "reference        " + ref.name + ": " + target +
           (ref.file.empty() ? "" : " against " + ref.file + " (" + std::to_string(ref.at.size()) + " rows)") + "\n";
  }
  return out;
}

}  // namespace

std::span<const SceneKey> reference_keys() {
  static const std::vector<SceneKey> keys = all_reference_keys();
  return keys;
}

const SceneSection& reference_section() {
  static const SceneSection section{reference_keys(), read_references, check_references, reference_report};
  return section;
}

}  // namespace sphflume
