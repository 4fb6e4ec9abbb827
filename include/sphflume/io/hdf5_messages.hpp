#pragma once
// HDF5 prints its own error stack (tens of lines) on every failing call unless told not to; sphflume's
// readers and writers check each call and throw one message naming the file and the object instead
// (hdf5_arrays.hpp), so the program turns the stack off once at start.
namespace sphflume {

void silence_hdf5_error_stack();

}  // namespace sphflume
