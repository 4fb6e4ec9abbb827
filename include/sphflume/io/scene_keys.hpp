#pragma once
// The scene key table: every key a scene file may hold, declared once with its dotted path, type, default,
// unit, allowed range, meaning and reference. The loader's readers take their defaults and ranges from it
// (scene_reader.hpp refuses a key it does not declare), `sphflume keys` prints it and the key tables of
// docs/scene.md and docs/scene_paddle.md are generated from it (scene_key_text.hpp).
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sphflume {

// A number as scene messages print it (%.6g).
std::string fmt_num(double v);

// tables: an array of tables ([[gauge]]); array: a TOML array of values (bed points, probe heights).
enum class KeyType { number, integer, boolean, string, choice, table, tables, array };

// required: no default; defaulted: a fixed default, in the table; derived: a default the reader computes
// from other keys (the table says how, in words); optional: absent leaves the value unset (or another key
// stands in for it).
enum class Presence { required, defaulted, derived, optional };

// One end of a range: a number, or a rule on other keys ("tank.length") that the reader resolves at read
// time. 0.0, never 0: a bare 0 would also read as a rule.
struct Bound {
  double value;
  std::string_view rule;
  Bound(double v) : value(v) {}                                                      // NOLINT: implicit
  Bound(const char* r) : value(std::numeric_limits<double>::quiet_NaN()), rule(r) {}  // NOLINT: implicit
  bool from_scene() const { return !rule.empty(); }
};

struct NumberRange {
  Bound lo = -std::numeric_limits<double>::infinity();
  Bound hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool inf_ok = false;  // `inf` is a legal value (a limit that is not there)
  bool contains(double v) const;
  // "> 0", "[0, 1]", "(0, 10]", "> 0, or inf (no limit)", "any finite number"; a bound from the scene as its
  // rule until it is resolved.
  std::string text() const;
};
NumberRange positive();
NumberRange non_negative();
NumberRange closed(Bound lo, Bound hi);
NumberRange open_closed(Bound lo, Bound hi);
NumberRange positive_or_inf();

struct IntegerRange {
  std::int64_t lo = 0, hi = 0;
  bool lo_from_scene = false;  // the reader supplies lo (the rule says when it differs from the table's)
  std::string text() const;    // "an integer in [lo, hi]"
};

// A fixed default: number, integer, boolean, or the text of a string or a choice.
using KeyValue = std::variant<std::monostate, double, std::int64_t, bool, std::string_view>;

struct SceneKey {
  std::string_view path;  // dotted; "[]" marks the entries of an array of tables: "gauge[].x"
  KeyType type = KeyType::number;
  std::vector<std::string_view> options = {};  // a choice's values, in the order messages list them
  KeyValue value = {};                          // the fixed default (Presence::defaulted)
  std::string_view derived = {};                // a default computed from other keys, in words
  std::string_view absent = {};                 // an optional key: what leaving it out means
  std::string_view unit = {};
  NumberRange range = {};       // a number's
  IntegerRange integers = {};   // an integer's
  std::string_view rule = {};   // what else the loader checks, or warns about, in words
  std::string_view meaning = {};
  std::string_view reference = {};  // the paper, where there is one

  Presence presence() const;
  std::string default_text() const;  // "1000", "\"ideal\"", "required", or the derived / absent text
  std::string allowed_text() const;  // the range (with rules from the scene), choices, and the rule
};
std::string_view type_name(KeyType t);

// The keys of the core sections (tank, fluid, numerics, time, outputs, gauges, damping), in the order the
// docs list them. Sections outside io (the paddle, coupling/) declare theirs (SceneSection::keys).
std::span<const SceneKey> core_scene_keys();

// "gauge[3].velocity_heights" -> "gauge[].velocity_heights": the path a key has in the table.
std::string schema_path(std::string_view path);
const SceneKey* find_key(std::span<const SceneKey> table, std::string_view schema);

}  // namespace sphflume
