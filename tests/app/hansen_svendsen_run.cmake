# A Hansen & Svendsen (1979) case as it is (the validation tier): run it, then tools/hansen_svendsen_report.py
# --bounds holds its wave height and mean level along the slope to the data (DATA): RMS(H) / H0 at most 0.10,
# RMS(setup) / H0 at most 0.05, the largest height within 5% of the measured one and 0.25 m of its place.
# Without the data file the comparison says "skipped".
include(${CMAKE_CURRENT_LIST_DIR}/case_against_data.cmake)
run_case_as_is()
if(NOT EXISTS ${DATA})
  message(STATUS "skipped: no data file ${DATA}")
  return()
endif()
compare_with_data("the surf zone against the data" --data ${DATA} --bounds ${OUT})
