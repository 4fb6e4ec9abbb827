#pragma once
// What every key table must satisfy: for the core's part (tests/io) and for the whole table with every
// section (tests/coupling).
#include <algorithm>
#include <cmath>
#include <set>
#include <span>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "sphflume/io/scene_keys.hpp"

namespace sphflume::testing {

// A fixed default of the key's type, inside its range where the range is fixed.
inline void expect_default_fits(const SceneKey& k) {
  switch (k.type) {
    case KeyType::number: {
      const auto* v = std::get_if<double>(&k.value);
      ASSERT_NE(v, nullptr) << "the default of a number is a double";
      const bool fixed = !k.range.lo.from_scene() && !k.range.hi.from_scene();
      if (fixed) {
        EXPECT_TRUE(k.range.contains(*v) || (k.range.inf_ok && *v == INFINITY)) << *v;
      }
      break;
    }
    case KeyType::integer: {
      const auto* v = std::get_if<std::int64_t>(&k.value);
      ASSERT_NE(v, nullptr) << "the default of an integer is an int64";
      EXPECT_TRUE(*v >= k.integers.lo && *v <= k.integers.hi) << *v;
      break;
    }
    case KeyType::boolean: EXPECT_TRUE(std::holds_alternative<bool>(k.value)); break;
    case KeyType::choice: {
      const auto* v = std::get_if<std::string_view>(&k.value);
      ASSERT_NE(v, nullptr);
      EXPECT_NE(std::find(k.options.begin(), k.options.end(), *v), k.options.end()) << *v << " is not an option";
      break;
    }
    case KeyType::string: EXPECT_TRUE(std::holds_alternative<std::string_view>(k.value)); break;
    default: ADD_FAILURE() << "a table or an array has no fixed default";
  }
}

// Each path once, below a declared table (or array of tables, for "name[].key"), with a meaning; choices
// with distinct options; fixed defaults that fit; ranges only where the type has them.
inline void expect_well_formed(std::span<const SceneKey> table) {
  std::set<std::string_view> paths;
  for (const SceneKey& k : table) {
    SCOPED_TRACE(std::string(k.path));
    EXPECT_TRUE(paths.insert(k.path).second) << "declared twice";
    EXPECT_FALSE(k.meaning.empty()) << "no meaning";
    EXPECT_EQ(schema_path(k.path), k.path) << "a path in the table has no indices";
    if (const auto dot = k.path.rfind('.'); dot != std::string_view::npos) {
      std::string_view parent = k.path.substr(0, dot);
      const bool entry = parent.ends_with("[]");
      if (entry) parent.remove_suffix(2);
      const SceneKey* p = find_key(table, parent);
      ASSERT_NE(p, nullptr) << "its table '" << parent << "' is not declared";
      EXPECT_EQ(p->type, entry ? KeyType::tables : KeyType::table) << "'" << parent << "' has the wrong type";
    }
    if (k.type == KeyType::choice) {
      EXPECT_GE(k.options.size(), 2u);
      EXPECT_EQ(std::set<std::string_view>(k.options.begin(), k.options.end()).size(), k.options.size());
    } else {
      EXPECT_TRUE(k.options.empty()) << "options on a " << type_name(k.type);
    }
    if (k.presence() == Presence::defaulted) expect_default_fits(k);
    EXPECT_FALSE(!k.derived.empty() && !k.absent.empty()) << "derived and absent both given";
  }
}

}  // namespace sphflume::testing
