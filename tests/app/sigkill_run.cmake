# SIGKILL at a random moment of a real run (2-4 s into a run of about 8 s, checkpoints every second): what
# the run left is whole (each snapshot particles.xdmf lists opens with whole arrays, gauges.csv holds whole
# rows at increasing times), and --resume goes on from the last checkpoint to the end, with gauges.csv then
# holding every row from t = 0 once.
file(REMOVE_RECURSE ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)
string(RANDOM LENGTH 1 ALPHABET 234 whole)
string(RANDOM LENGTH 1 ALPHABET 0123456789 tenth)
set(after ${whole}.${tenth})
set(sets --set particles.dx=0.05 --set time.end=6 --set output.particles=true --set output.interval=0.5
         --set gauges.analysis_start=3)
execute_process(COMMAND timeout -s KILL ${after} ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads 1
                        --checkpoint-every 1 ${sets}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# timeout signals its whole process group, itself included: CMake then says the subprocess was killed
if(NOT rc EQUAL 137 AND NOT rc MATCHES "killed")
  message(FATAL_ERROR "expected the kill's exit 137 after ${after} s, got ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${python} ${CMAKE_CURRENT_LIST_DIR}/killed_run_check.py ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE found ERROR_VARIABLE fault)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "after the kill at ${after} s: ${fault}")
endif()
message(STATUS "killed at ${after} s: ${found}")
if(NOT EXISTS ${OUT}/checkpoint.h5)
  message(FATAL_ERROR "no checkpoint after ${after} s with --checkpoint-every 1")
endif()
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads 1 --resume ${sets}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resumed run exited ${rc}: ${out} ${err}")
endif()
file(READ ${OUT}/run.json json)
string(JSON segments GET "${json}" segments)
string(JSON t GET "${json}" simulated_time)
if(NOT segments EQUAL 2 OR t LESS 5.999)
  message(FATAL_ERROR "the resumed run: ${segments} segments, ${t} s simulated")
endif()
execute_process(COMMAND ${python} ${CMAKE_CURRENT_LIST_DIR}/killed_run_check.py --complete 6 0.01 ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE found ERROR_VARIABLE fault)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "after the resumed run: ${fault}")
endif()
