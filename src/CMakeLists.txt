# The SPH core in layers, each a library that links only downward (docs/architecture.md):
#   kern <- sweep <- solver <- parallel <- io <- (coupling, top level) <- run <- app
# cmake/check_layers.cmake fails the build on an include that points up.
set(SPHFLUME_INCLUDE ${CMAKE_SOURCE_DIR}/include)

# kern: pure per-pair and per-particle math, header only, no dependencies.
add_library(sphflume_kern INTERFACE)
target_include_directories(sphflume_kern INTERFACE ${SPHFLUME_INCLUDE})
target_compile_features(sphflume_kern INTERFACE cxx_std_20)

# sweep: the particle arrays, the neighbour grid and the pair sweep.
add_library(sphflume_sweep STATIC sweep/neighbour_grid.cpp)
target_link_libraries(sphflume_sweep PUBLIC sphflume_kern OpenMP::OpenMP_CXX)
target_compile_options(sphflume_sweep PRIVATE ${SPHFLUME_WARNINGS})

# solver: rates, time stepping, shifting, the stability watch and the flume builder, on resolved parameters.
add_library(sphflume_solver STATIC
  solver/flume_parameters.cpp
  solver/flume.cpp
  solver/rates.cpp
  solver/integrator.cpp
  solver/integrator_state.cpp
  solver/breaking_viscosity.cpp
  solver/shifting.cpp
  solver/viscous_stress.cpp
  solver/k_epsilon.cpp
  solver/stability.cpp
)
target_link_libraries(sphflume_solver PUBLIC sphflume_sweep)
target_compile_options(sphflume_solver PRIVATE ${SPHFLUME_WARNINGS})
# sqrt without errno in the rates: a sqrt that may set errno is a branch and a call, which keeps the pair
# loop's block of pairs from vectorising. Only there: elsewhere the flag measured 3-5% slower
# (docs/validation/performance.md).
set_source_files_properties(solver/rates.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# parallel: the slabs of a run shared among processes along the flume (pure functions of positions) and, with
# -DSPHFLUME_MPI=ON, their MPI exchange (migration and halo; the solver sees it as a ParticleDomain).
add_library(sphflume_parallel STATIC parallel/slabs.cpp parallel/process_group.cpp)
target_link_libraries(sphflume_parallel PUBLIC sphflume_solver)
target_compile_options(sphflume_parallel PRIVATE ${SPHFLUME_WARNINGS})
if(SPHFLUME_MPI)
  target_sources(sphflume_parallel PRIVATE parallel/slab_exchange.cpp)
  target_link_libraries(sphflume_parallel PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sphflume_parallel PUBLIC SPHFLUME_MPI=1)
endif()

# io: the scene model, its key table and loader, the scene report, probes, gauges, particle files and
# checkpoints. wavegen's plain-struct headers only (the paddle's wave input is part of the scene model).
# toml++ is public: the scene reader's header (scene_reader.hpp) is what a section outside io (coupling/)
# reads its keys with.
add_library(sphflume_io STATIC
  io/scene.cpp
  io/scene_keys.cpp
  io/scene_core_keys.cpp
  io/scene_key_text.cpp
  io/scene_reader.cpp
  io/scene_loader.cpp
  io/scene_tank.cpp
  io/number_table.cpp
  io/scene_fluid.cpp
  io/scene_numerics.cpp
  io/scene_time.cpp
  io/scene_gauges.cpp
  io/scene_fingerprint.cpp
  io/scene_report.cpp
  io/probes.cpp
  io/gauge_recorder.cpp
  io/break_point.cpp
  io/particle_writer.cpp
  io/checkpoint.cpp
  io/hdf5_messages.cpp
)
target_link_libraries(sphflume_io PUBLIC sphflume_solver wavegen tomlplusplus::tomlplusplus
  PRIVATE hdf5::hdf5)
target_compile_options(sphflume_io PRIVATE ${SPHFLUME_WARNINGS})

# run: the time loop, its outputs and run.json.
add_library(sphflume_run STATIC run/run_scene.cpp run/shared_run.cpp run/run_summary.cpp run/breaking_record.cpp run/progress.cpp run/output_room.cpp)
target_link_libraries(sphflume_run PUBLIC sphflume_io sphflume_parallel PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(sphflume_run PRIVATE ${SPHFLUME_WARNINGS})
target_compile_definitions(sphflume_run PRIVATE
  SPHFLUME_BUILD_TYPE="${CMAKE_BUILD_TYPE}" SPHFLUME_VERSION="${PROJECT_VERSION}")

# Every core layer at once, for the tests and benchmarks.
add_library(sphflume_core INTERFACE)
add_library(sphflume::core ALIAS sphflume_core)
target_link_libraries(sphflume_core INTERFACE sphflume_run)
