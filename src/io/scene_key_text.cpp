// The key table as a listing and as markdown.
#include "sphflume/io/scene_key_text.hpp"

#include <algorithm>

namespace sphflume {
namespace {

// A markdown cell: `|` would end it.
std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string typed(const SceneKey& k) {
  std::string t(type_name(k.type));
  if (!k.unit.empty()) t += " [" + std::string(k.unit) + "]";
  return t;
}

std::string padded(std::string s, std::size_t width) {
  s.resize(std::max(s.size(), width), ' ');
  return s;
}

}  // namespace

std::vector<const SceneKey*> keys_under(std::span<const SceneKey> table, std::string_view prefix) {
  const std::string p = schema_path(prefix);
  std::vector<const SceneKey*> out;
  for (const SceneKey& k : table) {
    const std::string_view path = k.path;
    if (p.empty() || path == p || path.starts_with(p + ".") || path.starts_with(p + "[]."))
      out.push_back(&k);
  }
  return out;
}

std::string key_listing(const std::vector<const SceneKey*>& keys) {
  std::size_t path_width = 0, type_width = 0, default_width = 0;
  for (const SceneKey* k : keys) {
    path_width = std::max(path_width, k->path.size());
    type_width = std::max(type_width, typed(*k).size());
    default_width = std::max(default_width, std::min<std::size_t>(k->default_text().size() + 8, 30));
  }
  std::string out;
  for (const SceneKey* k : keys) {
    const std::string def = k->presence() == Presence::required ? "required" : "default " + k->default_text();
    const std::string allowed = k->allowed_text();
    std::string line = padded(std::string(k->path), path_width) + "  " + padded(typed(*k), type_width) + "  " +
                       padded(def, default_width) + "  ";
    if (!allowed.empty()) line += "allowed " + allowed + "  ";
    line += std::string(k->meaning);
    if (!k->reference.empty()) line += " (" + std::string(k->reference) + ")";
    out += line + "\n";
  }
  return out;
}

std::string markdown_row(const SceneKey& k) {
  return "| `" + std::string(k.path) + "` | " + cell(k.meaning) + " | " + std::string(type_name(k.type)) + " | " +
         cell(k.unit) + " | " + cell(k.default_text()) + " | " + cell(k.allowed_text()) + " | " + cell(k.reference) +
         " |";
}

std::string key_markdown(const std::vector<const SceneKey*>& keys) {
  std::string out(key_markdown_header);
  for (const SceneKey* k : keys) out += markdown_row(*k) + "\n";
  return out;
}

}  // namespace sphflume
