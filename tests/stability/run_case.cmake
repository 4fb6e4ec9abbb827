# One stability case: run the scene with the case's --set options, then judge what it left
# (stability_check.py: finished with bounded density and energy, or stopped by the watch for the expected
# cause; no non-finite value in any snapshot). A run that went unstable exits 3, which is an outcome here.
file(REMOVE_RECURSE ${OUT})
separate_arguments(set_list UNIX_COMMAND "${SETS}")
set(args)
foreach(s ${set_list})
  list(APPEND args --set ${s})
endforeach()
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads ${THREADS} ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 AND NOT rc EQUAL 3)
  message(FATAL_ERROR "${CASE}: sphflume run exited ${rc}: ${out} ${err}")
endif()
separate_arguments(check_list UNIX_COMMAND "${CHECK}")
execute_process(COMMAND ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/stability_check.py --case ${CASE} ${check_list} ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE verdict ERROR_VARIABLE fault)
message(STATUS "${verdict}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${verdict} ${fault}")
endif()
