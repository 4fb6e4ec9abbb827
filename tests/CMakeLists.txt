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
  # The unit tier of the core's layers, one binary; each test file sits in the folder of the layer it tests.
  sphflume_add_gtest(core_unit_tests
    SOURCES kern/kernels_test.cpp kern/eos_test.cpp kern/artificial_viscosity_test.cpp kern/timestep_test.cpp
            kern/boundary_force_test.cpp kern/density_diffusion_test.cpp kern/damping_test.cpp
            kern/pair_terms_test.cpp kern/shifting_test.cpp kern/xsph_test.cpp kern/laminar_sps_test.cpp
            kern/k_epsilon_test.cpp kern/gradient_correction_test.cpp kern/breaking_viscosity_test.cpp
            kern/mirrored_wall_density_test.cpp
            sweep/neighbour_grid_test.cpp sweep/support_list_test.cpp
            solver/flume_test.cpp solver/shifting_test.cpp solver/integrator_test.cpp solver/rates_test.cpp
            solver/stability_test.cpp solver/rates_analytic_test.cpp solver/viscous_stress_test.cpp
            solver/gradient_correction_test.cpp
            solver/k_epsilon_test.cpp solver/breaking_viscosity_test.cpp
            io/scene_loader_test.cpp io/scene_keys_test.cpp io/probes_test.cpp io/gauge_recorder_test.cpp
            io/checkpoint_test.cpp io/break_point_test.cpp io/scene_fingerprint_test.cpp
            run/output_room_test.cpp run/breaking_record_test.cpp parallel/slabs_test.cpp
    LIBS sphflume_core)
  target_include_directories(core_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(core_unit_tests PROPERTIES LABELS unit)

  sphflume_add_gtest(core_integration_tests
    SOURCES integration/still_water_test.cpp integration/dam_break_test.cpp integration/stability_test.cpp
            integration/viscous_decay_test.cpp integration/turbulence_decay_test.cpp
    LIBS sphflume_core sphflume_coupling hdf5::hdf5)
  target_include_directories(core_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(core_integration_tests PROPERTIES LABELS integration TIMEOUT 600)

  # The coupling layer's unit tier: the paddle section of the loader and the key table with every section.
  sphflume_add_gtest(coupling_unit_tests
    SOURCES coupling/scene_paddle_test.cpp coupling/scene_key_table_test.cpp coupling/file_wave_test.cpp
            coupling/reference_section_test.cpp
    LIBS sphflume_coupling sphflume_core)
  target_include_directories(coupling_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(coupling_unit_tests PROPERTIES LABELS unit)

  sphflume_add_gtest(coupling_integration_tests SOURCES coupling/paddle_coupling_test.cpp coupling/closed_tank_level_test.cpp LIBS sphflume_coupling sphflume_run)
  gtest_discover_tests(coupling_integration_tests TEST_PREFIX app. PROPERTIES LABELS integration TIMEOUT 600)

  sphflume_add_gtest(core_validation_tests
    SOURCES validation/dam_break_validation_test.cpp LIBS sphflume_core sphflume_app)
  target_include_directories(core_validation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(core_validation_tests PROPERTIES LABELS validation TIMEOUT 3600)
  sphflume_add_gtest(app_validation_tests SOURCES validation/regular_slope_validation_test.cpp LIBS sphflume_app)
  gtest_discover_tests(app_validation_tests TEST_PREFIX app. PROPERTIES LABELS validation TIMEOUT 3600)

  add_subdirectory(app)
  add_subdirectory(stability)
  if(SPHFLUME_MPI)
    add_subdirectory(parallel)
  endif()
endif()

# The layer rule (docs/architecture.md): the source tree passes it, and a tree with an upward include fails it.
add_test(NAME layers.source_tree_follows_the_layer_rule
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers.source_tree_follows_the_layer_rule PROPERTIES LABELS unit)
add_test(NAME layers.an_upward_include_is_refused
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/layer_fixture -DCHECK=${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake
          -P ${CMAKE_SOURCE_DIR}/cmake/layer_fixture.cmake)
set_tests_properties(layers.an_upward_include_is_refused PROPERTIES LABELS unit)
