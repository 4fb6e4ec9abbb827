# The wet-bed dam break as shipped (cases/bore_wet_dam_break.toml, dx = 0.02, 2.5 s, one thread) against
# Stoker's (1957) solution through tools/bore_energy.py --bounds (TOOL): the bore's arrival within 5% and its
# depth within 3% at the gauges 1.5 m or more from the gate, and the energy the fluid loses past x = 3.6 m
# within 0.75-1.33 of the bore's loss rho g q (h2 - h1)^3 / (4 h1 h2), 36.4 W/m.
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${python} ${TOOL} --bounds --upstream 0.4 --downstream 0.1 ${OUT}
                RESULT_VARIABLE prc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
message(STATUS "${pout}")
if(NOT prc EQUAL 0)
  message(FATAL_ERROR "bore_energy.py exited ${prc}: ${perr}")
endif()
if(NOT pout MATCHES "Stoker: h2 = 0\\.2207 m, u2 = 1\\.019 m/s, bore speed S = 1\\.863 m/s, Froude S / sqrt\\(g H1\\) = 1\\.88, the bore's loss 36\\.41 W/m")
  message(FATAL_ERROR "no Stoker line in: ${pout}")
endif()
