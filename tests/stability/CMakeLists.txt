# The stability suite (docs/stability.md): stiff, extreme and long cases, each run and judged by
# stability_check.py. The quick ones are in the integration tier (CI), the others labelled stability (out of
# CI); `ctest -R '^stability[.]'` runs them all (bench/stability_suite.sh, with the verdict table).
include(${CMAKE_SOURCE_DIR}/tests/app/python.cmake)
set(DAM ${CMAKE_SOURCE_DIR}/cases/dam_break.toml)
set(TANK ${CMAKE_CURRENT_SOURCE_DIR}/paddle_tank.toml)
set(COARSE_DAM "particles.dx=0.009733333333333333")  # a / 15

# stability_case(NAME SCENE HEIGHT "CHECK ARGS" "SETS" [quick])
function(stability_case name scene height check sets)
  add_test(NAME stability.${name}
    COMMAND ${CMAKE_COMMAND} -DSPHFLUME=$<TARGET_FILE:sphflume> -DSCENE=${scene} -DCASE=${name} -DPYTHON=${python}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name} -DTHREADS=2 "-DSETS=${sets}" "-DCHECK=--height ${height} ${check}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set(labels stability)
  if(ARGN STREQUAL "quick")
    set(labels integration)
  endif()
  set_tests_properties(stability.${name} PROPERTIES LABELS "${labels}" TIMEOUT 3600 RUN_SERIAL TRUE)
endfunction()

stability_case(still_tank_30s ${CMAKE_CURRENT_SOURCE_DIR}/still_tank.toml 0.8
               "--expect finish --closed --level-drift 1" "time.end=30 output.interval=5" quick)
stability_case(still_tank_1000s ${CMAKE_CURRENT_SOURCE_DIR}/still_tank.toml 0.8
               "--expect finish --closed --level-drift 1" "")
stability_case(stiff_eos ${DAM} 0.438 "--expect finish --closed" "${COARSE_DAM} eos.c0_coefficient=40")
stability_case(no_viscosity ${DAM} 0.438 "--expect finish --closed" "${COARSE_DAM} viscosity.alpha=0")
stability_case(no_viscosity_density_diffusion ${DAM} 0.438 "--expect finish --closed"
               "${COARSE_DAM} viscosity.alpha=0 density_diffusion.model=fourtakas_2019" quick)
stability_case(h_over_dx_1 ${DAM} 0.438 "--expect finish --closed" "${COARSE_DAM} sph.h_over_dx=1.0")
stability_case(h_over_dx_2 ${DAM} 0.438 "--expect finish --closed"
               "${COARSE_DAM} sph.kernel=wendland_c2 sph.h_over_dx=2.0")
# the surge hits the far wall at t = 0.34 s and runs up it; walls 1 m tall keep the jet inside (at the case's
# 0.438 m it leaves over the top at 0.58 s, which the watch reports as a particle outside the tank)
stability_case(dam_break_wall_impact ${DAM} 1.0 "--expect finish --closed"
               "${COARSE_DAM} tank.height=1.0 time.end=1.0 output.interval=0.05" quick)
stability_case(dam_break_over_the_wall ${DAM} 0.438 "--expect stop --cause \"fluid particle outside the tank\""
               "${COARSE_DAM} time.end=1.0 output.interval=0.05")
# a floor above the first step: the watch stops the run at once and names the condition and the particle
stability_case(dt_floor ${DAM} 0.438
               "--expect stop --cause \"below the floor time.dt_min.*set by the Courant-viscous condition of particle id\""
               "${COARSE_DAM} time.dt_min=1e-3" quick)
stability_case(steep_deep_water_wave ${TANK} 0.8 "--expect finish" "paddle.wave.height=0.12 paddle.wave.period=0.8")
stability_case(plunging_on_1_5 ${CMAKE_CURRENT_SOURCE_DIR}/slope_1_5.toml 0.7 "--expect finish" "")
stability_case(high_frequency_paddle ${TANK} 0.8 "--expect finish"
               "paddle.wave.height=0.01 paddle.wave.period=0.567 particles.dx=0.01 time.end=4")
stability_case(stiff_servo ${TANK} 0.8 "--expect finish"
               "paddle.model=servo paddle.servo.omega_n=1e4 time.end=2 output.interval=0.25" quick)
