add_library(sphflume_core STATIC
  scene.cpp
  scene_loader.cpp
  flume.cpp
  neighbour_grid.cpp
  rates.cpp
  integrator.cpp
  stability.cpp
  particle_writer.cpp
  simulation.cpp
  scene_report.cpp
)
add_library(sphflume::core ALIAS sphflume_core)
target_include_directories(sphflume_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(sphflume_core PUBLIC OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus hdf5::hdf5 nlohmann_json::nlohmann_json)
target_compile_options(sphflume_core PRIVATE ${SPHFLUME_WARNINGS})
target_compile_definitions(sphflume_core PRIVATE
  SPHFLUME_BUILD_TYPE="${CMAKE_BUILD_TYPE}" SPHFLUME_VERSION="${PROJECT_VERSION}")

add_executable(sphflume app/main.cpp)
target_link_libraries(sphflume PRIVATE sphflume_core CLI11::CLI11)
target_compile_options(sphflume PRIVATE ${SPHFLUME_WARNINGS})
set_target_properties(sphflume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
