#pragma once
// std::vector <-> HDF5 datasets and scalar attributes, for the two files the core writes (particles.h5,
// checkpoint.h5). Every failure throws std::runtime_error naming the file and the object.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <hdf5.h>

namespace sphflume::h5 {

// Closes an HDF5 handle (file, group) on every way out; id < 0 (a failed open) is left alone.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { if (id >= 0) close(id); }
};

template <class T> hid_t native_type();
template <> inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> inline hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t native_type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <> inline hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }

// A dataset of data.size() / cols rows and `cols` columns (1: a plain vector); zero rows allowed.
template <class T>
void write_array(hid_t loc, const std::string& name, const std::vector<T>& data, hsize_t cols = 1) {
  hsize_t dims[2] = {data.size() / cols, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t ds = H5Dcreate2(loc, name.c_str(), native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t w = ds < 0 || data.empty() ? 0 : H5Dwrite(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  if (ds < 0 || w < 0) throw std::runtime_error("HDF5: cannot write dataset " + name);
}

// The whole dataset, flattened row by row; `file` names it in the error.
template <class T>
std::vector<T> read_array(hid_t loc, const std::string& name, const std::string& file) {
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(file + ": no dataset " + name);
  const hid_t ds = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(file + ": cannot open dataset " + name);
  const hid_t space = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  // The files sphflume writes store their datasets whole and uncompressed: a dataset claiming more values
  // than the file has bytes is a damaged header, refused before its vector is allocated.
  const hid_t ftype = H5Dget_type(ds);
  const std::size_t value_bytes = ftype < 0 ? 0 : H5Tget_size(ftype);
  if (ftype >= 0) H5Tclose(ftype);
  const hid_t fid = H5Iget_file_id(ds);
  hsize_t file_bytes = 0;
  if (fid < 0 || H5Fget_filesize(fid, &file_bytes) < 0) file_bytes = 0;
  if (fid >= 0) H5Fclose(fid);
  if (n < 0 || value_bytes == 0 || static_cast<double>(n) * static_cast<double>(value_bytes) > static_cast<double>(file_bytes)) {
    H5Dclose(ds);
    throw std::runtime_error(file + ": dataset " + name + " claims " + std::to_string(n) + " values of " +
                             std::to_string(value_bytes) + " bytes in a file of " + std::to_string(file_bytes) +
                             " bytes: a damaged file");
  }
  std::vector<T> out(n > 0 ? static_cast<std::size_t>(n) : 0);
  const herr_t r = out.empty() ? 0 : H5Dread(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Dclose(ds);
  if (r < 0) throw std::runtime_error(file + ": cannot read dataset " + name);
  return out;
}

template <class T>
void write_attribute(hid_t loc, const std::string& name, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name.c_str(), native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t w = a < 0 ? -1 : H5Awrite(a, native_type<T>(), &value);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  if (w < 0) throw std::runtime_error("HDF5: cannot write attribute " + name);
}

template <class T>
T read_attribute(hid_t loc, const std::string& name, const std::string& file) {
  if (H5Aexists(loc, name.c_str()) <= 0) throw std::runtime_error(file + ": no attribute " + name);
  const hid_t a = H5Aopen(loc, name.c_str(), H5P_DEFAULT);
  T value{};
  const herr_t r = a < 0 ? -1 : H5Aread(a, native_type<T>(), &value);
  if (a >= 0) H5Aclose(a);
  if (r < 0) throw std::runtime_error(file + ": cannot read attribute " + name);
  return value;
}

}  // namespace sphflume::h5
