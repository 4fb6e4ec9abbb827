# `sphflume invert`: the example record at x = 2 m inverted to the paddle (paddle.csv, predicted.csv, the
# summary), and three refusals that must exit 2 and leave no file: a record of two periods, a band past
# kd = 4 pi, a stroke past --stroke-limit. PERIODIC: digitised points of a regular wave (about 4 periods of
# 1.01 s on a figure's time axis 1.3% short) repeated with --period, and refused with a period longer than them.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHFLUME} invert ${RECORD} --depth 0.5 --distance 2 --ramp 3 --out ${OUT}/ok
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sphflume invert exited ${rc}: ${out} ${err}")
endif()
if(NOT out MATCHES "RMS\\(predicted - record\\) / RMS\\(record\\) = 0\\.[0-9]+%")
  message(FATAL_ERROR "no band error under 1% in: ${out}")
endif()
file(STRINGS ${OUT}/ok/paddle.csv motion)
list(GET motion 0 header)
if(NOT header STREQUAL "t,X,U,A,X_cmd")
  message(FATAL_ERROR "paddle.csv header: ${header}")
endif()
file(STRINGS ${OUT}/ok/predicted.csv predicted LIMIT_COUNT 1)
if(NOT predicted STREQUAL "t,eta_record,eta_predicted")
  message(FATAL_ERROR "predicted.csv header: ${predicted}")
endif()

# A refusal: exit 2, stderr matching `pattern`, and nothing written under ${OUT}/<name>.
function(expect_refusal name what pattern)
  execute_process(COMMAND ${SPHFLUME} invert ${ARGN} --out ${OUT}/${name}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: exit ${rc}, ${err}")
  endif()
  if(EXISTS ${OUT}/${name})
    message(FATAL_ERROR "${what}: the refused inversion wrote files")
  endif()
endfunction()
expect_refusal(short "a record of two periods" "a record of at least 3 peak periods" ${SHORT} --depth 0.5 --distance 2)
expect_refusal(limit "a stroke past the limit" "--stroke-limit = 0.01.*the record needs \\|X\\| = 0.03"
               ${RECORD} --depth 0.5 --distance 2 --stroke-limit 0.01)
expect_refusal(band "a band past kd = 4 pi" "a band top f_max \\(1 \\+ taper\\) = 4.8 Hz under"
               ${RECORD} --depth 0.5 --distance 2 --band 0.3,4)

execute_process(COMMAND ${SPHFLUME} invert ${PERIODIC} --depth 0.4 --distance 1.2 --period 1.01 --harmonics 4
                        --band 0.5,2.1 --order 2 --out ${OUT}/periodic
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "repeated over 30 periods" OR NOT out MATCHES "own period 0\\.99[67]"
   OR NOT out MATCHES "record Hm0 0\\.05[78]")
  message(FATAL_ERROR "a repeated record: exit ${rc}, ${out} ${err}")
endif()
expect_refusal(too_long "a period longer than the samples" "its samples span 3\\.9[0-9]* s: allowed a record_period up to that"
               ${PERIODIC} --depth 0.4 --distance 1.2 --period 5)
