# Benchmarks (Google Benchmark). Built with -DQUADWALK_BUILD_BENCH=ON.

# The model stage: matched run, Fig. 5 sweep, walking limit.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE quadwalk_model benchmark::benchmark)
quadwalk_warnings(bench_model)

# The kernels behind a trial: zero-lag filter (3 x 1e6 samples, both readings, with the
# plain-biquad and bandwidth references), COM integration, energetics, load, the full chain.
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE quadwalk_pipeline quadwalk_uncertainty benchmark::benchmark)
target_compile_definitions(bench_kernels PRIVATE QUADWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
quadwalk_warnings(bench_kernels)

