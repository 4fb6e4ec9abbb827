# cases/luth_bar_case_c.toml as it is (the validation tier): the tank driven from the digitised record at 22 m
# must follow it there (record line, correlation at least 0.95), and tools/periodic_gauges.py --bounds holds its
# gauges to the measured ones harmonic by harmonic: the wave height within 10% up to the bar crest's end, the
# shape correlation at least 0.9 everywhere, the released second harmonic within 25% behind the bar. Without
# the data folder (DATA) that part says "skipped".
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
file(READ ${OUT}/run.json json)
string(JSON r GET "${json}" record correlation)
message(STATUS "correlation at 22 m: ${r}")
if(r LESS 0.95)
  message(FATAL_ERROR "correlation at the driving gauge ${r} < 0.95")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)
execute_process(COMMAND ${python} ${TOOL} --data ${DATA} --period 1.01 --offset 20.8 --bounds ${OUT}
                RESULT_VARIABLE prc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
message(STATUS "${pout}")
if(NOT prc EQUAL 0)
  message(FATAL_ERROR "the gauges against the data: ${pout} ${perr}")
endif()
