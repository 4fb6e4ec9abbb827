# A coarse, short run of cases/flume_record.toml (dx = 0.02, 15 s): the SPH gauge where the record was
# measured must follow the record (the linear inversion's phase and the piston transfer right): correlation at
# least 0.95 and Hm0 within 10% over the 10 s it sees (measured at this resolution: 0.981 and -6.0%), the lag
# under a tenth of a second; record.csv and run.json "record" written.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --set particles.dx=0.02 --set time.end=15
                --set gauges.analysis_end=15 --set output.particles=false
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
if(NOT out MATCHES "record at gauge drive, x = 0.900 m")
  message(FATAL_ERROR "no record line in: ${out}")
endif()
file(READ ${OUT}/run.json json)
string(JSON r GET "${json}" record correlation)
string(JSON hm0 GET "${json}" record Hm0_error)
string(JSON lag GET "${json}" record lag)
message(STATUS "correlation ${r}, Hm0 error ${hm0}, lag ${lag} s")
if(r LESS 0.95)
  message(FATAL_ERROR "correlation at the driving gauge ${r} < 0.95")
endif()
if(hm0 LESS -0.10 OR hm0 GREATER 0.10)
  message(FATAL_ERROR "Hm0 error at the driving gauge ${hm0} outside +-10%")
endif()
if(lag LESS -0.1 OR lag GREATER 0.1)
  message(FATAL_ERROR "lag at the driving gauge ${lag} s")
endif()
if(NOT EXISTS ${OUT}/record.csv)
  message(FATAL_ERROR "no record.csv")
endif()
