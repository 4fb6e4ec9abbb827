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

# Whole runs: the command line under mpiexec against one process (shared_run.cmake). The still tank on 3 ranks,
# the dam break on 2, the coarse regular-slope preset (paddle, gauges, shifting off) on 2 for 3 s, and the dam
# break stopped by a density band it passes (2%) in the walls.
include(${CMAKE_SOURCE_DIR}/tests/app/python.cmake)
function(sphflume_shared_run name ranks scene sets tol)
  add_test(NAME parallel.${name}
    COMMAND ${CMAKE_COMMAND} -DSPHFLUME=$<TARGET_FILE:sphflume> -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DRANKS=${ranks}
            -DSCENE=${CMAKE_SOURCE_DIR}/${scene} "-DSETS=${sets}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}
            -DPYTHON=${python} -DCOMPARE=${CMAKE_SOURCE_DIR}/tools/compare_runs.py -DPOSITION_TOL=${tol} ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/shared_run.cmake)
  set_tests_properties(parallel.${name} PROPERTIES LABELS "integration;mpi" TIMEOUT 600
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endfunction()
sphflume_shared_run(still_tank_on_3_ranks_is_the_single_process_run 3 cases/still_water.toml "time.end=0.5" 1e-10)
sphflume_shared_run(dam_break_on_2_ranks_is_the_single_process_run 2 cases/dam_break.toml "time.end=0.1" 1e-10)
sphflume_shared_run(regular_slope_on_2_ranks_is_the_single_process_run 2 cases/regular_slope_test1_coarse.toml
                    "time.end=3;output.interval=1" 1e-9)
sphflume_shared_run(an_instability_on_one_rank_stops_all 3 cases/dam_break.toml "time.end=0.1;stability.density_band=0.02"
                    1e-10 -DEXPECT_UNSTABLE=1)
# Stopped on 2 processes, resumed on 3 (shared_resume.cmake).
add_test(NAME parallel.a_shared_run_stopped_on_2_ranks_resumes_on_3
  COMMAND ${CMAKE_COMMAND} -DSPHFLUME=$<TARGET_FILE:sphflume> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DSCENE=${CMAKE_SOURCE_DIR}/cases/regular_slope_test1_coarse.toml "-DSETS=time.end=3;output.interval=1"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/resume -DPYTHON=${python} -DCOMPARE=${CMAKE_SOURCE_DIR}/tools/compare_runs.py
          -DPOSITION_TOL=1e-9 -DSTOP_AFTER=3 -P ${CMAKE_CURRENT_SOURCE_DIR}/shared_resume.cmake)
set_tests_properties(parallel.a_shared_run_stopped_on_2_ranks_resumes_on_3 PROPERTIES LABELS "integration;mpi" TIMEOUT 600
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
