# Benchmarks (Google Benchmark). Built with -DQUADWALK_BUILD_BENCH=ON.

# The model stage: matched run, Fig. 5 sweep, walking limit.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE quadwalk_model benchmark::benchmark)
quadwalk_warnings(bench_model)
