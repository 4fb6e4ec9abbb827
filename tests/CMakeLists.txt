include(GoogleTest)

# One test binary per library; ctest labels: unit, integration, validation (slow, `ctest -L validation`).
function(sphflume_add_gtest target)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${A_SOURCES})
  target_link_libraries(${target} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    SPHFLUME_DATA_DIR="${SPHFLUME_DATA_DIR}"
    SPHFLUME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE ${SPHFLUME_WARNINGS})
endfunction()

if(SPHFLUME_BUILD_WAVEGEN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/wavegen/CMakeLists.txt)
  add_subdirectory(wavegen)
endif()
if(SPHFLUME_BUILD_CORE)
  add_subdirectory(src)
endif()
