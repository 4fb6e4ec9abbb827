# tools/strip_volume_level.py (TOOL) on a short run of Hansen & Svendsen 031041 (its dx = 0.02, 2 s, snapshots
# every 0.25 s): the wave has not broken and the particles stand as their densities say, so the gauges' level
# and their strips' level by volume agree within a millimetre on average offshore, and at each gauge within
# 10 mm (one particle crossing a strip's edge is dx^2 / w = 1.7 mm here; a strip summed over
# the wrong particles, a wrong mass or width, or a still volume not taken from the first snapshot put them
# centimetres apart); the snapshots carry the particles' mass the tool reads.
include(${CMAKE_CURRENT_LIST_DIR}/python.cmake)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} run ${SCENE} --out ${OUT} --no-plot --threads 1 --set time.end=2.0
                        --set output.interval=0.25 --set gauges.analysis_start=0.5 --set gauges.analysis_end=2.0
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume run exited ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${python} ${TOOL} ${OUT} --split 11.15
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "strip_volume_level.py exited ${rc}: ${out} ${err}")
endif()
message(STATUS "${out}")
if(NOT out MATCHES "window \\[0\\.5, 2\\] s, strip 0\\.240 m wide \\(12\\.0 spacings\\)")
  message(FATAL_ERROR "no header with the window and the strip: ${out}")
endif()
# every gauge row: | name | x | snapshots | gauge mean | gauge - volume (+- s.e.) | mean by volume |
string(REGEX MATCHALL "\\| x[0-9][0-9] \\| [0-9.]+ \\| [0-9]+ \\| [-+0-9.]+ \\| [-+0-9.]+ \\(" rows "${out}")
list(LENGTH rows n)
if(n LESS 40)
  message(FATAL_ERROR "${n} gauge rows with a difference: ${out}")
endif()
foreach(row ${rows})
  string(REGEX MATCH "\\| ([0-9]+) \\| [-+0-9.]+ \\| ([-+0-9.]+) \\($" m "${row}")
  set(snapshots ${CMAKE_MATCH_1})
  string(REGEX REPLACE "^\\+" "" d "${CMAKE_MATCH_2}")
  if(NOT snapshots EQUAL 7)
    message(FATAL_ERROR "${snapshots} snapshots in the window (0.5, 0.75, ..., 2.0 s): ${row}")
  endif()
  if(d GREATER 10.0 OR d LESS -10.0)
    message(FATAL_ERROR "gauge and strip volume level differ by ${d} mm before the wave breaks: ${row}")
  endif()
endforeach()
if(NOT out MATCHES "x < 11\\.15 m: gauges' mean level [-+0-9.]+ mm, by volume [-+0-9.]+ mm, the particles' space beyond their volume ([-+0-9.]+) mm \\(39 gauges\\)")
  message(FATAL_ERROR "no offshore summary: ${out}")
endif()
string(REGEX REPLACE "^\\+" "" space "${CMAKE_MATCH_1}")
if(space GREATER 1.0 OR space LESS -1.0)
  message(FATAL_ERROR "offshore, the gauges and the strips' volume differ by ${space} mm on average")
endif()
