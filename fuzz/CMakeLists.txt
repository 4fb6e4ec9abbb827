# Fuzz targets for what a user's files reach (docs/fuzzing.md). Each target's entry point is built twice: with
# libFuzzer when SPHFLUME_FUZZ is on (clang), and always as a replay program that the unit tier runs over the
# seed corpus and over fuzz/regressions/, the inputs fuzz runs found (each a fixed crash or bad error).
set(sphflume_fuzz_targets scene record motion checkpoint)
set(sphflume_fuzz_libs_scene sphflume_coupling sphflume_core)
set(sphflume_fuzz_libs_record sphflume_app)
set(sphflume_fuzz_libs_motion sphflume_coupling sphflume_core)
set(sphflume_fuzz_libs_checkpoint sphflume_core)

add_executable(checkpoint_seed checkpoint_seed.cpp)
target_link_libraries(checkpoint_seed PRIVATE sphflume_core)

foreach(t ${sphflume_fuzz_targets})
  add_executable(${t}_replay ${t}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${t}_replay PRIVATE ${sphflume_fuzz_libs_${t}})
  target_compile_options(${t}_replay PRIVATE ${SPHFLUME_WARNINGS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # g++ 12 warns on assigning a literal to a std::string member after inlining (GCC bug 105651)
    target_compile_options(${t}_replay PRIVATE -Wno-restrict)
  endif()
  if(SPHFLUME_FUZZ)
    add_executable(${t}_fuzz ${t}_fuzz.cpp)
    target_link_libraries(${t}_fuzz PRIVATE ${sphflume_fuzz_libs_${t}})
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The replays: seeds from cases/ (a scene's data files are found from cases/), then every found input.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME fuzz.scene_replays_cases_and_found_inputs
         COMMAND scene_replay ${CMAKE_SOURCE_DIR}/cases/still_water.toml ${CMAKE_SOURCE_DIR}/cases/flume.toml
                 ${CMAKE_SOURCE_DIR}/cases/bed_pressure_flat.toml ${CMAKE_SOURCE_DIR}/cases/flume_record.toml
                 ${fuzz_dir}/regressions/scene
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/cases)
add_test(NAME fuzz.record_replays_a_record_and_found_inputs
         COMMAND record_replay ${fuzz_dir}/corpus/record ${fuzz_dir}/regressions/record)
add_test(NAME fuzz.motion_replays_a_motion_and_found_inputs
         COMMAND motion_replay ${fuzz_dir}/corpus/motion ${fuzz_dir}/regressions/motion)
add_test(NAME fuzz.checkpoint_seed_is_written
         COMMAND checkpoint_seed ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_seed.h5)
add_test(NAME fuzz.checkpoint_replays_a_checkpoint_and_found_inputs
         COMMAND checkpoint_replay ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_seed.h5 ${fuzz_dir}/regressions/checkpoint)
set_tests_properties(fuzz.checkpoint_seed_is_written PROPERTIES FIXTURES_SETUP fuzz_checkpoint_seed)
set_tests_properties(fuzz.checkpoint_replays_a_checkpoint_and_found_inputs PROPERTIES FIXTURES_REQUIRED fuzz_checkpoint_seed)
set_tests_properties(fuzz.scene_replays_cases_and_found_inputs fuzz.record_replays_a_record_and_found_inputs
                     fuzz.motion_replays_a_motion_and_found_inputs fuzz.checkpoint_seed_is_written
                     fuzz.checkpoint_replays_a_checkpoint_and_found_inputs
                     PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs|^$")
