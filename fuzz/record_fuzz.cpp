// A measured gauge record as [paddle.wave] kind = "record" reads it (the table reader, the row checks, the
// linear inversion to the paddle), and as `sphflume spectrum` reads a CSV (the app's CSV reader and its
// uniform-step check). Columns "t" and "eta"; the gauge 2 m in front of the paddle in 0.5 m of water.
#include <cstddef>
#include <cstdint>

#include "app/csv_table.hpp"
#include "expected_errors.hpp"
#include "input_file.hpp"
#include "sphflume/coupling/file_wave.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphflume::fuzz::write_input_file(data, size, "_record.csv");
  sphflume::FileWaveRequest q;
  q.file = path;
  q.column = "eta";
  q.gauge_x = 2.0;
  sphflume::wavegen::WaveInput in;
  in.depth = 0.5;
  in.ramp_duration = 1.0;
  sphflume::PaddleFileWave out;
  sphflume::fuzz::expect_clear_error([&] { sphflume::read_record_file(q, in, out); });
  sphflume::fuzz::expect_clear_error([&] {
    const auto table = sphflume::app::read_csv(path);
    sphflume::app::uniform_step(table);
  });
  return 0;
}
