# A short, coarse run of a scene with [breaking] (Hansen & Svendsen 031041 at dx = 0.04 for 2 s, the wave
# still ramping up): the summary line, run.json's "breaking" over the analysis window, breaking.csv with
# one row per column of the model, and tools/hansen_svendsen_report.py's line of it (TOOL); then the same run
# stopped by Ctrl-C about half way and resumed, whose record must be the uninterrupted run's (one thread
# each: bit for bit).
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)
file(REMOVE_RECURSE ${OUT})
set(sets --set particles.dx=0.04 --set time.end=2.0 --set output.particles=false --set gauges.analysis_start=0.3
         --set gauges.analysis_end=2.0)
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads 1 ${sets}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
if(NOT out MATCHES "breaking model, t in \\[0\\.30, 2\\.00\\] s: no column broke; the largest eta_t / sqrt\\(g h\\) offshore of the still shoreline [0-9.]+ at x = [0-9.]+ m \\(onset 0\\.65\\) \\(breaking.csv\\)")
  message(FATAL_ERROR "no breaking summary line in: ${out}")
endif()
file(READ ${OUT}/run.json json)
string(JSON from GET "${json}" breaking window 0)
string(JSON to GET "${json}" breaking window 1)
string(JSON onset GET "${json}" breaking onset)
string(JSON broke GET "${json}" breaking broke)
string(JSON rise GET "${json}" breaking largest_rise_over_celerity)
if(from LESS 0.3 OR from GREATER 0.31 OR to LESS 1.99 OR NOT onset EQUAL 0.65 OR NOT broke STREQUAL "OFF")
  message(FATAL_ERROR "run.json breaking: window ${from}-${to}, onset ${onset}, broke ${broke}")
endif()
# a wave ramping up in 2 s rises, but far slower than the onset
if(NOT rise GREATER 0.0 OR NOT rise LESS 0.65)
  message(FATAL_ERROR "run.json breaking: largest rise over celerity ${rise}")
endif()
file(STRINGS ${OUT}/breaking.csv rows)
list(GET rows 0 header)
if(NOT header STREQUAL "x_m,still_depth_m,largest_rise_over_celerity,seconds_breaking")
  message(FATAL_ERROR "breaking.csv header: ${header}")
endif()
# columns 2 h = 3.5 dx = 0.14 m wide over the 16 m tank: 115
list(LENGTH rows n)
if(NOT n EQUAL 116)
  message(FATAL_ERROR "breaking.csv has ${n} lines, 116 expected (the header and 115 columns)")
endif()
# the report in the data's x, from the toe 2 m from the paddle
execute_process(COMMAND ${python} ${TOOL} ${OUT} RESULT_VARIABLE prc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
if(NOT prc EQUAL 0 OR NOT pout MATCHES "breaking model, t in \\[0\\.3, 2\\.0\\] s: no column broke; the largest eta_t / sqrt\\(g h\\) [0-9.]+ at x = -?[0-9.]+ m \\(onset 0\\.65\\)")
  message(FATAL_ERROR "hansen_svendsen_report.py: ${pout} ${perr}")
endif()
# stopped and resumed: the checkpoint keeps the record
string(JSON whole GET "${json}" breaking)
file(REMOVE_RECURSE ${OUT}_resumed)
execute_process(COMMAND timeout -s INT 1.5 ${SPHFLUME} run ${SCENE} --out ${OUT}_resumed --no-plot --threads 1 ${sets}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(STATUS "the run ended within 1.5 s, before Ctrl-C: no resume to check")
  return()
endif()
if(NOT EXISTS ${OUT}_resumed/checkpoint.h5)
  message(FATAL_ERROR "no checkpoint after Ctrl-C (exit ${rc}): ${out} ${err}")
endif()
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT}_resumed --no-plot --threads 1 --resume ${sets}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resumed run exited ${rc}: ${out} ${err}")
endif()
file(READ ${OUT}_resumed/run.json json2)
string(JSON segments GET "${json2}" segments)
string(JSON resumed GET "${json2}" breaking)
if(NOT segments EQUAL 2 OR NOT resumed STREQUAL whole)
  message(FATAL_ERROR "the resumed run (${segments} segments) recorded ${resumed}, the uninterrupted one ${whole}")
endif()
