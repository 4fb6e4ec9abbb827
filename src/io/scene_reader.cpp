// The generic scene reader over toml++: typed reads checked against the key table, the unknown-key pass,
// node lookup and --set overrides.
#include "sphflume/io/scene_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

std::string toml_type_name(const toml::node& n) {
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

// A reader asking the table for what it does not hold: the reader and the table disagree.
[[noreturn]] void table_mismatch(std::string_view path, const std::string& what) {
  throw std::logic_error("scene key '" + std::string(path) + "': " + what + " (the reader and the key table disagree)");
}

// The table's range with the bounds it leaves to the scene filled in.
NumberRange resolved(const SceneKey& k, const FromScene& s) {
  NumberRange r = k.range;
  auto fill = [&](Bound& b, const std::optional<double>& v, const char* end) {
    if (b.from_scene() != v.has_value())
      table_mismatch(k.path, std::string("the ") + end + " bound is " +
                                 (b.from_scene() ? "a rule the reader must resolve" : "fixed by the table"));
    if (v) b.value = *v;
  };
  fill(r.lo, s.lo, "lower");
  fill(r.hi, s.hi, "upper");
  return r;
}

// The default a reader applies: the table's, or the derived one the reader computed.
template <class V, class D>
std::optional<V> default_of(const SceneKey& k, const std::optional<D>& derived) {
  const Presence p = k.presence();
  if ((p == Presence::derived) != derived.has_value())
    table_mismatch(k.path, p == Presence::derived ? "its default is derived: the reader must give it"
                                                  : "its default is the table's, not the reader's");
  if (p == Presence::optional) table_mismatch(k.path, "it has no default: read it as an optional key");
  if (p == Presence::derived) return static_cast<V>(*derived);
  if (p == Presence::required) return std::nullopt;
  const V* v = std::get_if<V>(&k.value);
  if (!v) table_mismatch(k.path, "its default in the table is not of its type");
  return *v;
}

}  // namespace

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

double SceneReader::checked_number(const toml::node& n, const std::string& path, const NumberRange& r) const {
  if (!n.is_number())
    fail(&n, path, "= " + node_text(n) + " (" + toml_type_name(n) + "): expected a number " + r.text());
  const double v = n.value<double>().value();
  const bool finite_or_allowed_inf = std::isfinite(v) || (r.inf_ok && v == INFINITY);
  if (!finite_or_allowed_inf || !r.contains(v)) fail(&n, path, "= " + node_text(n) + ": allowed " + r.text());
  return v;
}

SceneReader::SceneReader(std::string file, const toml::table& root, std::vector<SceneKey> table)
    : file_(std::move(file)), root_(root), table_(std::move(table)) {
  for (const SceneKey& k : table_) by_path_[std::string(k.path)] = &k;
}

std::string SceneReader::where(const toml::node* n) const {
  if (n && n->source().begin.line > 0)
    return file_ + ":" + std::to_string(n->source().begin.line) + ":" + std::to_string(n->source().begin.column);
  return file_ + " (--set)";
}

void SceneReader::fail(const toml::node* n, const std::string& key, const std::string& msg) const {
  throw SceneError(where(n) + ": key '" + key + "' " + msg);
}

const SceneKey& SceneReader::declared(const std::string& path, KeyType as) const {
  const std::string schema = schema_path(path);
  const auto it = by_path_.find(schema);
  if (it == by_path_.end()) table_mismatch(schema, "read, but not declared in the key table");
  if (it->second->type != as)
    table_mismatch(schema, "declared a " + std::string(type_name(it->second->type)) + ", read as a " +
                               std::string(type_name(as)));
  return *it->second;
}

const toml::node* SceneReader::get(const toml::table& t, const std::string& prefix, const std::string& key) {
  known_[prefix].insert(key);
  read_.insert(join(prefix, key));
  return t.get(key);
}

double SceneReader::number(const toml::table& t, const std::string& prefix, const std::string& key, FromScene s) {
  const std::string path = join(prefix, key);
  const SceneKey& k = declared(path, KeyType::number);
  const NumberRange r = resolved(k, s);
  const std::optional<double> def = default_of<double>(k, s.def);
  const toml::node* n = get(t, prefix, key);
  if (!n) {
    if (!def) fail(&t, path, "is missing: a number " + r.text() + " is required");
    return *def;
  }
  return checked_number(*n, path, r);
}

std::optional<double> SceneReader::optional_number(const toml::table& t, const std::string& prefix,
                                                   const std::string& key, FromScene s) {
  const std::string path = join(prefix, key);
  const SceneKey& k = declared(path, KeyType::number);
  if (k.presence() != Presence::optional) table_mismatch(k.path, "it has a default: read it as a number");
  const NumberRange r = resolved(k, s);
  const toml::node* n = get(t, prefix, key);
  if (!n) return std::nullopt;
  return checked_number(*n, path, r);
}

std::int64_t SceneReader::integer(const toml::table& t, const std::string& prefix, const std::string& key,
                                  IntegerFromScene s) {
  const std::string path = join(prefix, key);
  const SceneKey& k = declared(path, KeyType::integer);
  IntegerRange range = k.integers;
  if (range.lo_from_scene != s.lo.has_value())
    table_mismatch(k.path, range.lo_from_scene ? "the lower bound is the reader's to give" : "its bounds are fixed");
  if (s.lo) range.lo = *s.lo;
  const std::optional<std::int64_t> def = default_of<std::int64_t>(k, s.def);
  const std::string allowed = range.text();
  const toml::node* n = get(t, prefix, key);
  if (!n) {
    if (!def) fail(&t, path, "is missing: " + allowed + " is required");
    return *def;
  }
  if (!n->is_integer()) fail(n, path, "= " + node_text(*n) + " (" + toml_type_name(*n) + "): expected " + allowed);
  const auto v = n->value<std::int64_t>().value();
  if (v < range.lo || v > range.hi) fail(n, path, "= " + node_text(*n) + ": allowed " + allowed);
  return v;
}

bool SceneReader::boolean(const toml::table& t, const std::string& prefix, const std::string& key) {
  const std::string path = join(prefix, key);
  const std::optional<bool> def = default_of<bool>(declared(path, KeyType::boolean), std::optional<bool>());
  const toml::node* n = get(t, prefix, key);
  if (!n) {
    if (!def) fail(&t, path, "is missing: true or false is required");
    return *def;
  }
  if (!n->is_boolean())
    fail(n, path, "= " + node_text(*n) + " (" + toml_type_name(*n) + "): expected true or false");
  return n->value<bool>().value();
}

std::string SceneReader::string(const toml::table& t, const std::string& prefix, const std::string& key,
                                std::optional<std::string> derived) {
  const std::string path = join(prefix, key);
  const auto def = default_of<std::string_view>(declared(path, KeyType::string), derived);
  const toml::node* n = get(t, prefix, key);
  if (!n) {
    if (!def) fail(&t, path, "is missing: a string is required");
    return derived ? *derived : std::string(*def);
  }
  if (!n->is_string()) fail(n, path, "= " + node_text(*n) + " (" + toml_type_name(*n) + "): expected a string");
  return n->value<std::string>().value();
}

std::size_t SceneReader::choice_index(const toml::table& t, const std::string& prefix, const std::string& key,
                                      std::size_t values) {
  const std::string path = join(prefix, key);
  const SceneKey& k = declared(path, KeyType::choice);
  if (k.options.size() != values)
    table_mismatch(k.path, std::to_string(k.options.size()) + " options in the table, " + std::to_string(values) +
                               " values in the reader");
  std::string allowed;
  for (const auto& o : k.options) allowed += (allowed.empty() ? "\"" : ", \"") + std::string(o) + "\"";
  const toml::node* n = get(t, prefix, key);
  if (!n) {
    const auto def = default_of<std::string_view>(k, std::optional<std::string_view>());
    if (!def) fail(&t, path, "is missing: one of " + allowed + " is required");
    for (std::size_t i = 0; i < k.options.size(); ++i)
      if (k.options[i] == *def) return i;
    table_mismatch(k.path, "its default is not one of its options");
  }
  if (n->is_string())
    for (std::size_t i = 0; i < k.options.size(); ++i)
      if (n->value<std::string>().value() == k.options[i]) return i;
  fail(n, path, "= " + node_text(*n) + ": allowed " + allowed);
}

const toml::table& SceneReader::table(const toml::table& t, const std::string& prefix, const std::string& key) {
  const std::string path = join(prefix, key);
  declared(path, KeyType::table);
  const toml::node* n = get(t, prefix, key);
  if (!n) return empty_;
  if (!n->is_table()) fail(n, path, "= " + node_text(*n) + ": expected a table [" + path + "]");
  return *n->as_table();
}

const toml::table& SceneReader::required_table(const std::string& key, const std::string& what) {
  if (declared(key, KeyType::table).presence() != Presence::required)
    table_mismatch(key, "read as a required table, declared with a default");
  const toml::table& t = table(root_, "", key);
  if (!has(root_, key)) fail(&root_, key, "is missing: a table [" + key + "] with " + what + " is required");
  return t;
}

const toml::array* SceneReader::tables(const toml::table& t, const std::string& prefix, const std::string& key) {
  const std::string path = join(prefix, key);
  declared(path, KeyType::tables);
  const toml::node* n = get(t, prefix, key);
  if (!n) return nullptr;
  const auto* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables()) fail(n, path, "must be written as [[" + path + "]] tables");
  return arr;
}

const toml::node* SceneReader::node(const toml::table& t, const std::string& prefix, const std::string& key,
                                    KeyType as) {
  declared(join(prefix, key), as);
  return get(t, prefix, key);
}

void SceneReader::reject_unknown(const toml::table& t, const std::string& prefix) const {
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

std::vector<std::string> SceneReader::keys() const {
  std::vector<std::string> out;
  for (const auto& [prefix, names] : known_)
    for (const auto& n : names) out.push_back(join(prefix, n));
  std::sort(out.begin(), out.end());
  return out;
}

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
      const std::string digits = name.substr(b + 1, name.size() >= b + 2 ? name.size() - b - 2 : 0);
      std::size_t entry = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), entry);
      if (name.back() != ']' || digits.empty() || ec != std::errc{} || end != digits.data() + digits.size())
        throw SceneError("--set '" + assignment + "': '" + name + "': allowed an entry by its 0-based number, e.g. " +
                         name.substr(0, b) + "[0]");
      index = entry;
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
      using V = std::decay_t<decltype(val)>;
      if constexpr (toml::is_value<V>) fresh.insert("v", val.get());
    });
    t->insert_or_assign(parts.back(), *fresh.get("v"));
  } else {
    t->insert_or_assign(parts.back(), v);
  }
}

}  // namespace sphflume
