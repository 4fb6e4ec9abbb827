// A logged paddle motion as [paddle.wave] kind = "motion" reads it: time "t", displacement "x" in centimetres
// and velocity "u" when the file has that column, each file's time at t = 0 its first.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "expected_errors.hpp"
#include "input_file.hpp"
#include "sphflume/coupling/file_wave.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphflume::fuzz::write_input_file(data, size, "_motion.txt");
  sphflume::FileWaveRequest q;
  q.file = path;
  q.column = "x";
  q.scale = 0.01;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.substr(0, text.find('\n')).find('u') != std::string_view::npos) q.velocity_column = "u";
  sphflume::wavegen::WaveInput in;
  in.depth = 0.7;
  in.ramp_duration = 2.0;
  sphflume::PaddleFileWave out;
  sphflume::fuzz::expect_clear_error([&] { sphflume::read_motion_file(q, in, out); });
  return 0;
}
