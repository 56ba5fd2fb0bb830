# BSP fusion (seed 002): convex polyhedra, plane splitting, the BSP tree and its
# front-to-back render queue, and the random box scenes its tests and benchmarks use.
# Plain C++, no GL.
add_library(volfuse_fusion STATIC convex_polyhedron.cpp split.cpp bsp.cpp render_queue.cpp
    random_scenes.cpp scene_cells.cpp)
target_include_directories(volfuse_fusion PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(volfuse_fusion PUBLIC volfuse_core)
# The user-facing summary and cell image of include/volfuse/fusion.hpp (CLI `volfuse bsp`).
target_sources(volfuse_fusion PRIVATE cell_sets.cpp fusion_summary.cpp cell_image.cpp)
target_link_libraries(volfuse_fusion PRIVATE Threads::Threads)
