#pragma once
// What identifies a resolved scene for resuming a run: every value the run depends on, after the loader
// resolved it (defaults, h from h_over_dx, c0 from the depth, the paddle's depth from the tank) and after any
// program changed it (the transfer study's tank, gauges, wave and duration per period). Not the file's text
// or path, nor what `sphflume check` prints: a comment, a reordered table or a reworded report keeps a
// checkpoint valid; any changed value refuses it.
#include <cstdint>
#include <string>
#include <string_view>

#include "sphflume/io/scene.hpp"

namespace sphflume {

// One line "path = value" per resolved value (numbers with 17 significant digits), in a fixed order.
std::string resolved_scene_text(const Scene& s);

// fnv1a64 (hex) of resolved_scene_text less the scene's name.
std::string scene_fingerprint(const Scene& s);

// 64-bit FNV-1a of the bytes, as 16 hex digits.
std::string fnv1a64_hex(const std::string& bytes);
// The same hash fed in pieces: h = fnv1a64(piece, h), starting from the offset basis (a file read in blocks).
inline constexpr std::uint64_t fnv1a64_basis = 14695981039346656037ull;
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = fnv1a64_basis);

}  // namespace sphflume
