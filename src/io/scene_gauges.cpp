// What a run measures and where the tank absorbs: [[gauge]], [[pressure_sensor]], [gauges], [damping].
#include <algorithm>
#include <cmath>
#include <map>

#include "scene_core_sections.hpp"

namespace sphflume {
namespace {

// A CSV column suffix: a non-empty word of letters, digits, '_' and '-'.
bool plain_word(const std::string& w) {
  return !w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") == std::string::npos;
}

// The [[key]] tables, each with a `name` that becomes a CSV column suffix: a plain word, unique among them.
struct NamedTable {
  const toml::table* table;
  std::string at;  // "key[i]"
  std::string name;
  const toml::node* name_node;
};
std::vector<NamedTable> named_tables(SceneReader& r, const std::string& key, const std::string& what) {
  std::vector<NamedTable> out;
  const toml::array* arr = r.tables(r.root(), "", key);
  if (!arr) return out;
  std::map<std::string, const toml::node*> seen;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    NamedTable t{arr->get(i)->as_table(), key + "[" + std::to_string(i) + "]", "", nullptr};
    t.name = r.string(*t.table, t.at, "name");
    t.name_node = t.table->get("name");
    if (!plain_word(t.name))
      r.fail(t.name_node, t.at + ".name", "= " + node_text(*t.name_node) + ": allowed a non-empty word of letters, digits, '_' and '-'");
    if (auto it = seen.find(t.name); it != seen.end())
      r.fail(t.name_node, t.at + ".name", "= " + node_text(*t.name_node) + ": " + what + " names must be unique (first at " +
                                              r.where(it->second) + ")");
    seen[t.name] = t.name_node;
    out.push_back(t);
  }
  return out;
}

// A gauge's velocity probes: heights above the bed, inside the tank.
std::vector<double> read_velocity_heights(SceneReader& r, const NamedTable& t, double x, const Tank& tank) {
  std::vector<double> heights;
  const toml::node* hn = r.node(*t.table, t.at, "velocity_heights", KeyType::array);
  if (!hn) return heights;
  const auto* ha = hn->as_array();
  if (!ha) r.fail(hn, t.at + ".velocity_heights", "= " + node_text(*hn) + ": expected an array of heights above the bed [m]");
  const double room = tank.height - tank.bed_z(x);
  for (std::size_t k = 0; k < ha->size(); ++k) {
    const toml::node* e = ha->get(k);
    const std::string key = t.at + ".velocity_heights[" + std::to_string(k) + "]";
    if (!e->is_number()) r.fail(e, key, "= " + node_text(*e) + ": expected a number (height above the bed, m)");
    const double zh = e->value<double>().value();
    if (!(zh > 0.0) || zh >= room)
      r.fail(e, key, "= " + fmt_num(zh) + ": allowed (0, " + fmt_num(room) + ") above the bed at x = " + fmt_num(x) +
                         " (a probe below the bed or above the tank measures nothing)");
    heights.push_back(zh);
  }
  return heights;
}

// [[gauge]]: name, x and the velocity probes' heights.
void read_gauge_tables(SceneReader& r, Scene& s) {
  for (const NamedTable& t : named_tables(r, "gauge", "gauge")) {
    GaugeScene gs;
    gs.name = t.name;
    // The name is the CSV column eta_<name>: clear of the paddle's own column.
    if (gs.name == "paddle")
      r.fail(t.name_node, t.at + ".name", "= \"paddle\": reserved (target.csv's eta_paddle column is the paddle's)");
    gs.x = r.number(*t.table, t.at, "x", {.hi = s.tank.length});
    const double bed = s.tank.bed_z(gs.x);
    if (bed >= s.tank.height)
      r.fail(t.table->get("x"), t.at + ".x", "= " + fmt_num(gs.x) + ": the bed there (z = " + fmt_num(bed) +
                                             ") is above the tank (height " + fmt_num(s.tank.height) + "): allowed where the bed is below the wall tops");
    gs.velocity_heights = read_velocity_heights(r, t, gs.x, s.tank);
    s.gauges.push_back(gs);
  }
}

// [[pressure_sensor]]: name and a point in the tank, in the water's reach (above the bed, below the wall tops).
void read_pressure_sensors(SceneReader& r, Scene& s) {
  for (const NamedTable& t : named_tables(r, "pressure_sensor", "pressure sensor")) {
    PressureSensorScene ps;
    ps.name = t.name;
    ps.x = r.number(*t.table, t.at, "x", {.hi = s.tank.length});
    ps.z = r.number(*t.table, t.at, "z", {.lo = s.tank.bed_z(ps.x), .hi = s.tank.height});
    s.pressure_sensors.push_back(ps);
  }
}

// [gauges]: sampling interval and the analysis window of the statistics (default: the second half of the run).
// A window set for the full run and left past a shorter time.end (--set time.end=2 on a 25 s case) is clipped
// to the run with a warning rather than refused: the window is derived from the run's length, the length is
// what the user changed.
void read_gauge_settings(SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  const toml::table& t = r.table(r.root(), "", "gauges");
  GaugeSettings& g = s.gauge_settings;
  const double end = s.time.end;
  g.interval = r.number(t, "gauges", "interval", {.hi = end, .def = std::min(0.02, end)});
  g.analysis_start = r.number(t, "gauges", "analysis_start", {.def = 0.5 * end});
  g.analysis_end = r.number(t, "gauges", "analysis_end", {.def = end});
  if (g.analysis_end > end) {
    warnings.push_back(r.where(t.get("analysis_end")) + ": key 'gauges.analysis_end' = " + fmt_num(g.analysis_end) +
                       " lies past time.end = " + fmt_num(end) + ": the statistics' window ends at " + fmt_num(end));
    g.analysis_end = end;
  }
  if (g.analysis_start >= end) {
    warnings.push_back(r.where(t.get("analysis_start")) + ": key 'gauges.analysis_start' = " + fmt_num(g.analysis_start) +
                       " lies at or past time.end = " + fmt_num(end) + ": the statistics' window is the run's second half, [" +
                       fmt_num(0.5 * end) + ", " + fmt_num(g.analysis_end) + "]");
    g.analysis_start = 0.5 * end;
  }
  if (!(g.analysis_end > g.analysis_start))
    r.fail(t.get("analysis_end") ? t.get("analysis_end") : &t, "gauges.analysis_end",
           "= " + fmt_num(g.analysis_end) + ": must exceed gauges.analysis_start = " + fmt_num(g.analysis_start));
}

// [damping]: a sponge layer, by default ending at the far wall.
void read_damping(SceneReader& r, Scene& s) {
  const toml::table& t = r.table(r.root(), "", "damping");
  if (!r.has(r.root(), "damping")) return;
  const double L = s.tank.length;
  DampingZone d;
  d.x_end = r.number(t, "damping", "x_end", {.hi = L, .def = L});
  const auto length = r.optional_number(t, "damping", "length");
  const auto x_start = r.optional_number(t, "damping", "x_start", {.hi = L});
  if (length && x_start) r.fail(t.get("length"), "damping.length", "conflicts with damping.x_start: give one of them");
  if (!length && !x_start) r.fail(&t, "damping.length", "is missing: give damping.length or damping.x_start");
  if (length && *length > L)
    r.fail(t.get("length"), "damping.length", "= " + fmt_num(*length) + ": allowed up to the tank length " + fmt_num(L));
  d.x_start = x_start ? *x_start : d.x_end - *length;
  if (d.x_start < 0.0)
    r.fail(t.get("length"), "damping.length", "= " + fmt_num(*length) + ": the layer would start at x = " + fmt_num(d.x_start) +
                                                  ", before the paddle; allowed up to damping.x_end = " + fmt_num(d.x_end));
  if (!(d.x_end > d.x_start))
    r.fail(t.get("x_start"), "damping.x_start", "= " + fmt_num(d.x_start) + ": must be below damping.x_end = " + fmt_num(d.x_end));
  d.strength = r.number(t, "damping", "strength");
  s.damping = d;
}

}  // namespace

void read_gauges(SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  read_gauge_tables(r, s);
  read_pressure_sensors(r, s);
  read_gauge_settings(r, s, warnings);
  read_damping(r, s);
}

}  // namespace sphflume
