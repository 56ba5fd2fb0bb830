# The CPU reference renderer (plain C++, no GL). Private headers are included as
# "reference/...".
add_library(volfuse_reference STATIC ray_intervals.cpp bvh.cpp surface_hits.cpp ray_integrator.cpp reference_renderer.cpp)
target_include_directories(volfuse_reference PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(volfuse_reference PUBLIC volfuse_transfer volfuse_core Threads::Threads)
