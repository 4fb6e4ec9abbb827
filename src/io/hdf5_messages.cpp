#include "sphflume/io/hdf5_messages.hpp"

#include <hdf5.h>

namespace sphflume {

void silence_hdf5_error_stack() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace sphflume
