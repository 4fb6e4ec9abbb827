# coupling: the far-field wave input turned into the paddle's motion, and the scene's paddle section (its
# keys, reader, checks and report lines, plugged into io's loader). On wavegen and the core's
# BoundaryMotion; the core never includes it.
add_library(sphflume_coupling STATIC
  src/wavegen_paddle.cpp
  src/paddle_run.cpp
  src/paddle_keys.cpp
  src/paddle_section.cpp
  src/paddle_file_wave.cpp
  src/file_wave.cpp
  src/paddle_checks.cpp
  src/paddle_report.cpp
  src/reference_section.cpp
  src/flume_scene.cpp
)
target_include_directories(sphflume_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sphflume_coupling PUBLIC sphflume_io wavegen)
target_compile_options(sphflume_coupling PRIVATE ${SPHFLUME_WARNINGS})
