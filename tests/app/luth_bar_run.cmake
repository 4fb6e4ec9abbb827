# cases/luth_bar_case_c.toml as it is (the validation tier): the tank driven from the digitised record at 22 m
# must follow it there (record line, correlation at least 0.95), and tools/periodic_gauges.py --bounds holds its
# gauges to the measured ones harmonic by harmonic: the wave height within 10% up to the bar crest's end, the
# shape correlation at least 0.9 everywhere, the released second harmonic within 25% behind the bar. Without
# the data folder (DATA) that part says "skipped".
include(${CMAKE_CURRENT_LIST_DIR}/case_against_data.cmake)
run_case_as_is()
file(READ ${OUT}/run.json json)
string(JSON r GET "${json}" record correlation)
message(STATUS "correlation at 22 m: ${r}")
if(r LESS 0.95)
  message(FATAL_ERROR "correlation at the driving gauge ${r} < 0.95")
endif()
compare_with_data("the gauges against the data" --data ${DATA} --period 1.01 --offset 20.8 --bounds ${OUT})
