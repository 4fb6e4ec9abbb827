# `sphflume transfer` on one short, coarse period must exit 0, write transfer.csv with the issue's leading
# columns and one row whose SPH height is a physical fraction of Biesel's, and (with matplotlib) transfer.png.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} transfer ${SCENE} --periods 1.0 --periods-analysed 3 --out ${OUT}
                        --set particles.dx=0.05 --threads 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume transfer exited ${rc}: ${out} ${err}")
endif()
file(STRINGS ${OUT}/transfer.csv rows REGEX "^[^#]")
list(LENGTH rows n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "transfer.csv: ${n} lines, expected the header and one period: ${rows}")
endif()
# dx = 0.05 with the case's H = 0.08 m: the period's own particles-per-height warning, and not a second one
# for the scene as written (whose height and spacing a study with --per-height would replace).
string(REGEX MATCHALL "fewer than 5 particles per wave height" few "${err}")
list(LENGTH few n_few)
if(NOT n_few EQUAL 1 OR NOT err MATCHES "warning: transfer: T = 1 s: H = 0.08 m is 1.6 spacings of dx = 0.05 m")
  message(FATAL_ERROR "expected one particles-per-height warning, for T = 1 s: ${err}")
endif()
list(GET rows 0 header)
if(NOT header MATCHES "^period,kd,S,H_sph,H_theory,ratio,")
  message(FATAL_ERROR "transfer.csv header: ${header}")
endif()
list(GET rows 1 row)
string(REPLACE "," ";" v "${row}")
list(GET v 5 ratio)
if(NOT (ratio GREATER 0.5 AND ratio LESS 1.2))
  message(FATAL_ERROR "H_sph / H_theory = ${ratio} at T = 1 s, dx = 0.05: outside (0.5, 1.2): ${row}")
endif()
if(NOT EXISTS ${OUT}/transfer.png AND EXISTS /usr/lib/python3/dist-packages/matplotlib)
  message(FATAL_ERROR "no transfer.png although matplotlib is installed: ${err}")
endif()
# --resume on the finished study runs nothing: the period is analysed again from its files (gauges.csv, and
# run.json for the cost), the same transfer.csv.
file(READ ${OUT}/transfer.csv first)
execute_process(COMMAND ${SPHFLUME} transfer ${SCENE} --periods 1.0 --periods-analysed 3 --out ${OUT}
                        --set particles.dx=0.05 --threads 1 --resume
                RESULT_VARIABLE rc2 OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
if(NOT rc2 EQUAL 0 OR NOT err2 MATCHES "finished before: analysed again")
  message(FATAL_ERROR "sphflume transfer --resume exited ${rc2}: ${out2} ${err2}")
endif()
file(READ ${OUT}/transfer.csv again)
if(NOT first STREQUAL again)
  message(FATAL_ERROR "transfer.csv changed on --resume:\n${first}\n${again}")
endif()
message(STATUS "${out}")
