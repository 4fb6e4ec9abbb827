# `mpiexec -n N sphflume run SCENE` against `sphflume run SCENE` in one process: the same exit status and
# stability verdict, gauges.csv equal to its printed digits (6 significant), the last snapshot's positions
# within POSITION_TOL. With EXPECT_UNSTABLE the runs must stop unstable, the shared one naming the process
# whose watch stopped it, and the last good snapshot of both must be readable and the same.
# -D SPHFLUME= MPIEXEC= RANKS= SCENE= SETS=(;-list of KEY=VALUE) OUT= PYTHON= COMPARE= POSITION_TOL= [EXPECT_UNSTABLE=1]
include(${CMAKE_CURRENT_LIST_DIR}/shared_run_common.cmake)
execute_process(COMMAND ${SPHFLUME} ${args} --out ${OUT}/one RESULT_VARIABLE rc1 OUTPUT_VARIABLE o1 ERROR_VARIABLE e1)
execute_process(COMMAND ${MPIEXEC} -n ${RANKS} --oversubscribe --bind-to none ${SPHFLUME} ${args} --out ${OUT}/shared
                RESULT_VARIABLE rc2 OUTPUT_VARIABLE o2 ERROR_VARIABLE e2)
if(NOT rc1 EQUAL rc2)
  message(FATAL_ERROR "one process exited ${rc1}, ${RANKS} processes ${rc2}:\n${o1}\n${e1}\n---\n${o2}\n${e2}")
endif()
file(READ ${OUT}/one/run.json j1)
file(READ ${OUT}/shared/run.json j2)
string(JSON s1 GET "${j1}" stability)
string(JSON s2 GET "${j2}" stability)
string(JSON procs GET "${j2}" processes)
if(NOT procs EQUAL RANKS)
  message(FATAL_ERROR "run.json of the shared run says ${procs} processes, not ${RANKS}")
endif()
if(EXPECT_UNSTABLE)
  if(s1 STREQUAL "ok" OR NOT s2 MATCHES "\\(process [0-9]+\\)")
    message(FATAL_ERROR "expected both unstable, the shared one naming its process: '${s1}' / '${s2}'")
  endif()
  string(REGEX REPLACE " \\(process [0-9]+\\)" "" s2 "${s2}")
endif()
# the cause names a particle by id and place: the same in both (the time-step setter's part aside)
string(REGEX REPLACE "; the step is set by.*" "" s1 "${s1}")
string(REGEX REPLACE "; the step is set by.*" "" s2 "${s2}")
if(NOT s1 STREQUAL s2)
  message(FATAL_ERROR "stability differs:\n one: ${s1}\n shared: ${s2}")
endif()
compare_with_single("${s2}")
