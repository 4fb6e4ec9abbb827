// The main of the MPI tests: each runs under mpiexec (tests/parallel/CMakeLists.txt) on one OpenMP thread per
// rank, and a test fails when it fails on any rank.
#include <gtest/gtest.h>
#include <mpi.h>
#include <omp.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  omp_set_num_threads(1);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  int any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
