# Benchmarks: run by hand (never timed tests). ./build/bench/throughput [steps] [out.json]
add_executable(throughput throughput.cpp)
target_link_libraries(throughput PRIVATE sphflume_core nlohmann_json::nlohmann_json)
