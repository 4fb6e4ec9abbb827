#include "sphflume/io/checkpoint.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

std::string temp_path(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

RunCheckpoint sample_checkpoint() {
  RunCheckpoint c;
  c.fingerprint = "0123456789abcdef";
  IntegratorState& s = c.state;
  s.t = 1.2345678901234567;
  s.steps = 123456789012L;
  s.unshifted_time = 3e-4;
  s.x = {0.1, 0.2, 1.0 / 3.0};
  s.z = {-0.1, 0.0, 0.5};
  s.u = {1e-300, -2.5, 0.0};
  s.w = {0.0, 0.25, -0.125};
  s.rho = {1000.0, 1000.5, 999.9};
  s.kind = {Kind::fluid, Kind::boundary, Kind::paddle};
  s.id = {7, 0, 2147483647};
  s.rest_x = {0.0, 0.0, -0.01};
  s.rest_z = {0.0, 0.0, 0.3};
  s.turbulence_k = {1e-6, 2.5e-3, 1e-6};
  s.turbulence_epsilon = {9e-8, 1.25e-2, 9e-8};
  s.breaking_event_start = {std::numeric_limits<double>::infinity(), 12.5, 12.25, std::numeric_limits<double>::infinity()};
  s.cell_of = {0, 4, 9};
  s.cell_start = {0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3};
  s.paddle = {0.01, 0.0, 0.02, 0.0, -0.3, 0.0};
  s.paddle_record = {0.0, std::nan(""), 0.001, 0.0042};
  c.next_gauge = 1.24;
  c.next_output = 1.3;
  c.snapshots = 13;
  c.dt_sum = 1.2345678901234567;
  c.dt_min = 1e-4;
  c.dt_max = 2e-4;
  c.wall_seconds = 61.5;
  c.segments = 2;
  c.removed = {{5, 0.7, 0.3, -0.01, "inside the bed"}, {9, 0.9, 2.0, 0.1, "outside the tank"}};
  c.gauge_t = {0.0, 0.02, 0.04};
  c.gauge_eta = {{0.0, 0.001, std::nan("")}, {0.0, -0.002, 0.003}};
  c.breaking_record = {24.0, 31.5, 0.1, 0.7, 0.2, 0.0, 1.25, 0.0};  // from, to, 3 columns' rises and seconds
  return c;
}

// NaN == NaN for the comparisons below: a dry gauge sample or an unmeasured elevation must come back as NaN.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }
void expect_same(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same(a[i], b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
}

TEST(Checkpoint, EveryFieldComesBackBitForBit) {
  const auto path = temp_path("sphflume_checkpoint_test.h5");
  const RunCheckpoint c = sample_checkpoint();
  write_checkpoint(path, c);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const RunCheckpoint r = read_checkpoint(path);
  EXPECT_EQ(r.fingerprint, c.fingerprint);
  EXPECT_EQ(r.state.t, c.state.t);
  EXPECT_EQ(r.state.steps, c.state.steps);
  EXPECT_EQ(r.state.unshifted_time, c.state.unshifted_time);
  expect_same(r.state.x, c.state.x, "x");
  expect_same(r.state.z, c.state.z, "z");
  expect_same(r.state.u, c.state.u, "u");
  expect_same(r.state.w, c.state.w, "w");
  expect_same(r.state.rho, c.state.rho, "rho");
  EXPECT_EQ(r.state.kind, c.state.kind);
  EXPECT_EQ(r.state.id, c.state.id);
  EXPECT_TRUE(r.state.normal_x.empty());
  EXPECT_TRUE(r.state.normal_z.empty());
  expect_same(r.state.rest_x, c.state.rest_x, "rest_x");
  expect_same(r.state.rest_z, c.state.rest_z, "rest_z");
  expect_same(r.state.turbulence_k, c.state.turbulence_k, "turbulence_k");
  expect_same(r.state.turbulence_epsilon, c.state.turbulence_epsilon, "turbulence_epsilon");
  expect_same(r.state.breaking_event_start, c.state.breaking_event_start, "breaking_event_start");
  expect_same(r.breaking_record, c.breaking_record, "breaking_record");
  EXPECT_EQ(r.state.cell_of, c.state.cell_of);
  EXPECT_EQ(r.state.cell_start, c.state.cell_start);
  EXPECT_EQ(r.state.paddle.x, c.state.paddle.x);
  EXPECT_EQ(r.state.paddle.u, c.state.paddle.u);
  EXPECT_EQ(r.state.paddle.ax, c.state.paddle.ax);
  expect_same(r.state.paddle_record, c.state.paddle_record, "paddle_record");
  EXPECT_EQ(r.next_gauge, c.next_gauge);
  EXPECT_EQ(r.next_output, c.next_output);
  EXPECT_EQ(r.snapshots, c.snapshots);
  EXPECT_EQ(r.dt_sum, c.dt_sum);
  EXPECT_EQ(r.dt_min, c.dt_min);
  EXPECT_EQ(r.dt_max, c.dt_max);
  EXPECT_EQ(r.wall_seconds, c.wall_seconds);
  EXPECT_EQ(r.segments, c.segments);
  ASSERT_EQ(r.removed.size(), 2u);
  EXPECT_EQ(r.removed[0].id, 5);
  EXPECT_EQ(r.removed[0].where, "inside the bed");
  EXPECT_EQ(r.removed[1].where, "outside the tank");
  EXPECT_EQ(r.removed[1].x, 2.0);
  expect_same(r.gauge_t, c.gauge_t, "gauge_t");
  ASSERT_EQ(r.gauge_eta.size(), 2u);
  expect_same(r.gauge_eta[0], c.gauge_eta[0], "gauge 0");
  expect_same(r.gauge_eta[1], c.gauge_eta[1], "gauge 1");
}

TEST(Checkpoint, ARunWithoutGaugesOrRemovalsRoundTrips) {
  const auto path = temp_path("sphflume_checkpoint_empty_test.h5");
  RunCheckpoint c = sample_checkpoint();
  c.removed.clear();
  c.gauge_t.clear();
  c.gauge_eta.clear();
  c.state.paddle_record.clear();
  c.breaking_record.clear();  // a scene without [breaking]: no dataset
  write_checkpoint(path, c);
  const RunCheckpoint r = read_checkpoint(path);
  EXPECT_TRUE(r.breaking_record.empty());
  EXPECT_TRUE(r.removed.empty());
  EXPECT_TRUE(r.gauge_t.empty());
  EXPECT_TRUE(r.gauge_eta.empty());
  EXPECT_TRUE(r.state.paddle_record.empty());
  EXPECT_EQ(r.state.x.size(), 3u);
}

TEST(Checkpoint, AMissingOrForeignFileIsNamed) {
  const auto missing = temp_path("sphflume_no_such_checkpoint.h5");
  std::filesystem::remove(missing);
  try {
    read_checkpoint(missing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": no checkpoint"), std::string::npos) << e.what();
  }
  const auto text = temp_path("sphflume_text_checkpoint.h5");
  std::ofstream(text) << "not HDF5\n";
  try {
    read_checkpoint(text);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(text + ": no checksum at its end"), std::string::npos) << e.what();
  }
}

// A checkpoint whose bytes changed after it was written (one flipped byte inside the HDF5 data, or the file cut
// short) is refused by its checksum before the HDF5 library parses it (libhdf5 can read out of bounds on a
// damaged header: docs/fuzzing.md).
TEST(Checkpoint, AByteChangedAfterWritingIsRefusedByTheChecksum) {
  const auto path = temp_path("sphflume_checkpoint_flipped_test.h5");
  write_checkpoint(path, sample_checkpoint());
  EXPECT_NO_THROW(read_checkpoint(path));
  const auto size = std::filesystem::file_size(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(size / 2));
    char b = 0;
    f.read(&b, 1);
    f.seekp(static_cast<std::streamoff>(size / 2));
    b = static_cast<char>(b ^ 0x10);
    f.write(&b, 1);
  }
  try {
    read_checkpoint(path);
    FAIL() << "a changed checkpoint was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": its bytes do not match its checksum"), std::string::npos) << e.what();
  }
  std::filesystem::resize_file(path, size - 5);
  try {
    read_checkpoint(path);
    FAIL() << "a checkpoint cut short was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": no checksum at its end"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, GaugeSeriesOfUnequalLengthAreRefusedAndTheOldCheckpointStays) {
  const auto path = temp_path("sphflume_checkpoint_keep_test.h5");
  write_checkpoint(path, sample_checkpoint());
  RunCheckpoint bad = sample_checkpoint();
  bad.state.t = 99.0;
  bad.gauge_eta[1].pop_back();
  EXPECT_THROW(write_checkpoint(path, bad), std::runtime_error);
  EXPECT_EQ(read_checkpoint(path).state.t, sample_checkpoint().state.t);
}

}  // namespace
}  // namespace sphflume
