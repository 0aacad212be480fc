# Benchmarks (Google Benchmark). Built with -DQUADWALK_BUILD_BENCH=ON.
