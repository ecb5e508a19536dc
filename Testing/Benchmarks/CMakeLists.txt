# Benchmarks (not tests): run by scripts/bench, print tables and write build/bench.json.
add_executable(developability-bench EnergyBenchmark.cpp)
target_link_libraries(developability-bench PRIVATE Developability::Core)
