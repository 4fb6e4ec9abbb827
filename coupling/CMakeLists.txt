# coupling: the far-field wave input turned into the paddle's motion. On wavegen and the core's
# BoundaryMotion; the core never includes it.
add_library(sphflume_coupling STATIC
  src/wavegen_paddle.cpp
  src/paddle_run.cpp
)
target_include_directories(sphflume_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sphflume_coupling PUBLIC sphflume_io wavegen)
target_compile_options(sphflume_coupling PRIVATE ${SPHFLUME_WARNINGS})
