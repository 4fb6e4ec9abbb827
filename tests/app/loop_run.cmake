# `sphflume invert --iterate 1` on a coarse, short cases/flume_record.toml (dx = 0.02, 15 s): one closed-loop
# correction must bring the SPH gauge closer to the record (measured at this resolution: RMS error / std 0.197
# -> 0.100, correlation 0.981 -> 0.996); iterations.csv and the corrected motion written.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} invert --iterate 1 ${SCENE} --out ${OUT} --set particles.dx=0.02 --set time.end=15
                --set gauges.analysis_end=15 --set output.particles=false
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume invert --iterate exited ${rc}: ${out} ${err}")
endif()
file(STRINGS ${OUT}/iterations.csv rows)
list(GET rows 1 first)
list(GET rows 2 second)
string(REPLACE "," ";" first "${first}")
string(REPLACE "," ";" second "${second}")
list(GET first 1 r0)
list(GET first 2 e0)
list(GET second 1 r1)
list(GET second 2 e1)
message(STATUS "correlation ${r0} -> ${r1}, RMS error / std ${e0} -> ${e1}")
if(NOT e1 LESS e0 OR r1 LESS 0.95)
  message(FATAL_ERROR "the correction did not help: correlation ${r0} -> ${r1}, RMS error / std ${e0} -> ${e1}")
endif()
if(NOT EXISTS ${OUT}/paddle_after_1.csv)
  message(FATAL_ERROR "no corrected motion")
endif()
