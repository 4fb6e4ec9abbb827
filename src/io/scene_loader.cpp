// Scene loading: a small schema reader over toml++ that records which keys it read, so that anything left
// over is an unknown key, and that every message names file:line:column, key, value and what is allowed.
#include "sphflume/io/scene_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>
#include <wavegen/wavemaker.hpp>
#include <wavegen/validate.hpp>

#include "sphflume/kern/eos.hpp"
#include "sphflume/io/scene_fingerprint.hpp"

namespace sphflume {
namespace {

std::string fmt_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string node_text(const toml::node& n) {
  std::ostringstream s;
  if (auto* str = n.as_string()) s << '"' << str->get() << '"';
  else if (auto* f = n.as_floating_point()) {
    // Shortest text that reads back the same number (0.1, not toml++'s 0.10000000000000001), still spelt
    // as a TOML float (40.0, not 40).
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, f->get());
    std::string text(buf, r.ptr);
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    s << text;
  } else if (n.is_table()) s << "(table)";
  else if (n.is_array()) s << "(array)";
  else n.visit([&](auto&& v) { s << v; });
  return s.str();
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    default: return "value";
  }
}

struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  bool inf_ok = false;  // `inf` is a legal value (a limit that is not there)
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    if (inf_ok) return std::string(lo_open ? "> " : ">= ") + fmt_num(lo) + ", or inf (no limit)";
    if (std::isinf(lo) && std::isinf(hi)) return "any finite number";
    if (std::isinf(hi)) return std::string(lo_open ? "> " : ">= ") + fmt_num(lo);
    if (std::isinf(lo)) return std::string(hi_open ? "< " : "<= ") + fmt_num(hi);
    return std::string(lo_open ? "(" : "[") + fmt_num(lo) + ", " + fmt_num(hi) + (hi_open ? ")" : "]");
  }
};
Range positive() { return {0.0, INFINITY, true, false}; }
Range non_negative() { return {0.0, INFINITY, false, false}; }
Range closed(double a, double b) { return {a, b, false, false}; }
Range open_closed(double a, double b) { return {a, b, true, false}; }
Range positive_or_inf() { return {0.0, INFINITY, true, false, true}; }
Range any_number() { return {}; }

// Reads one scene; every read key is recorded (with the keys its table allows) for the unknown-key pass.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string where(const toml::node* n) const {
    if (n && n->source().begin.line > 0)
      return file_ + ":" + std::to_string(n->source().begin.line) + ":" + std::to_string(n->source().begin.column);
    return file_ + " (--set)";
  }
  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& msg) const {
    throw SceneError(where(n) + ": key '" + key + "' " + msg);
  }

  // Look up `key` in table `t` (whose dotted path is `prefix`), marking it known and read.
  const toml::node* get(const toml::table& t, const std::string& prefix, const std::string& key) {
    const std::string path = join(prefix, key);
    known_[prefix].insert(key);
    read_.insert(path);
    return t.get(key);
  }

  double number(const toml::table& t, const std::string& prefix, const std::string& key, Range r,
                std::optional<double> def) {
    const toml::node* n = get(t, prefix, key);
    const std::string path = join(prefix, key);
    if (!n) {
      if (!def) fail(&t, path, "is missing: a number " + r.text() + " is required");
      return *def;
    }
    if (!n->is_number()) fail(n, path, "= " + node_text(*n) + " (" + type_name(*n) + "): expected a number " + r.text());
    const double v = n->value<double>().value();
    const bool finite_or_allowed_inf = std::isfinite(v) || (r.inf_ok && v == INFINITY);
    if (!finite_or_allowed_inf || !r.contains(v)) fail(n, path, "= " + node_text(*n) + ": allowed " + r.text());
    return v;
  }
  std::optional<double> optional_number(const toml::table& t, const std::string& prefix, const std::string& key,
                                        Range r) {
    if (!t.contains(key)) { get(t, prefix, key); return std::nullopt; }
    return number(t, prefix, key, r, std::nullopt);
  }
  int integer(const toml::table& t, const std::string& prefix, const std::string& key, int lo, int hi, int def) {
    return static_cast<int>(integer64(t, prefix, key, lo, hi, def));
  }
  std::int64_t integer64(const toml::table& t, const std::string& prefix, const std::string& key, std::int64_t lo,
                         std::int64_t hi, std::int64_t def) {
    const toml::node* n = get(t, prefix, key);
    const std::string path = join(prefix, key);
    const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n) return def;
    if (!n->is_integer()) fail(n, path, "= " + node_text(*n) + " (" + type_name(*n) + "): expected " + allowed);
    const auto v = n->value<std::int64_t>().value();
    if (v < lo || v > hi) fail(n, path, "= " + node_text(*n) + ": allowed " + allowed);
    return v;
  }
  bool boolean(const toml::table& t, const std::string& prefix, const std::string& key, bool def) {
    const toml::node* n = get(t, prefix, key);
    if (!n) return def;
    if (!n->is_boolean())
      fail(n, join(prefix, key), "= " + node_text(*n) + " (" + type_name(*n) + "): expected true or false");
    return n->value<bool>().value();
  }
  std::string string(const toml::table& t, const std::string& prefix, const std::string& key,
                     std::optional<std::string> def) {
    const toml::node* n = get(t, prefix, key);
    const std::string path = join(prefix, key);
    if (!n) {
      if (!def) fail(&t, path, "is missing: a string is required");
      return *def;
    }
    if (!n->is_string()) fail(n, path, "= " + node_text(*n) + " (" + type_name(*n) + "): expected a string");
    return n->value<std::string>().value();
  }
  // A string from a fixed set of choices, mapped to an enum.
  template <class E>
  E choice(const toml::table& t, const std::string& prefix, const std::string& key,
           const std::vector<std::pair<std::string, E>>& options, std::optional<E> def) {
    const toml::node* n = get(t, prefix, key);
    const std::string path = join(prefix, key);
    std::string allowed;
    for (const auto& [name, value] : options) allowed += (allowed.empty() ? "\"" : ", \"") + name + "\"";
    if (!n) {
      if (!def) fail(&t, path, "is missing: one of " + allowed + " is required");
      return *def;
    }
    if (n->is_string())
      for (const auto& [name, value] : options)
        if (n->value<std::string>().value() == name) return value;
    fail(n, path, "= " + node_text(*n) + ": allowed " + allowed);
  }
  // A sub-table (created empty when absent, so its defaults apply).
  const toml::table& table(const toml::table& t, const std::string& prefix, const std::string& key) {
    const toml::node* n = get(t, prefix, key);
    if (!n) return empty_;
    if (!n->is_table()) fail(n, join(prefix, key), "= " + node_text(*n) + ": expected a table [" + join(prefix, key) + "]");
    return *n->as_table();
  }
  bool has(const toml::table& t, const std::string& key) const { return t.contains(key); }
  void mark_read(const std::string& path) { read_.insert(path); }

  // Every key present but never read is an error, listing what its table allows.
  void reject_unknown(const toml::table& t, const std::string& prefix) const {
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      const std::string path = join(prefix, key);
      if (!read_.count(path)) {
        std::string allowed;
        auto it = known_.find(prefix);
        if (it != known_.end())
          for (const auto& a : it->second) allowed += (allowed.empty() ? "" : ", ") + a;
        throw SceneError(where(&v) + ": unknown key '" + path + "'" +
                         (allowed.empty() ? std::string(" (this table takes no keys)")
                                          : "; allowed " + (prefix.empty() ? std::string("at top level") : "in [" + prefix + "]") + ": " + allowed));
      }
      if (auto* sub = v.as_table()) reject_unknown(*sub, path);
      if (auto* arr = v.as_array())
        for (std::size_t i = 0; i < arr->size(); ++i)
          if (auto* st = arr->get(i)->as_table()) reject_unknown(*st, path + "[" + std::to_string(i) + "]");
    }
  }
  const std::string& file() const { return file_; }
  // Every key looked up so far, as dotted paths (tables included), sorted.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& [prefix, names] : known_)
      for (const auto& n : names) out.push_back(join(prefix, n));
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  std::string file_;
  std::map<std::string, std::set<std::string>> known_;
  std::set<std::string> read_;
  toml::table empty_;
};

// --set a.b[0].c=value : navigate (creating tables) and assign the TOML-parsed value.
void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    std::string name = parts[i];
    std::optional<std::size_t> index;
    if (auto b = name.find('['); b != std::string::npos) {
      index = std::stoul(name.substr(b + 1));
      name = name.substr(0, b);
    }
    toml::node* n = t->get(name);
    if (!n) { t->insert(name, toml::table{}); n = t->get(name); }
    if (index) {
      auto* arr = n->as_array();
      if (!arr || *index >= arr->size() || !arr->get(*index)->is_table())
        throw SceneError("--set '" + assignment + "': no table " + parts[i] + " in the scene");
      t = arr->get(*index)->as_table();
    } else {
      if (!n->is_table()) throw SceneError("--set '" + assignment + "': '" + name + "' is not a table");
      t = n->as_table();
    }
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word is a string
  }
  // Strip source positions: an override has none, and errors then say "(--set)".
  toml::node& v = *parsed.get("v");
  if (v.is_number() || v.is_string() || v.is_boolean()) {
    toml::table fresh;
    v.visit([&](auto&& val) {
      using T = std::decay_t<decltype(val)>;
      if constexpr (toml::is_value<T>) fresh.insert("v", val.get());
    });
    t->insert_or_assign(parts.back(), *fresh.get("v"));
  } else {
    t->insert_or_assign(parts.back(), v);
  }
}

std::vector<BedPoint> read_bed_file(const std::string& path, const std::string& shown) {
  std::ifstream in(path);
  if (!in) throw SceneError(shown + ": cannot open the bed file");
  std::vector<BedPoint> bed;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (auto c = line.find('#'); c != std::string::npos) line.resize(c);
    for (char& ch : line) if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
    std::istringstream ls(line);
    double x, zz;
    if (!(ls >> x)) continue;  // blank or header
    if (!(ls >> zz) || !std::isfinite(x) || !std::isfinite(zz))
      throw SceneError(shown + ":" + std::to_string(lineno) + ": expected two numbers 'x, z' per line, got '" + line + "'");
    bed.push_back({x, zz});
  }
  return bed;
}

void read_tank(Reader& r, const toml::table& root, Scene& s, const std::filesystem::path& scene_dir) {
  const toml::table& t = r.table(root, "", "tank");
  if (!r.has(root, "tank")) r.fail(&root, "tank", "is missing: a table [tank] with length, height and bed is required");
  s.tank.length = r.number(t, "tank", "length", positive(), std::nullopt);
  s.tank.height = r.number(t, "tank", "height", positive(), std::nullopt);
  const toml::node* bed = r.get(t, "tank", "bed");
  const toml::node* bed_file = r.get(t, "tank", "bed_file");
  if (bed && bed_file) r.fail(bed_file, "tank.bed_file", "conflicts with tank.bed: give one of them");
  const toml::node* where = bed ? bed : bed_file;
  if (bed) {
    const auto* arr = bed->as_array();
    if (!arr) r.fail(bed, "tank.bed", "= " + node_text(*bed) + ": expected an array of [x, z] pairs");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const auto* pt = arr->get(i)->as_array();
      if (!pt || pt->size() != 2 || !pt->get(0)->is_number() || !pt->get(1)->is_number())
        r.fail(arr->get(i), "tank.bed[" + std::to_string(i) + "]", "= " + node_text(*arr->get(i)) + ": expected [x, z] (two numbers)");
      s.tank.bed.push_back({pt->get(0)->value<double>().value(), pt->get(1)->value<double>().value()});
    }
  } else if (bed_file) {
    if (!bed_file->is_string()) r.fail(bed_file, "tank.bed_file", "= " + node_text(*bed_file) + ": expected a file name");
    const std::string name = bed_file->value<std::string>().value();
    const auto full = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : scene_dir / name;
    s.tank.bed = read_bed_file(full.string(), full.string());
  } else {
    s.tank.bed = {{0.0, 0.0}, {s.tank.length, 0.0}};  // flat bed at z = 0
  }
  const std::string key = bed ? "tank.bed" : "tank.bed_file";
  if (s.tank.bed.size() < 2) r.fail(where, key, "has " + std::to_string(s.tank.bed.size()) + " point(s): at least 2 are required");
  for (std::size_t i = 1; i < s.tank.bed.size(); ++i)
    if (!(s.tank.bed[i].x > s.tank.bed[i - 1].x))
      r.fail(where, key, "point " + std::to_string(i) + " has x = " + fmt_num(s.tank.bed[i].x) +
                             ": x must increase strictly (previous x = " + fmt_num(s.tank.bed[i - 1].x) + ")");
  if (s.tank.bed.front().x > 0.0 || s.tank.bed.back().x < s.tank.length)
    r.fail(where, key, "spans x in [" + fmt_num(s.tank.bed.front().x) + ", " + fmt_num(s.tank.bed.back().x) +
                           "]: it must cover the tank, [0, " + fmt_num(s.tank.length) + "]");
  // A beach may rise above the wall tops further along; at the offshore wall the bed must be inside the tank.
  for (const auto& p : s.tank.bed)
    if (p.z <= -s.tank.height)
      r.fail(where, key, "has z = " + fmt_num(p.z) + " at x = " + fmt_num(p.x) + ": allowed above -tank.height = " + fmt_num(-s.tank.height));
  if (s.tank.bed_z(0.0) >= s.tank.height)
    r.fail(where, key, "is at z = " + fmt_num(s.tank.bed_z(0.0)) + " at x = 0: allowed below tank.height = " + fmt_num(s.tank.height));
}

void read_fluid(Reader& r, const toml::table& root, Scene& s) {
  if (!r.has(root, "fluid")) r.fail(&root, "fluid", "is missing: a table [fluid] with a level or [[fluid.block]] is required");
  const toml::table& f = r.table(root, "", "fluid");
  s.fluid.rho0 = r.number(f, "fluid", "rho0", positive(), 1000.0);
  s.fluid.gravity = r.number(f, "fluid", "gravity", non_negative(), 9.81);
  s.fluid.level = r.optional_number(f, "fluid", "level", open_closed(-s.tank.height, s.tank.height));
  if (const toml::node* blocks = r.get(f, "fluid", "block")) {
    const auto* arr = blocks->as_array();
    if (!arr || !arr->is_array_of_tables()) r.fail(blocks, "fluid.block", "must be written as [[fluid.block]] tables");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::table& b = *arr->get(i)->as_table();
      const std::string p = "fluid.block[" + std::to_string(i) + "]";
      FluidBlock fb{};
      fb.x_min = r.number(b, p, "x_min", closed(0.0, s.tank.length), 0.0);
      fb.x_max = r.number(b, p, "x_max", closed(0.0, s.tank.length), s.tank.length);
      fb.z_min = r.number(b, p, "z_min", closed(-s.tank.height, s.tank.height), -s.tank.height);
      fb.z_max = r.number(b, p, "z_max", closed(-s.tank.height, s.tank.height), std::nullopt);
      if (!(fb.x_max > fb.x_min)) r.fail(b.get("x_max") ? b.get("x_max") : &b, p + ".x_max", "= " + fmt_num(fb.x_max) + ": must exceed x_min = " + fmt_num(fb.x_min));
      if (!(fb.z_max > fb.z_min)) r.fail(b.get("z_max"), p + ".z_max", "= " + fmt_num(fb.z_max) + ": must exceed z_min = " + fmt_num(fb.z_min));
      s.fluid.blocks.push_back(fb);
    }
  }
  if (!s.fluid.level && s.fluid.blocks.empty())
    r.fail(&f, "fluid.level", "is missing: give fluid.level (a still-water level) or at least one [[fluid.block]]");
  if (s.fluid.level) {
    double lowest = 1e300;
    for (const auto& p : s.tank.bed) lowest = std::min(lowest, p.z);
    if (*s.fluid.level <= lowest)
      r.fail(f.get("level"), "fluid.level", "= " + fmt_num(*s.fluid.level) + ": must be above the lowest bed point z = " + fmt_num(lowest));
  }
}

void read_numerics(Reader& r, const toml::table& root, Scene& s, std::vector<std::string>& warnings) {
  Numerics& n = s.numerics;
  const toml::table& part = r.table(root, "", "particles");
  const double min_extent = std::min(s.tank.length, s.tank.height);
  n.dx = r.number(part, "particles", "dx", open_closed(0.0, min_extent / 4.0), std::nullopt);
  n.jitter = r.number(part, "particles", "jitter", closed(0.0, 0.5), 0.0);

  const toml::table& sph = r.table(root, "", "sph");
  n.kernel = r.choice<KernelKind>(sph, "sph", "kernel",
                                  {{"cubic_spline", KernelKind::cubic_spline}, {"wendland_c2", KernelKind::wendland_c2}},
                                  KernelKind::cubic_spline);
  const auto h = r.optional_number(sph, "sph", "h", open_closed(0.0, 4.0 * n.dx));
  const auto hdx = r.optional_number(sph, "sph", "h_over_dx", open_closed(0.0, 4.0));
  if (h && hdx) r.fail(sph.get("h_over_dx"), "sph.h_over_dx", "conflicts with sph.h: give one of them");
  n.h = h ? *h : hdx.value_or(1.3) * n.dx;
  if (n.h / n.dx < 1.0 || n.h / n.dx > 2.0)
    warnings.push_back(r.file() + ": h/dx = " + fmt_num(n.h / n.dx) + " is outside [1, 2]: expect poor kernel sums (h/dx < 1) or heavy smoothing (h/dx > 2)");
  if (n.kernel == KernelKind::wendland_c2 && n.h / n.dx < 1.4 && n.h / n.dx >= 1.0)
    warnings.push_back(r.file() + ": the Wendland C2 kernel at h/dx = " + fmt_num(n.h / n.dx) +
                       " overestimates its particle sums by more than 1% (1.05% at 1.3): use h/dx >= 1.4");
  n.xsph_epsilon = r.number(sph, "sph", "xsph_epsilon", closed(0.0, 1.0), 0.5);

  const toml::table& eos = r.table(root, "", "eos");
  n.gamma = r.number(eos, "eos", "gamma", closed(1.0, 10.0), 7.0);
  const auto c0 = r.optional_number(eos, "eos", "c0", positive());
  const auto coef = r.optional_number(eos, "eos", "c0_coefficient", positive());
  if (c0 && coef) r.fail(eos.get("c0_coefficient"), "eos.c0_coefficient", "conflicts with eos.c0: give one of them");
  const double c_long = std::sqrt(s.fluid.gravity * s.max_depth());
  n.c0 = c0 ? *c0 : coef.value_or(10.0) * c_long;
  if (!(n.c0 > 0.0)) r.fail(&eos, "eos.c0", "resolves to " + fmt_num(n.c0) + ": give eos.c0 explicitly (no gravity or depth to scale from)");
  if (n.c0 < 10.0 * c_long)
    warnings.push_back(r.file() + ": c0 = " + fmt_num(n.c0) + " m/s is under 10 max sqrt(g d) = " + fmt_num(10.0 * c_long) +
                       " m/s: density errors above 1% are likely");

  const toml::table& visc = r.table(root, "", "viscosity");
  n.alpha = r.number(visc, "viscosity", "alpha", closed(0.0, 1.0), 0.01);

  if (r.has(root, "density_diffusion")) {
    const toml::table& dd = r.table(root, "", "density_diffusion");
    n.diffusion = r.choice<DiffusionKind>(dd, "density_diffusion", "model",
                                          {{"none", DiffusionKind::none},
                                           {"molteni_colagrossi_2009", DiffusionKind::molteni_colagrossi_2009},
                                           {"fourtakas_2019", DiffusionKind::fourtakas_2019}},
                                          DiffusionKind::fourtakas_2019);
    n.delta = r.number(dd, "density_diffusion", "delta", closed(0.0, 1.0), 0.1);
  } else {
    r.table(root, "", "density_diffusion");
  }

  if (r.has(root, "shifting")) {
    const toml::table& sh = r.table(root, "", "shifting");
    n.shifting = true;
    n.shift_coefficient = r.number(sh, "shifting", "coefficient", open_closed(0.0, 10.0), 2.0);
    n.shift_surface_threshold = r.number(sh, "shifting", "surface_threshold", open_closed(0.0, 2.0), 1.5);
    n.shift_every = r.integer(sh, "shifting", "every", 1, 100, 1);
    n.shift_correct_velocity = r.boolean(sh, "shifting", "correct_velocity", false);
  } else {
    r.table(root, "", "shifting");
  }

  const toml::table& bnd = r.table(root, "", "boundary");
  n.boundary = r.choice<BoundaryModelKind>(bnd, "boundary", "model",
                                           {{"dynamic", BoundaryModelKind::dynamic},
                                            {"extrapolated", BoundaryModelKind::extrapolated},
                                            {"repulsive", BoundaryModelKind::repulsive}},
                                           BoundaryModelKind::dynamic);
  n.arrangement = r.choice<BoundaryArrangement>(bnd, "boundary", "arrangement",
                                                {{"lattice", BoundaryArrangement::lattice},
                                                 {"staggered", BoundaryArrangement::staggered}},
                                                BoundaryArrangement::lattice);
  // repulsive and extrapolated: enough rows behind the wall to fill the first fluid row's support (2h - dx/2
  // deep); 0 keeps the force-only wall of Monaghan & Kos (1999)
  const bool repulsive = n.boundary == BoundaryModelKind::repulsive;
  const int completion_rows = std::max(1, static_cast<int>(std::ceil(2.0 * n.h / n.dx - 1.0 - 1e-9)));
  n.boundary_layers = r.integer(bnd, "boundary", "layers", repulsive ? 0 : 1, 6,
                                n.boundary == BoundaryModelKind::dynamic ? 2 : completion_rows);
  n.wall_viscosity = r.number(bnd, "boundary", "wall_viscosity", non_negative(), 2e-4);
  n.alpha_wall = r.number(bnd, "boundary", "alpha", closed(0.0, 1.0), n.alpha);
  if (n.shifting && !has_wall_rows(n.boundary))
    r.fail(bnd.get("model") ? bnd.get("model") : &bnd, "boundary.model",
           "= \"repulsive\": [shifting] needs a boundary of wall particles (dynamic or extrapolated), which count in the concentration that it levels");
}

void read_time(Reader& r, const toml::table& root, Scene& s) {
  const toml::table& t = r.table(root, "", "time");
  if (!r.has(root, "time")) r.fail(&root, "time", "is missing: a table [time] with end is required");
  s.time.end = r.number(t, "time", "end", positive(), std::nullopt);
  s.time.integrator = r.choice<IntegratorKind>(t, "time", "integrator",
                                               {{"predictor_corrector", IntegratorKind::predictor_corrector},
                                                {"symplectic", IntegratorKind::symplectic}},
                                               IntegratorKind::predictor_corrector);
  s.time.cfl = r.number(t, "time", "cfl", open_closed(0.0, 1.0), 0.2);
  s.time.fixed_dt = r.optional_number(t, "time", "dt", open_closed(0.0, s.time.end));
  s.time.dt_min = r.number(t, "time", "dt_min", positive(), 1e-7);
  if (s.time.fixed_dt && *s.time.fixed_dt < s.time.dt_min)
    r.fail(t.get("dt"), "time.dt", "= " + fmt_num(*s.time.fixed_dt) + ": must be at least time.dt_min = " + fmt_num(s.time.dt_min));

  const toml::table& o = r.table(root, "", "output");
  s.output.interval = r.number(o, "output", "interval", open_closed(0.0, 1e9), std::max(s.time.end / 20.0, 1e-6));
  s.output.particles = r.boolean(o, "output", "particles", true);
  const toml::table& st = r.table(root, "", "stability");
  s.stability.density_band = r.number(st, "stability", "density_band", open_closed(0.0, 1.0), 0.3);
  s.stability.leaked = r.choice<LeakAction>(st, "stability", "leaked",
                                            {{"stop", LeakAction::stop}, {"remove", LeakAction::remove}}, LeakAction::stop);
}

// The node at a dotted key path below root; when the key is absent (a default was used), the deepest table
// on the path that exists, so that a message still points at the right place. `exact` says which it is.
const toml::node* node_at(const toml::table& root, const std::string& path, bool& exact) {
  const toml::node* found = &root;
  const toml::table* t = &root;
  exact = false;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    const toml::node* n = t ? t->get(part) : nullptr;
    if (!n) return found;
    found = n;
    t = n->as_table();
  }
  exact = true;
  return found;
}
const toml::node* node_at(const toml::table& root, const std::string& path) {
  bool exact = false;
  return node_at(root, path, exact);
}

// A still-water fill against the right wall with a tank length that is not a whole number of spacings: the
// fill's last column stops (L - floor(L/dx) dx) short of where the lattice would put it, and the still tank
// starts with that gap at the wall, which the water falls into (at dx = 0.00503 m in a 3 m tank, 0.9 dx:
// speeds of 0.11 m/s at the wall's surface in the first 0.6 s; docs/validation/transfer.md, session 9).
void warn_partial_last_column(const Reader& r, const toml::table& root, const Scene& s, std::vector<std::string>& warnings) {
  if (!s.fluid.level || s.tank.bed_z(s.tank.length) >= *s.fluid.level) return;
  const double dx = s.numerics.dx, columns = s.tank.length / dx;
  const double whole = std::floor(columns + 1e-6);
  if (columns - whole < 1e-6) return;
  const auto* at = node_at(root, "tank.length");
  warnings.push_back((at ? r.where(at) : r.file()) + ": key 'tank.length' = " + fmt_num(s.tank.length) + " is " +
                     fmt_num(columns) + " spacings of particles.dx = " + fmt_num(dx) + ": the still water stops " +
                     fmt_num(columns - whole) + " dx short of the right wall and falls into the gap at the start; " +
                     fmt_num(whole * dx) + " or " + fmt_num((whole + 1.0) * dx) + " m starts at rest");
}

// wavegen::validate's findings as the loader words them: errors stop the load (all of them listed, one a
// line), warnings are handed back. wavegen knows the keys, the loader knows where they are in the file.
void report_paddle_issues(const Reader& r, const toml::table& root, const PaddleScene& ps,
                          const std::vector<wavegen::Issue>& issues, std::vector<std::string>& warnings) {
  std::string errors;
  for (const auto& i : issues) {
    bool exact = false;
    const toml::node* n = node_at(root, i.key, exact);
    std::string value = fmt_num(i.value);
    if (exact) value = node_text(*n);
    else if (i.key == "paddle.wave.depth" && ps.depth_from_tank) value += " (from fluid.level - bed z at x = 0)";
    else if (i.key == "paddle.wave.gravity" && ps.gravity_from_fluid) value += " (from fluid.gravity)";
    else value += " (default)";
    const std::string text = r.where(n) + ": key '" + i.key + "' = " + value + ": " +
                             (i.is_error ? "allowed " : "advised ") + i.allowed;
    if (i.is_error) errors += (errors.empty() ? "" : "\n") + text;
    else warnings.push_back(text);
  }
  if (!errors.empty()) throw SceneError(errors);
}

// The spectral band keys shared by the JONSWAP and Pierson-Moskowitz waves.
wavegen::SpectralBand read_band(Reader& r, const toml::table& w) {
  const std::string at = "paddle.wave";
  wavegen::SpectralBand b;
  b.n_components = r.integer(w, at, "n_components", 1, 20000, 200);
  b.f_min = r.number(w, at, "f_min", non_negative(), 0.0);
  b.f_max = r.number(w, at, "f_max", non_negative(), 0.0);
  b.spacing = r.choice<wavegen::Spacing>(w, at, "spacing",
                                         {{"equal", wavegen::Spacing::equal}, {"stretched", wavegen::Spacing::stretched}},
                                         wavegen::Spacing::equal);
  b.amplitudes = r.choice<wavegen::AmplitudeMode>(
      w, at, "amplitudes",
      {{"deterministic", wavegen::AmplitudeMode::deterministic}, {"rayleigh", wavegen::AmplitudeMode::rayleigh}},
      wavegen::AmplitudeMode::deterministic);
  // TOML integers are signed 64-bit, so the seed's scene range is half of std::mt19937_64's.
  b.seed = static_cast<std::uint64_t>(r.integer64(w, at, "seed", 0, INT64_MAX, 1));
  b.order = r.integer(w, at, "order", 1, 2, 1);
  return b;
}

// [paddle.wave] -> WaveInput. Only the keys of the chosen kind are read, so another kind's key (a `height`
// under kind = "jonswap") is an unknown key listing what this kind takes.
wavegen::WaveInput read_wave(Reader& r, const toml::table& root, const toml::table& p, PaddleScene& ps,
                             const Scene& s) {
  enum class WaveType { regular, jonswap, pierson_moskowitz };
  const std::string at = "paddle.wave";
  const toml::table& w = r.table(p, "paddle", "wave");
  wavegen::WaveInput in;
  const WaveType kind = r.choice<WaveType>(w, at, "kind",
                                   {{"regular", WaveType::regular},
                                    {"jonswap", WaveType::jonswap},
                                    {"pierson_moskowitz", WaveType::pierson_moskowitz}},
                                   WaveType::regular);
  // The paddle stands at the offshore wall: its depth is the tank's there, unless the scene says otherwise.
  const auto depth = r.optional_number(w, at, "depth", positive());
  std::optional<double> tank_depth;
  if (s.fluid.level) tank_depth = *s.fluid.level - s.tank.bed_z(0.0);
  if (tank_depth && !(*tank_depth > 0.0))
    r.fail(node_at(root, "fluid.level"), "fluid.level",
           "= " + fmt_num(*s.fluid.level) + " leaves the paddle dry: allowed above the bed at x = 0, z = " +
               fmt_num(s.tank.bed_z(0.0)));
  if (!depth && !tank_depth)
    r.fail(&w, at + ".depth", "is missing: the scene has no fluid.level to take the depth at the paddle from");
  in.depth = depth ? *depth : *tank_depth;
  ps.depth_from_tank = !depth;
  const auto gravity = r.optional_number(w, at, "gravity", positive());
  in.gravity = gravity.value_or(s.fluid.gravity);
  ps.gravity_from_fluid = !gravity;
  in.ramp_duration = r.number(w, at, "ramp", non_negative(), 0.0);
  in.drift_removal = r.boolean(w, at, "drift_removal", true);
  if (kind == WaveType::regular) {
    wavegen::RegularWave rw;
    rw.height = r.number(w, at, "height", positive(), 0.1);
    rw.period = r.number(w, at, "period", positive(), 2.0);
    rw.order = r.integer(w, at, "order", 1, 2, 1);
    rw.phase = r.number(w, at, "phase", any_number(), 0.0);
    in.wave = rw;
  } else if (kind == WaveType::jonswap) {
    wavegen::JonswapWave jw;
    jw.Hs = r.number(w, at, "Hs", positive(), 0.1);
    jw.Tp = r.number(w, at, "Tp", positive(), 2.0);
    jw.gamma = r.number(w, at, "gamma", closed(1.0, 20.0), 3.3);
    jw.sigma_a = r.number(w, at, "sigma_a", open_closed(0.0, 0.5), 0.07);
    jw.sigma_b = r.number(w, at, "sigma_b", open_closed(0.0, 0.5), 0.09);
    jw.band = read_band(r, w);
    in.wave = jw;
  } else {
    wavegen::PiersonMoskowitzWave pm;
    pm.Hs = r.number(w, at, "Hs", positive(), 0.1);
    pm.Tp = r.number(w, at, "Tp", positive(), 2.0);
    pm.band = read_band(r, w);
    in.wave = pm;
  }
  return in;
}

// Highest frequency in the paddle signal [Hz]: the band top (or 1/T), doubled at second order.
double highest_frequency(const wavegen::WaveInput& in) {
  if (const auto* rw = std::get_if<wavegen::RegularWave>(&in.wave)) return rw->order / rw->period;
  const double Tp = wavegen::characteristic_period(in);
  const wavegen::SpectralBand& b = std::holds_alternative<wavegen::JonswapWave>(in.wave)
                                       ? std::get<wavegen::JonswapWave>(in.wave).band
                                       : std::get<wavegen::PiersonMoskowitzWave>(in.wave).band;
  return b.order * wavegen::resolve_band(b, Tp).f_max;
}

// [paddle], [paddle.servo], [paddle.awas], [paddle.wave]. Types and fixed ranges are checked here, key by
// key; what depends on several keys (kd range, band edges, breaking, the stroke the wave needs against the
// limit) is wavegen::validate's, called by check_paddle over [0, time.end].
void read_paddle(Reader& r, const toml::table& root, Scene& s) {
  const toml::table& p = r.table(root, "", "paddle");
  if (!r.has(root, "paddle")) return;  // no wavemaker: nothing else is read, the scene is as before
  PaddleScene ps;
  wavegen::PaddleSpec& spec = ps.spec;
  spec.model = r.choice<wavegen::PaddleModel>(
      p, "paddle", "model", {{"ideal", wavegen::PaddleModel::ideal}, {"servo", wavegen::PaddleModel::servo}},
      wavegen::PaddleModel::ideal);
  spec.stroke_limit = r.number(p, "paddle", "stroke_limit", positive_or_inf(), INFINITY);
  spec.velocity_limit = r.number(p, "paddle", "velocity_limit", positive_or_inf(), INFINITY);
  spec.method = r.choice<wavegen::OdeMethod>(p, "paddle", "ode_method",
                                             {{"auto", wavegen::OdeMethod::automatic},
                                              {"bdf", wavegen::OdeMethod::bdf},
                                              {"adams", wavegen::OdeMethod::adams}},
                                             wavegen::OdeMethod::automatic);
  spec.rtol = r.number(p, "paddle", "rtol", closed(1e-14, 1e-2), 1e-8);
  spec.atol = r.number(p, "paddle", "atol", positive(), 1e-10);
  spec.max_steps = static_cast<long>(r.integer64(p, "paddle", "max_steps", 1, 1000000000, 1000000));
  const auto interval = r.optional_number(p, "paddle", "output_interval", open_closed(0.0, s.time.end));

  const toml::table& sv = r.table(p, "paddle", "servo");
  spec.omega_n = r.number(sv, "paddle.servo", "omega_n", positive(), 100.0);
  spec.zeta = r.number(sv, "paddle.servo", "zeta", positive(), 0.7);

  const toml::table& aw = r.table(p, "paddle", "awas");
  spec.awas.enabled = r.boolean(aw, "paddle.awas", "enabled", false);
  spec.awas.gauge_offset = r.number(aw, "paddle.awas", "gauge_offset", closed(0.0, s.tank.length), 0.0);
  spec.awas.gain = r.number(aw, "paddle.awas", "gain", open_closed(0.0, 2.0), 1.0);
  spec.awas.drift_time_constant = r.number(aw, "paddle.awas", "drift_time_constant", non_negative(), 0.0);
  spec.awas.stroke_limit = r.number(aw, "paddle.awas", "stroke_limit", positive_or_inf(), INFINITY);

  ps.wave = read_wave(r, root, p, ps, s);
  ps.output_interval = interval.value_or(0.0);  // 0: resolved in check_paddle, once the input is valid
  s.paddle = ps;
  s.piston = PistonPaddle{spec.stroke_limit};
}

// The paddle's wave height (regular: H, spectra: Hs) in particle spacings. Under 5 the SPH wave loses a
// visible share of its height to the numerics: the mean along the transfer study's gauge row is 7-15% under
// Biesel at 3.2 per height, 4.6-6.8% at 8 (docs/validation/transfer.md).
void warn_few_particles_per_height(const Reader& r, const toml::table& root, const wavegen::WaveInput& in, double dx,
                                   std::vector<std::string>& warnings) {
  const double H = wavegen::characteristic_height(in);
  if (!few_particles_per_height(H, dx)) return;
  const std::string key = std::holds_alternative<wavegen::RegularWave>(in.wave) ? "paddle.wave.height" : "paddle.wave.Hs";
  bool exact = false;
  const toml::node* n = node_at(root, key, exact);
  warnings.push_back(r.where(n) + ": key '" + key + "' = " + fmt_num(H) + (exact ? "" : " (default)") + " is " +
                     fmt_num(H / dx) + " spacings of particles.dx = " + fmt_num(dx) + ": " +
                     few_particles_per_height_text + ", the wave loses height to the numerics along the tank");
}

// After the unknown-key pass (a misspelt key must not surface as a range error of its default): the
// paddle's cross-key checks, as errors with the key's line, or warnings.
void check_paddle(const Reader& r, const toml::table& root, Scene& s, std::vector<std::string>& warnings) {
  if (!s.paddle) return;
  PaddleScene& ps = *s.paddle;
  if (!ps.depth_from_tank && s.fluid.level) {
    const double tank_depth = *s.fluid.level - s.tank.bed_z(0.0);
    if (std::abs(ps.wave.depth - tank_depth) > 1e-9 * tank_depth)
      warnings.push_back(r.where(node_at(root, "paddle.wave.depth")) + ": key 'paddle.wave.depth' = " +
                         fmt_num(ps.wave.depth) + " differs from the tank's depth at the paddle, fluid.level - bed z(0) = " +
                         fmt_num(tank_depth) + ": the paddle makes the wave of another tank");
  }
  if (!ps.gravity_from_fluid && ps.wave.gravity != s.fluid.gravity)
    warnings.push_back(r.where(node_at(root, "paddle.wave.gravity")) + ": key 'paddle.wave.gravity' = " +
                       fmt_num(ps.wave.gravity) + " differs from fluid.gravity = " + fmt_num(s.fluid.gravity) +
                       ": the paddle makes the wave of another gravity");
  // Within a kernel support of the paddle face the fluid fraction counts the wall's half of the kernel as dry,
  // so the surface reads low there and the absorber answers with a growing correction (measured: the example
  // paddle_regular_order1 with AWAS at dx = 0.04 passed 0.5 m/s at 1.1 s with offset 0, ran 4 s at h and at 2h).
  if (ps.spec.awas.enabled && ps.spec.awas.gauge_offset < 2.0 * s.numerics.h)
    warnings.push_back(r.where(node_at(root, "paddle.awas.gauge_offset")) + ": key 'paddle.awas.gauge_offset' = " +
                       fmt_num(ps.spec.awas.gauge_offset) + " is under the kernel support 2h = " +
                       fmt_num(2.0 * s.numerics.h) +
                       " m: the SPH surface next to the paddle reads low and the absorption can run away");
  report_paddle_issues(r, root, ps, wavegen::validate(ps.wave, ps.spec, s.time.end), warnings);
  warn_few_particles_per_height(r, root, ps.wave, s.numerics.dx, warnings);
  // 20 samples per period of the highest frequency in the signal, and at least 100 a second.
  if (ps.output_interval == 0.0) ps.output_interval = std::min(0.01, 1.0 / (20.0 * highest_frequency(ps.wave)));
  // The paddle must not run into the beach or the far wall: its largest forward excursion stays short of the
  // first x where the bed reaches the still-water level (or the far wall), less a kernel support.
  const double level = s.fluid.level.value_or(s.surface_level());
  double reach = s.tank.length;
  for (double x = 0.0; x <= s.tank.length; x += 0.25 * s.numerics.dx)
    if (s.tank.bed_z(x) >= level) { reach = x; break; }
  reach -= 2.0 * s.numerics.h;
  const wavegen::WavemakerCommand cmd(ps.wave);
  double max_x = 0.0;
  const double step = 1.0 / (10.0 * cmd.highest_frequency());  // 10 samples per shortest period find |X| within 5%
  for (double t = 0.0; t <= s.time.end; t += step) max_x = std::max(max_x, cmd.displacement(t));
  if (std::isfinite(ps.spec.stroke_limit) && ps.spec.stroke_limit >= reach)
    throw SceneError(r.where(node_at(root, "paddle.stroke_limit")) + ": key 'paddle.stroke_limit' = " +
                     fmt_num(ps.spec.stroke_limit) + ": the paddle would hit the beach or the far wall; allowed below " +
                     fmt_num(reach) + " m");
  if (max_x >= reach)
    throw SceneError(r.where(node_at(root, "paddle.wave")) + ": key 'paddle.wave' commands the paddle to x = " +
                     fmt_num(max_x) + " m: it would hit the beach or the far wall (allowed below " + fmt_num(reach) + " m)");
}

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
std::vector<NamedTable> named_tables(Reader& r, const toml::table& root, const std::string& key, const std::string& what) {
  std::vector<NamedTable> out;
  const toml::node* g = r.get(root, "", key);
  if (!g) return out;
  const auto* arr = g->as_array();
  if (!arr || !arr->is_array_of_tables()) r.fail(g, key, "must be written as [[" + key + "]] tables");
  std::map<std::string, const toml::node*> seen;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    NamedTable t{arr->get(i)->as_table(), key + "[" + std::to_string(i) + "]", "", nullptr};
    t.name = r.string(*t.table, t.at, "name", std::nullopt);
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

// [[gauge]]: name, x and the velocity probes' heights.
void read_gauges(Reader& r, const toml::table& root, Scene& s) {
  for (const NamedTable& t : named_tables(r, root, "gauge", "gauge")) {
    const toml::table& b = *t.table;
    const std::string& at = t.at;
    GaugeScene gs;
    gs.name = t.name;
    // The name is the CSV column eta_<name>: clear of the paddle's own column.
    if (gs.name == "paddle")
      r.fail(t.name_node, at + ".name", "= \"paddle\": reserved (target.csv's eta_paddle column is the paddle's)");
    gs.x = r.number(b, at, "x", closed(0.0, s.tank.length), std::nullopt);
    const double bed = s.tank.bed_z(gs.x);
    if (bed >= s.tank.height)
      r.fail(b.get("x"), at + ".x", "= " + fmt_num(gs.x) + ": the bed there (z = " + fmt_num(bed) +
                                         ") is above the tank (height " + fmt_num(s.tank.height) + "): allowed where the bed is below the wall tops");
    if (const toml::node* hn = r.get(b, at, "velocity_heights")) {
      const auto* ha = hn->as_array();
      if (!ha) r.fail(hn, at + ".velocity_heights", "= " + node_text(*hn) + ": expected an array of heights above the bed [m]");
      for (std::size_t k = 0; k < ha->size(); ++k) {
        const toml::node* e = ha->get(k);
        const std::string key = at + ".velocity_heights[" + std::to_string(k) + "]";
        if (!e->is_number()) r.fail(e, key, "= " + node_text(*e) + ": expected a number (height above the bed, m)");
        const double zh = e->value<double>().value();
        const double room = s.tank.height - bed;
        if (!(zh > 0.0) || zh >= room)
          r.fail(e, key, "= " + fmt_num(zh) + ": allowed (0, " + fmt_num(room) + ") above the bed at x = " + fmt_num(gs.x) +
                             " (a probe below the bed or above the tank measures nothing)");
        gs.velocity_heights.push_back(zh);
      }
    }
    s.gauges.push_back(gs);
  }
}

// [[pressure_sensor]]: name and a point in the tank, in the water's reach (above the bed, below the wall tops).
void read_pressure_sensors(Reader& r, const toml::table& root, Scene& s) {
  for (const NamedTable& t : named_tables(r, root, "pressure_sensor", "pressure sensor")) {
    PressureSensorScene ps;
    ps.name = t.name;
    ps.x = r.number(*t.table, t.at, "x", closed(0.0, s.tank.length), std::nullopt);
    ps.z = r.number(*t.table, t.at, "z", closed(s.tank.bed_z(ps.x), s.tank.height), std::nullopt);
    s.pressure_sensors.push_back(ps);
  }
}

// [gauges]: sampling interval and the analysis window of the statistics (default: the second half of the run).
void read_gauge_settings(Reader& r, const toml::table& root, Scene& s) {
  const toml::table& t = r.table(root, "", "gauges");
  GaugeSettings& g = s.gauge_settings;
  g.interval = r.number(t, "gauges", "interval", open_closed(0.0, s.time.end), std::min(0.02, s.time.end));
  g.analysis_start = r.number(t, "gauges", "analysis_start", closed(0.0, s.time.end), 0.5 * s.time.end);
  g.analysis_end = r.number(t, "gauges", "analysis_end", closed(0.0, s.time.end), s.time.end);
  if (!(g.analysis_end > g.analysis_start))
    r.fail(t.get("analysis_end") ? t.get("analysis_end") : &t, "gauges.analysis_end",
           "= " + fmt_num(g.analysis_end) + ": must exceed gauges.analysis_start = " + fmt_num(g.analysis_start));
}

// [damping]: a sponge layer, by default ending at the far wall.
void read_damping(Reader& r, const toml::table& root, Scene& s) {
  if (!r.has(root, "damping")) { r.table(root, "", "damping"); return; }
  const toml::table& t = r.table(root, "", "damping");
  DampingZone d;
  d.x_end = r.number(t, "damping", "x_end", closed(0.0, s.tank.length), s.tank.length);
  const auto length = r.optional_number(t, "damping", "length", positive());
  const auto x_start = r.optional_number(t, "damping", "x_start", closed(0.0, s.tank.length));
  if (length && x_start) r.fail(t.get("length"), "damping.length", "conflicts with damping.x_start: give one of them");
  if (!length && !x_start) r.fail(&t, "damping.length", "is missing: give damping.length or damping.x_start");
  if (length && *length > s.tank.length)
    r.fail(t.get("length"), "damping.length", "= " + fmt_num(*length) + ": allowed up to the tank length " + fmt_num(s.tank.length));
  d.x_start = x_start ? *x_start : d.x_end - *length;
  if (d.x_start < 0.0)
    r.fail(t.get("length"), "damping.length", "= " + fmt_num(*length) + ": the layer would start at x = " + fmt_num(d.x_start) +
                                                  ", before the paddle; allowed up to damping.x_end = " + fmt_num(d.x_end));
  if (!(d.x_end > d.x_start))
    r.fail(t.get("x_start"), "damping.x_start", "= " + fmt_num(d.x_start) + ": must be below damping.x_end = " + fmt_num(d.x_end));
  d.strength = r.number(t, "damping", "strength", positive(), 10.0);
  s.damping = d;
}

LoadedScene load(toml::table root, const std::string& shown, const std::filesystem::path& dir,
                 const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(root, o);
  Reader r(shown);
  LoadedScene out;
  Scene& s = out.scene;
  s.file = shown;
  s.name = r.string(root, "", "name", std::filesystem::path(shown).stem().string());
  read_tank(r, root, s, dir);
  read_fluid(r, root, s);
  read_numerics(r, root, s, out.warnings);
  read_time(r, root, s);
  read_gauges(r, root, s);
  read_pressure_sensors(r, root, s);
  read_gauge_settings(r, root, s);
  read_damping(r, root, s);
  read_paddle(r, root, s);
  r.reject_unknown(root, "");
  check_paddle(r, root, s, out.warnings);
  warn_partial_last_column(r, root, s, out.warnings);
  out.keys = r.keys();
  // Allocation guard: refuse scenes whose particle count would not fit before anything is built.
  const double cells = s.particle_bound();
  if (cells > Scene::max_particles)
    throw SceneError(shown + ": key 'particles.dx' = " + fmt_num(s.numerics.dx) + " gives up to " + fmt_num(cells) +
                     " particles: allowed at most 5e7 (raise dx)");
  return out;
}

}  // namespace

LoadedScene load_scene_text(const std::string& text, const std::string& name_for_errors,
                            const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, name_for_errors);
  } catch (const toml::parse_error& e) {
    throw SceneError(name_for_errors + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " + std::string(e.description()));
  }
  auto dir = std::filesystem::path(name_for_errors).parent_path();
  LoadedScene out = load(std::move(root), name_for_errors, dir, overrides);
  out.scene.file_hash = fnv1a64_hex(text);
  return out;
}

LoadedScene load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_scene_text(buf.str(), path, overrides);
}

}  // namespace sphflume
