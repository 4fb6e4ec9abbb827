# A Hansen & Svendsen (1979) case as it is (the validation tier): run it, then tools/hansen_svendsen_report.py
# --bounds holds its wave height and mean level along the slope to the data (DATA): RMS(H) / H0 at most 0.10,
# RMS(setup) / H0 at most 0.05, the largest height within 5% of the measured one and 0.25 m of its place.
# Without the data file the comparison says "skipped".
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
if(NOT EXISTS ${DATA})
  message(STATUS "skipped: no data file ${DATA}")
  return()
endif()
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)
execute_process(COMMAND ${python} ${TOOL} --data ${DATA} --bounds ${OUT}
                RESULT_VARIABLE prc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
message(STATUS "${pout}")
if(NOT prc EQUAL 0)
  message(FATAL_ERROR "the surf zone against the data: ${pout} ${perr}")
endif()
