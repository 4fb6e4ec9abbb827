# Benchmarks: run by hand (never timed tests). ./build/bench/throughput [steps] [out.json]
add_executable(throughput throughput.cpp)
target_link_libraries(throughput PRIVATE sphflume_core nlohmann_json::nlohmann_json)
# ./build/bench/inversion_accuracy: the record inversion against linear theory (docs/validation/coupling.md)
add_executable(inversion_accuracy inversion_accuracy.cpp)
target_link_libraries(inversion_accuracy PRIVATE wavegen)
