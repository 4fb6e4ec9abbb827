#pragma once
// The generic scene reader the section readers read their keys with (the core's in src/io, the paddle's in
// coupling/). Every key is looked up in the key table (scene_keys.hpp): its type, default and static range
// come from there, the reader supplies only what depends on other keys (FromScene), and a key the table does
// not declare, or declares otherwise, is a programming error (std::logic_error). Every lookup is recorded,
// so that what is left over is an unknown key and messages name file:line:column, key, value and what is
// allowed.
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sphflume/io/scene_keys.hpp"

namespace sphflume {

// A node's value as messages show it: strings quoted, floats in their shortest exact form.
std::string node_text(const toml::node& n);
// The node at a dotted key path below root; when the key is absent (a default was used), the deepest table
// on the path that exists, so that a message still points at the right place. `exact` says which it is.
const toml::node* node_at(const toml::table& root, const std::string& path, bool& exact);
const toml::node* node_at(const toml::table& root, const std::string& path);

// --set a.b[0].c=value: navigate (creating tables) and assign the TOML-parsed value (a bare word is a
// string). The assigned value has no source position, so that messages about it say "(--set)".
void apply_override(toml::table& root, const std::string& assignment);

// What the table leaves to the scene: a bound the table gives as a rule, a derived default.
struct FromScene {
  std::optional<double> lo = std::nullopt, hi = std::nullopt, def = std::nullopt;
};
struct IntegerFromScene {
  std::optional<std::int64_t> lo = std::nullopt, def = std::nullopt;
};

class SceneReader {
 public:
  SceneReader(std::string file, const toml::table& root, std::vector<SceneKey> table);
  SceneReader(const SceneReader&) = delete;
  SceneReader& operator=(const SceneReader&) = delete;

  const toml::table& root() const { return root_; }
  const std::string& file() const { return file_; }
  std::string where(const toml::node* n) const;  // file:line:column, or "file (--set)"
  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& msg) const;

  // Each reads `key` of table `t`, whose dotted path is `prefix` ("gauge[2]" for an entry of [[gauge]]).
  double number(const toml::table& t, const std::string& prefix, const std::string& key, FromScene s = {});
  // A key without a default (Presence::optional): nullopt when absent.
  std::optional<double> optional_number(const toml::table& t, const std::string& prefix, const std::string& key,
                                        FromScene s = {});
  std::int64_t integer(const toml::table& t, const std::string& prefix, const std::string& key,
                       IntegerFromScene s = {});
  bool boolean(const toml::table& t, const std::string& prefix, const std::string& key);
  std::string string(const toml::table& t, const std::string& prefix, const std::string& key,
                     std::optional<std::string> derived = std::nullopt);
  // A choice, mapped to the value at the same place in `values` as its name in the table's options.
  template <class E>
  E choice(const toml::table& t, const std::string& prefix, const std::string& key, std::initializer_list<E> values) {
    return values.begin()[choice_index(t, prefix, key, values.size())];
  }
  // A sub-table (empty when absent, so that its keys' defaults apply).
  const toml::table& table(const toml::table& t, const std::string& prefix, const std::string& key);
  // A top-level table the scene must have: "is missing: a table [key] with <what> is required".
  const toml::table& required_table(const std::string& key, const std::string& what);
  // [[key]] tables, each entry a table; nullptr when absent.
  const toml::array* tables(const toml::table& t, const std::string& prefix, const std::string& key);
  // The node of a key whose value the section checks itself (a bed, probe heights); nullptr when absent.
  const toml::node* node(const toml::table& t, const std::string& prefix, const std::string& key, KeyType as);
  bool has(const toml::table& t, const std::string& key) const { return t.contains(key); }

  // Every key present but never read is an error, listing what its table allows.
  void reject_unknown() const { reject_unknown(root_, ""); }
  // Every key looked up so far, as dotted paths (tables included), sorted.
  std::vector<std::string> keys() const;

 private:
  const toml::node* get(const toml::table& t, const std::string& prefix, const std::string& key);
  double checked_number(const toml::node& n, const std::string& path, const NumberRange& r) const;
  const SceneKey& declared(const std::string& path, KeyType as) const;
  std::size_t choice_index(const toml::table& t, const std::string& prefix, const std::string& key, std::size_t n);
  void reject_unknown(const toml::table& t, const std::string& prefix) const;

  std::string file_;
  const toml::table& root_;
  std::vector<SceneKey> table_;
  std::map<std::string, const SceneKey*> by_path_;
  std::map<std::string, std::set<std::string>> known_;
  std::set<std::string> read_;
  toml::table empty_;
};

}  // namespace sphflume
