# What the shared-run scripts share: a fresh OUT, the run's arguments (`run SCENE --threads 1 --no-plot` and a
# --set for each of SETS) and compare_with_single(LABEL).
file(REMOVE_RECURSE ${OUT})
set(args run ${SCENE} --threads 1 --no-plot)
foreach(s ${SETS})
  list(APPEND args --set ${s})
endforeach()

# compare_with_single(LABEL): OUT/one against OUT/shared by tools/compare_runs.py (gauges.csv in every printed
# digit, the last snapshot's positions within POSITION_TOL); fails naming LABEL and the differences.
function(compare_with_single label)
  execute_process(COMMAND ${PYTHON} ${COMPARE} ${OUT}/one ${OUT}/shared --gauge-tolerance 0 --position-tolerance ${POSITION_TOL}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  message(STATUS "${label}: ${o}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: the shared run differs from the run in one process: ${o} ${e}")
  endif()
endfunction()
