// The checkpoint reader (`sphflume run --resume`) on whatever file sits where checkpoint.h5 should be.
#include <cstddef>
#include <cstdint>

#include "expected_errors.hpp"
#include "input_file.hpp"
#include "sphflume/io/checkpoint.hpp"
#include "sphflume/io/hdf5_messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (sphflume::silence_hdf5_error_stack(), true);
  (void)quiet;
  const std::string path = sphflume::fuzz::write_input_file(data, size, "_checkpoint.h5");
  sphflume::fuzz::expect_clear_error([&] { sphflume::read_checkpoint(path); });
  return 0;
}
