# A short run of cases/bed_pressure_flat.toml, coarse (dx = 0.04, 8 s), ends by judging itself against its
# references: the gauge's elevation follows the paddle's wave by linear theory (a wrong phase or direction
# would read a correlation near 0 or a lag of half a period), and the bed sensor's mean pressure is
# hydrostatic's; run.json carries them under "errors" beside the wall time.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads 1
                        --set particles.dx=0.04 --set time.end=8 --set gauges.analysis_start=4
                        --set gauges.analysis_end=8 --set reference[0].start=4 --set reference[0].end=8
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
if(NOT out MATCHES "reference g2_linear_elevation: t in \\[4.00, 8.00\\] s: correlation")
  message(FATAL_ERROR "no reference line for g2: ${out}")
endif()
file(READ ${OUT}/run.json json)
string(JSON wall GET "${json}" errors wall_seconds)
string(JSON rate GET "${json}" errors particle_steps_per_second)
string(JSON r GET "${json}" errors references g2_linear_elevation correlation)
string(JSON lag GET "${json}" errors references g2_linear_elevation lag)
string(JSON dh GET "${json}" errors references g2_linear_elevation wave_height_error)
string(JSON dp GET "${json}" errors references bed_hydrostatic mean_error)
message(STATUS "wall ${wall} s, ${rate} particle-steps/s; g2: correlation ${r}, lag ${lag} s, height ${dh}; bed pressure ${dp}")
if(NOT wall GREATER 0 OR NOT rate GREATER 0)
  message(FATAL_ERROR "errors lacks the run's cost: ${wall} s, ${rate}")
endif()
if(r LESS 0.95)
  message(FATAL_ERROR "g2 correlation with linear theory ${r} < 0.95")
endif()
if(lag GREATER 0.05 OR lag LESS -0.05)
  message(FATAL_ERROR "g2 lag ${lag} s outside +-0.05 s (the period is 1.6 s)")
endif()
if(dh GREATER 0.1 OR dh LESS -0.1)
  message(FATAL_ERROR "g2 wave height error ${dh} outside +-10%")
endif()
if(dp GREATER 0.03 OR dp LESS -0.03)
  message(FATAL_ERROR "bed mean pressure error ${dp} outside +-3%")
endif()
