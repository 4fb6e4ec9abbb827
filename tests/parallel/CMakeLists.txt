# The MPI tests (with -DSPHFLUME_MPI=ON): one binary, run by mpiexec on 2 and on 3 ranks. --oversubscribe
# lets 3 ranks share 2 cores; OpenMPI refuses to start as root without its two OMPI_ALLOW_RUN_AS_ROOT
# variables (CI machines run as root), set here for ctest only.
add_executable(parallel_mpi_tests mpi_test_main.cpp slab_exchange_test.cpp shared_run_test.cpp)
target_link_libraries(parallel_mpi_tests PRIVATE sphflume_core GTest::gtest MPI::MPI_CXX OpenMP::OpenMP_CXX)
target_compile_definitions(parallel_mpi_tests PRIVATE SPHFLUME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(parallel_mpi_tests PRIVATE ${SPHFLUME_WARNINGS})
foreach(n 2 3)
  add_test(NAME parallel.mpi_on_${n}_ranks
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe ${MPIEXEC_PREFLAGS}
            $<TARGET_FILE:parallel_mpi_tests> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(parallel.mpi_on_${n}_ranks PROPERTIES LABELS "unit;mpi" TIMEOUT 600
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
