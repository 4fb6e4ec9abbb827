// The key table's model: ranges and their text, defaults as text, lookup by schema path.
#include "sphflume/io/scene_keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sphflume {

std::string fmt_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

namespace {
const double inf = std::numeric_limits<double>::infinity();

std::string bound_text(const Bound& b) { return std::isnan(b.value) ? std::string(b.rule) : fmt_num(b.value); }
}  // namespace

bool NumberRange::contains(double v) const {
  return (lo_open ? v > lo.value : v >= lo.value) && (hi_open ? v < hi.value : v <= hi.value);
}

std::string NumberRange::text() const {
  const bool no_lo = std::isinf(lo.value), no_hi = std::isinf(hi.value);
  const std::string l = bound_text(lo), h = bound_text(hi);
  if (inf_ok) return std::string(lo_open ? "> " : ">= ") + l + ", or inf (no limit)";
  if (no_lo && no_hi) return "any finite number";
  if (no_hi) return std::string(lo_open ? "> " : ">= ") + l;
  if (no_lo) return std::string(hi_open ? "< " : "<= ") + h;
  return std::string(lo_open ? "(" : "[") + l + ", " + h + (hi_open ? ")" : "]");
}

NumberRange positive() { return {0.0, inf, true, false}; }
NumberRange non_negative() { return {0.0, inf, false, false}; }
NumberRange closed(Bound lo, Bound hi) { return {lo, hi, false, false}; }
NumberRange open_closed(Bound lo, Bound hi) { return {lo, hi, true, false}; }
NumberRange positive_or_inf() { return {0.0, inf, true, false, true}; }

std::string IntegerRange::text() const {
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

Presence SceneKey::presence() const {
  if (!std::holds_alternative<std::monostate>(value)) return Presence::defaulted;
  if (!derived.empty()) return Presence::derived;
  if (!absent.empty()) return Presence::optional;
  return Presence::required;
}

namespace {
// A default as the docs write it: 1e-7, not %g's 1e-07.
std::string doc_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt_num(v);
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    s = mantissa + "e" + (negative ? "-" : "") + exponent;
  }
  return s;
}

std::string value_text(const KeyValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return doc_number(*d);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string_view>(&v)) {
    std::string quoted(1, '"');
    quoted.append(*s).push_back('"');
    return quoted;
  }
  return "";
}
}  // namespace

std::string SceneKey::default_text() const {
  switch (presence()) {
    case Presence::defaulted: return value_text(value);
    case Presence::derived: return std::string(derived);
    case Presence::optional: return std::string(absent);
    default: return "required";
  }
}

std::string SceneKey::allowed_text() const {
  std::string text;
  switch (type) {
    case KeyType::number: text = range.text(); break;
    case KeyType::integer: text = integers.text(); break;
    case KeyType::boolean: text = "true, false"; break;
    case KeyType::choice:
      for (const auto& o : options) text += (text.empty() ? "\"" : ", \"") + std::string(o) + "\"";
      break;
    default: break;
  }
  if (!rule.empty()) text += (text.empty() ? "" : "; ") + std::string(rule);
  return text;
}

std::string_view type_name(KeyType t) {
  switch (t) {
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::string: return "string";
    case KeyType::choice: return "choice";
    case KeyType::table: return "table";
    case KeyType::tables: return "array of tables";
    default: return "array";
  }
}

std::string schema_path(std::string_view path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::size_t close = path[i] == '[' ? path.find(']', i) : std::string_view::npos;
    if (close == std::string_view::npos) {
      out += path[i];
    } else {
      out += "[]";
      i = close;
    }
  }
  return out;
}

const SceneKey* find_key(std::span<const SceneKey> table, std::string_view schema) {
  const auto it = std::find_if(table.begin(), table.end(), [&](const SceneKey& k) { return k.path == schema; });
  return it == table.end() ? nullptr : &*it;
}

}  // namespace sphflume
