#include "app/atomic_write.hpp"

#include <fstream>
#include <stdexcept>

namespace sphflume::app {

void write_atomically(const std::filesystem::path& p, const std::string& text) {
  const auto tmp = p.string() + ".part";
  {
    std::ofstream o(tmp);
    o << text;
    if (!o) throw std::runtime_error(tmp + ": cannot write");
  }
  std::filesystem::rename(tmp, p);
}

}  // namespace sphflume::app
