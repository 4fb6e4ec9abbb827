# The layer check runs with every build: an include that points up fails the build, before any test.
add_custom_target(layer_check ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the layers' includes (docs/architecture.md)"
  VERBATIM)
