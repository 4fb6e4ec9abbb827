#pragma once
// A whole output file or none: the text is written next to its final name and renamed once complete, so a
// stopped or failed write leaves no half file.
#include <filesystem>
#include <string>

namespace sphflume::app {

void write_atomically(const std::filesystem::path& p, const std::string& text);

}  // namespace sphflume::app
