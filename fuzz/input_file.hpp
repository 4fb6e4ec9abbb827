#pragma once
// The readers under fuzz take a path, not bytes: each input is written to one file per process (libFuzzer runs
// one input at a time in a process, and parallel jobs are separate processes).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <unistd.h>

namespace sphflume::fuzz {

inline std::string write_input_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  std::string path = "/tmp/sphflume_fuzz_";
  path += std::to_string(::getpid());
  path += suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace sphflume::fuzz
