# What the validation scripts that hold a shipped case to its laboratory data share: the run of the case as it
# is (SPHFLUME, SCENE, OUT), and a tool of tools/ (TOOL) that compares its outputs with the data and exits
# nonzero when a bound is missed.
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)

function(run_case_as_is)
  file(REMOVE_RECURSE ${OUT})
  execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
  endif()
endfunction()

# TOOL with the arguments given; `what` names the comparison in the failure.
function(compare_with_data what)
  execute_process(COMMAND ${python} ${TOOL} ${ARGN} RESULT_VARIABLE prc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
  message(STATUS "${pout}")
  if(NOT prc EQUAL 0)
    message(FATAL_ERROR "${what}: ${pout} ${perr}")
  endif()
endfunction()
