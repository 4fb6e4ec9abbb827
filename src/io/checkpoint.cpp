#include "sphflume/io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "hdf5_arrays.hpp"
#include "sphflume/io/scene_fingerprint.hpp"

namespace sphflume {

namespace {

constexpr std::int32_t format_version = 3;  // the layout below, k and epsilon and the breaking events included

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// The state's arrays of doubles by dataset name, one list for writing and reading (S: const or not).
template <class S>
auto double_arrays(S& s) {
  using V = decltype(&s.x);
  return std::array<std::pair<const char*, V>, 13>{{{"x", &s.x}, {"z", &s.z}, {"u", &s.u}, {"w", &s.w},
      {"rho", &s.rho}, {"normal_x", &s.normal_x}, {"normal_z", &s.normal_z}, {"rest_x", &s.rest_x},
      {"rest_z", &s.rest_z}, {"paddle_record", &s.paddle_record}, {"turbulence_k", &s.turbulence_k},
      {"turbulence_epsilon", &s.turbulence_epsilon}, {"breaking_event_start", &s.breaking_event_start}}};
}

// The checksum trailer: the HDF5 library trusts the file it parses (a damaged header can send it reading
// out of bounds), so a checkpoint carries, after the HDF5 bytes, a magic word and the FNV-1a 64 of those
// bytes, and a file whose trailer does not match never reaches HDF5. HDF5 ignores bytes past its end.
constexpr char trailer_magic[8] = {'S', 'P', 'H', 'F', 'C', 'K', 'S', 'M'};
constexpr std::size_t trailer_size = sizeof trailer_magic + sizeof(std::uint64_t);

// FNV-1a 64 of the first `bytes` bytes of the file, or nullopt when it cannot read them.
std::optional<std::uint64_t> file_fnv1a64(const std::string& path, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = fnv1a64_basis;
  std::vector<char> buf(1 << 20);
  while (bytes > 0 && in) {
    const auto want = static_cast<std::streamsize>(std::min<std::uintmax_t>(bytes, buf.size()));
    in.read(buf.data(), want);
    if (in.gcount() != want) return std::nullopt;
    h = fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(want)), h);
    bytes -= static_cast<std::uintmax_t>(want);
  }
  return h;
}

void append_checksum(const std::string& path) {
  const auto h = file_fnv1a64(path, std::filesystem::file_size(path));
  std::ofstream out(path, std::ios::binary | std::ios::app);
  if (!h || !out) throw std::runtime_error("cannot write the checksum");
  out.write(trailer_magic, sizeof trailer_magic);
  out.write(reinterpret_cast<const char*>(&*h), sizeof *h);
  out.close();
  if (!out) throw std::runtime_error("cannot write the checksum");
}

void verify_checksum(const std::string& path) {
  const std::uintmax_t size = std::filesystem::file_size(path);
  char tail[trailer_size] = {};
  std::ifstream in(path, std::ios::binary);
  if (size >= trailer_size) {
    in.seekg(static_cast<std::streamoff>(size - trailer_size));
    in.read(tail, trailer_size);
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, tail + sizeof trailer_magic, sizeof stored);
  if (size < trailer_size || !in || std::memcmp(tail, trailer_magic, sizeof trailer_magic) != 0)
    throw std::runtime_error(path + ": no checksum at its end: not a whole checkpoint of this build (damaged, cut "
                                    "short, or written by a build before checkpoints carried one): run again without --resume");
  if (file_fnv1a64(path, size - trailer_size) != stored)
    throw std::runtime_error(path + ": its bytes do not match its checksum: a damaged checkpoint: run again without --resume");
}

}  // namespace

void write_checkpoint(const std::string& path, const RunCheckpoint& c) {
  const std::string tmp = path + ".tmp";
  try {
    const h5::Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (f.id < 0) throw std::runtime_error("cannot create the file");
    const IntegratorState& s = c.state;
    h5::write_attribute(f.id, "format", format_version);
    h5::write_array(f.id, "fingerprint", bytes_of(c.fingerprint));
    h5::write_attribute(f.id, "t", s.t);
    h5::write_attribute(f.id, "steps", static_cast<std::int64_t>(s.steps));
    h5::write_attribute(f.id, "unshifted_time", s.unshifted_time);
    h5::write_attribute(f.id, "next_gauge", c.next_gauge);
    h5::write_attribute(f.id, "next_output", c.next_output);
    h5::write_attribute(f.id, "snapshots", static_cast<std::int32_t>(c.snapshots));
    h5::write_attribute(f.id, "dt_sum", c.dt_sum);
    h5::write_attribute(f.id, "dt_min", c.dt_min);
    h5::write_attribute(f.id, "dt_max", c.dt_max);
    h5::write_attribute(f.id, "wall_seconds", c.wall_seconds);
    h5::write_attribute(f.id, "segments", static_cast<std::int32_t>(c.segments));
    h5::write_attribute(f.id, "threads", static_cast<std::int32_t>(c.threads));
    h5::write_array(f.id, "build", bytes_of(c.build));
    for (auto [name, v] : double_arrays(s)) h5::write_array(f.id, name, *v);
    std::vector<std::uint8_t> kind(s.kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i) kind[i] = static_cast<std::uint8_t>(s.kind[i]);
    h5::write_array(f.id, "kind", kind);
    h5::write_array(f.id, "id", s.id);
    h5::write_array(f.id, "cell_of", s.cell_of);
    h5::write_array(f.id, "cell_start", s.cell_start);
    h5::write_array(f.id, "paddle_state", std::vector<double>{s.paddle.x, s.paddle.z, s.paddle.u, s.paddle.w,
                                                              s.paddle.ax, s.paddle.az});
    std::vector<double> removed;  // id, t, x, z, 1 if inside the bed
    for (const auto& r : c.removed)
      removed.insert(removed.end(), {static_cast<double>(r.id), r.t, r.x, r.z, r.where == "inside the bed" ? 1.0 : 0.0});
    h5::write_array(f.id, "removed", removed, 5);
    std::vector<double> density;  // deviation, t, x, z, id: fluid, then walls
    for (const DensityExtreme& e : {c.density.fluid, c.density.walls})
      density.insert(density.end(), {e.deviation, e.t, e.x, e.z, static_cast<double>(e.id)});
    h5::write_array(f.id, "density_extremes", density, 5);
    if (!c.breaking_record.empty()) h5::write_array(f.id, "breaking_record", c.breaking_record);
    h5::write_array(f.id, "gauge_t", c.gauge_t);
    std::vector<double> eta;
    for (const auto& g : c.gauge_eta) {
      if (g.size() != c.gauge_t.size()) throw std::runtime_error(tmp + ": a gauge series and its times differ in length");
      eta.insert(eta.end(), g.begin(), g.end());
    }
    h5::write_array(f.id, "gauge_eta", eta, c.gauge_t.empty() ? 1 : c.gauge_t.size());
    h5::write_attribute(f.id, "gauges", static_cast<std::int32_t>(c.gauge_eta.size()));
    if (H5Fflush(f.id, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(tmp + ": cannot flush the checkpoint");
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);  // the previous checkpoint, if any, stays whole
    throw std::runtime_error(tmp + ": " + e.what());
  }
  try {
    append_checksum(tmp);  // after the HDF5 file is closed: the checksum covers its final bytes
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);  // the previous checkpoint, if any, stays whole
    throw std::runtime_error(tmp + ": " + e.what());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(path + ": cannot replace the checkpoint: " + ec.message());
  }
}

RunCheckpoint read_checkpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no checkpoint (nothing to resume)");
  verify_checksum(path);
  // Asked first: H5Fopen on a foreign file would print HDF5's error stack before the exception says it once.
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error(path + ": not an HDF5 file");
  const h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (f.id < 0) throw std::runtime_error(path + ": cannot open the checkpoint");
  const auto version = h5::read_attribute<std::int32_t>(f.id, "format", path);
  if (version != format_version)
    throw std::runtime_error(path + ": checkpoint format " + std::to_string(version) + ", this build reads " +
                             std::to_string(format_version));
  RunCheckpoint c;
  IntegratorState& s = c.state;
  const auto fp = h5::read_array<std::uint8_t>(f.id, "fingerprint", path);
  c.fingerprint.assign(fp.begin(), fp.end());
  s.t = h5::read_attribute<double>(f.id, "t", path);
  s.steps = static_cast<long>(h5::read_attribute<std::int64_t>(f.id, "steps", path));
  s.unshifted_time = h5::read_attribute<double>(f.id, "unshifted_time", path);
  c.next_gauge = h5::read_attribute<double>(f.id, "next_gauge", path);
  c.next_output = h5::read_attribute<double>(f.id, "next_output", path);
  c.snapshots = h5::read_attribute<std::int32_t>(f.id, "snapshots", path);
  c.dt_sum = h5::read_attribute<double>(f.id, "dt_sum", path);
  c.dt_min = h5::read_attribute<double>(f.id, "dt_min", path);
  c.dt_max = h5::read_attribute<double>(f.id, "dt_max", path);
  c.wall_seconds = h5::read_attribute<double>(f.id, "wall_seconds", path);
  c.segments = h5::read_attribute<std::int32_t>(f.id, "segments", path);
  c.threads = h5::read_attribute<std::int32_t>(f.id, "threads", path);
  const auto build = h5::read_array<std::uint8_t>(f.id, "build", path);
  c.build.assign(build.begin(), build.end());
  for (auto [name, v] : double_arrays(s)) *v = h5::read_array<double>(f.id, name, path);
  for (std::uint8_t k : h5::read_array<std::uint8_t>(f.id, "kind", path)) {
    if (k > static_cast<std::uint8_t>(Kind::paddle)) throw std::runtime_error(path + ": kind " + std::to_string(k) + " unknown");
    s.kind.push_back(static_cast<Kind>(k));
  }
  s.id = h5::read_array<std::int32_t>(f.id, "id", path);
  s.cell_of = h5::read_array<std::uint32_t>(f.id, "cell_of", path);
  s.cell_start = h5::read_array<std::uint32_t>(f.id, "cell_start", path);
  const auto ps = h5::read_array<double>(f.id, "paddle_state", path);
  if (ps.size() != 6) throw std::runtime_error(path + ": paddle_state holds " + std::to_string(ps.size()) + " values, allowed 6");
  s.paddle = {ps[0], ps[1], ps[2], ps[3], ps[4], ps[5]};
  const auto removed = h5::read_array<double>(f.id, "removed", path);
  // Numbers stored as doubles that are integers in the run (-1: none yet): checked before the conversion.
  auto as_int = [&](double v, const char* what) {
    if (!(v >= -1.0 && v <= 2147483647.0)) throw std::runtime_error(path + ": " + what + " " + std::to_string(v) + " is not a particle id");
    return static_cast<int>(v);
  };
  for (std::size_t k = 0; k + 4 < removed.size(); k += 5)
    c.removed.push_back({as_int(removed[k], "removed"), removed[k + 1], removed[k + 2], removed[k + 3],
                         removed[k + 4] != 0.0 ? "inside the bed" : "outside the tank"});
  if (H5Lexists(f.id, "density_extremes", H5P_DEFAULT) > 0) {
    const auto d = h5::read_array<double>(f.id, "density_extremes", path);
    if (d.size() != 10) throw std::runtime_error(path + ": density_extremes holds " + std::to_string(d.size()) + " values, allowed 10");
    for (int k = 0; k < 2; ++k)
      (k == 0 ? c.density.fluid : c.density.walls) = {d[5 * k], d[5 * k + 1], d[5 * k + 2], d[5 * k + 3],
                                                      as_int(d[5 * k + 4], "density_extremes")};
  }
  if (H5Lexists(f.id, "breaking_record", H5P_DEFAULT) > 0)
    c.breaking_record = h5::read_array<double>(f.id, "breaking_record", path);
  c.gauge_t = h5::read_array<double>(f.id, "gauge_t", path);
  const auto eta = h5::read_array<double>(f.id, "gauge_eta", path);
  const auto gauges = h5::read_attribute<std::int32_t>(f.id, "gauges", path);
  const std::size_t n = c.gauge_t.size();
  if (gauges < 0 || gauges > 1000000 || eta.size() != n * static_cast<std::size_t>(gauges))
    throw std::runtime_error(path + ": gauge_eta holds " + std::to_string(eta.size()) + " values for " +
                             std::to_string(gauges) + " gauges of " + std::to_string(n) + " samples");
  for (int g = 0; g < gauges; ++g) c.gauge_eta.emplace_back(eta.begin() + g * n, eta.begin() + (g + 1) * n);
  return c;
}

}  // namespace sphflume
