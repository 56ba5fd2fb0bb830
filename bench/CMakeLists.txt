# Micro benchmarks (Google Benchmark) of the CPU parts. The frame-time benchmarks against
# peers are scripts here (run-colin27) over `volfuse bench`; see bench/README.md.
add_executable(volfuse_micro_bench micro_bench.cpp)
target_link_libraries(volfuse_micro_bench PRIVATE volfuse_render_common benchmark::benchmark)
