# app: the command line. The commands' work beyond parsing options (record analysis, CSV records, the
# transfer study) is a library, so that the tests can call it.
add_library(sphflume_app STATIC
  csv_table.cpp
  record_analysis.cpp
  transfer_study.cpp
  python_tool.cpp
  run_command.cpp
  scene_commands.cpp
  transfer_command.cpp
  invert_command.cpp
  synthesise_command.cpp
  atomic_write.cpp
  loop_command.cpp
  record_agreement.cpp
  run_json.cpp
  reference_errors.cpp
  study.cpp
  study_command.cpp
)
target_include_directories(sphflume_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sphflume_app PUBLIC sphflume_run sphflume_coupling wavegen PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(sphflume_app PRIVATE ${SPHFLUME_WARNINGS})
target_compile_definitions(sphflume_app PRIVATE SPHFLUME_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_executable(sphflume main.cpp)
target_link_libraries(sphflume PRIVATE sphflume_app CLI11::CLI11)
target_compile_options(sphflume PRIVATE ${SPHFLUME_WARNINGS})
set_target_properties(sphflume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
