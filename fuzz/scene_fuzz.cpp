// The scene reader with every section (core, paddle, references) and `--set`. An input is a scene's TOML text,
// optionally followed by a line "%%" and then one `--set` override (key.path=value) per line. Relative files
// a scene names resolve against the working directory (the fuzz script runs in cases/, so the shipped data
// files are found).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "expected_errors.hpp"
#include "sphflume/coupling/flume_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  std::string text(all);
  std::vector<std::string> overrides;
  if (const auto cut = all.find("\n%%\n"); cut != std::string_view::npos) {
    text = std::string(all.substr(0, cut + 1));
    std::string_view rest = all.substr(cut + 4);
    while (!rest.empty()) {
      const auto end = rest.find('\n');
      overrides.emplace_back(rest.substr(0, end));
      rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    }
  }
  sphflume::fuzz::expect_clear_error([&] { sphflume::load_flume_scene_text(text, "fuzz.toml", overrides); });
  return 0;
}
