# The command line, exercised as a user would: exit codes and messages.
add_test(NAME app.check_still_water COMMAND sphflume check ${CMAKE_SOURCE_DIR}/cases/still_water.toml)
set_tests_properties(app.check_still_water PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "particles +fluid 1250")
add_test(NAME app.check_dam_break COMMAND sphflume check ${CMAKE_SOURCE_DIR}/cases/dam_break.toml)
set_tests_properties(app.check_dam_break PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "fluid 1711")
add_test(NAME app.bad_set_is_refused COMMAND sphflume check ${CMAKE_SOURCE_DIR}/cases/still_water.toml --set particles.dx=-1)
set_tests_properties(app.bad_set_is_refused PROPERTIES LABELS unit WILL_FAIL TRUE)
add_test(NAME app.bad_set_message COMMAND sphflume check ${CMAKE_SOURCE_DIR}/cases/still_water.toml --set particles.dx=-1)
set_tests_properties(app.bad_set_message PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "still_water.toml \\(--set\\): key 'particles.dx' = -1: allowed")
add_test(NAME app.short_run_writes_outputs
  COMMAND ${CMAKE_COMMAND} -DSPHFLUME=$<TARGET_FILE:sphflume> -DSCENE=${CMAKE_SOURCE_DIR}/cases/dam_break.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/short_run -P ${CMAKE_CURRENT_SOURCE_DIR}/short_run.cmake)
set_tests_properties(app.short_run_writes_outputs PROPERTIES LABELS integration)
add_test(NAME app.ctrl_c_stops_cleanly
  COMMAND ${CMAKE_COMMAND} -DSPHFLUME=$<TARGET_FILE:sphflume> -DSCENE=${CMAKE_SOURCE_DIR}/cases/still_water.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sigint_run -P ${CMAKE_CURRENT_SOURCE_DIR}/sigint_run.cmake)
set_tests_properties(app.ctrl_c_stops_cleanly PROPERTIES LABELS integration)
