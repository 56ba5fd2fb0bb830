# Bricks of volumes and their placement in GPU atlases: plain C++ (no GL), CPU-tested.
add_library(volfuse_sampling STATIC brick_layout.cpp atlas_packing.cpp levels.cpp residency.cpp
    distance_transform.cpp oracle.cpp opacity_span.cpp adaptive_slices.cpp)
target_include_directories(volfuse_sampling PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(volfuse_sampling PUBLIC volfuse_core)
