# Geometry generators (DESIGN.md §3 geometry/): closed shapes now; tubes, spheres and
# sticks, ribbons and marching cubes later. Plain C++, no GL.
add_library(volfuse_geometry STATIC shapes.cpp)
target_include_directories(volfuse_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(volfuse_geometry PUBLIC volfuse_core)
