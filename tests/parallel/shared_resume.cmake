# A shared run stopped by SIGUSR1 to mpiexec (which forwards it to its processes) leaves a checkpoint of the
# whole flume; resumed on another number of processes it ends where the run in one process, never stopped,
# ends: gauges.csv equal to its printed digits, the last snapshot's positions within POSITION_TOL.
# -D SPHFLUME= MPIEXEC= SCENE= SETS= OUT= PYTHON= COMPARE= POSITION_TOL= STOP_AFTER= (seconds)
include(${CMAKE_CURRENT_LIST_DIR}/shared_run_common.cmake)
execute_process(COMMAND ${SPHFLUME} ${args} --out ${OUT}/one RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run in one process exited ${rc}: ${o} ${e}")
endif()
execute_process(COMMAND timeout --preserve-status -s USR1 ${STOP_AFTER} ${MPIEXEC} -n 2 --oversubscribe --bind-to none
                        ${SPHFLUME} ${args} --out ${OUT}/shared
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 130 OR NOT EXISTS ${OUT}/shared/checkpoint.h5)
  message(FATAL_ERROR "expected a stop with a checkpoint (exit 130) on 2 processes, got ${rc}: ${o} ${e}")
endif()
execute_process(COMMAND ${MPIEXEC} -n 3 --oversubscribe --bind-to none ${SPHFLUME} ${args} --out ${OUT}/shared --resume
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0 OR NOT o MATCHES "x 3 processes, 2 segments")
  message(FATAL_ERROR "the resume on 3 processes exited ${rc}: ${o} ${e}")
endif()
compare_with_single("resumed on 3 processes")
