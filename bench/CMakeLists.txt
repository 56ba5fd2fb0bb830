# Micro benchmarks (Google Benchmark) of the CPU parts. The frame-time benchmarks against
# peers are scripts here (run-colin27) over `volfuse bench`; see bench/README.md.
add_executable(volfuse_micro_bench micro_bench.cpp)
target_link_libraries(volfuse_micro_bench PRIVATE volfuse_render_common benchmark::benchmark)

# BSP tree complexity and build time against the volume count (thesis 002 Figure 4.3);
# bench/run-bsp runs it and plots the CSV with bench/plot_bsp.py.
add_executable(volfuse_bsp_bench bsp_complexity.cpp)
target_link_libraries(volfuse_bsp_bench PRIVATE volfuse_fusion CLI11::CLI11)

# The cost of a renderer switch with and without shared uploads (bench/README.md, "Viewer").
add_executable(volfuse_switch_bench switch_bench.cpp)
target_link_libraries(volfuse_switch_bench PRIVATE volfuse_progressive volfuse_render volfuse_scene)
