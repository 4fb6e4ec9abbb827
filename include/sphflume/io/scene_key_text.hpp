#pragma once
// The key table as text: the listing `sphflume keys [PREFIX]` prints, and the markdown tables of
// docs/scene.md and docs/scene_paddle.md (`sphflume keys --markdown PREFIX`, checked against the docs by a test).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sphflume/io/scene_keys.hpp"

namespace sphflume {

// The keys at or below `prefix` ("paddle.wave", "gauge", "gauge[0]"), in table order; all for "", none for a
// prefix that names no key.
std::vector<const SceneKey*> keys_under(std::span<const SceneKey> table, std::string_view prefix);

// One line per key: path, type [unit], default, allowed, meaning (reference).
std::string key_listing(const std::vector<const SceneKey*>& keys);

// A markdown table: the header, then one row per key.
inline constexpr std::string_view key_markdown_header =
    "| key | meaning | type | unit | default | allowed | reference |\n|---|---|---|---|---|---|---|\n";
std::string markdown_row(const SceneKey& k);  // "| `path` | ... |", no newline
std::string key_markdown(const std::vector<const SceneKey*>& keys);

}  // namespace sphflume
