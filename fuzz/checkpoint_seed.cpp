// Writes a whole checkpoint of three particles to the path given: the checkpoint fuzz target's seed (a real
// checkpoint.h5 holds thousands of particles, too large to mutate quickly) and the replay test's valid input.
#include <cstdio>

#include "sphflume/io/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: checkpoint_seed OUT.h5\n");
    return 2;
  }
  sphflume::RunCheckpoint c;
  c.fingerprint = "fuzz-seed";
  sphflume::IntegratorState& s = c.state;
  s.t = 0.5;
  s.steps = 1000;
  s.x = {0.1, 0.2, 0.3};
  s.z = {0.0, 0.1, 0.2};
  s.u = {0.0, 0.1, -0.1};
  s.w = {0.0, 0.0, 0.05};
  s.rho = {1000.0, 1000.5, 999.9};
  s.kind = {sphflume::Kind::fluid, sphflume::Kind::boundary, sphflume::Kind::paddle};
  s.id = {0, 1, 2};
  s.rest_x = s.x;
  s.rest_z = s.z;
  s.cell_of = {0, 1, 2};
  s.cell_start = {0, 1, 2, 3};
  s.paddle = {0.01, 0.0, 0.02, 0.0, -0.3, 0.0};
  c.next_gauge = 0.52;
  c.next_output = 0.6;
  c.snapshots = 5;
  c.gauge_t = {0.0, 0.02};
  c.gauge_eta = {{0.0, 0.001}};
  sphflume::write_checkpoint(argv[1], c);
  return 0;
}
