# A short, coarse SPH run with the paddle: exit 0, gauges.csv with the promised header, stats.csv, and the
# gauges in run.json.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --set particles.dx=0.04 --set time.end=1.0
                --set output.particles=false --set gauge[0].velocity_heights=[0.1,0.3]
                --set gauges.analysis_start=0.5 --set gauges.analysis_end=1.0
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
file(STRINGS ${OUT}/gauges.csv lines)
list(FILTER lines EXCLUDE REGEX "^#")
list(GET lines 0 header)
if(NOT header STREQUAL "t,eta_g1,eta_g2,eta_g3,u_g1_0.1,w_g1_0.1,u_g1_0.3,w_g1_0.3")
  message(FATAL_ERROR "gauges.csv header: ${header}")
endif()
list(LENGTH lines n)
if(n LESS 50)
  message(FATAL_ERROR "gauges.csv has ${n} lines for 1 s at 0.02 s")
endif()
file(READ ${OUT}/run.json json)
string(JSON h GET "${json}" gauges g1 wave_height)
string(JSON stab GET "${json}" stability)
if(NOT stab STREQUAL "ok")
  message(FATAL_ERROR "stability: ${stab}")
endif()
if(NOT EXISTS ${OUT}/stats.csv)
  message(FATAL_ERROR "no stats.csv")
endif()
