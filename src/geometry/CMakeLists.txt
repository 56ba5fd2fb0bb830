# Geometry generators (DESIGN.md §3 geometry/): closed shapes now; tubes, spheres and
# sticks, protein ribbons and marching cubes. Plain C++, no GL.
add_library(volfuse_geometry STATIC shapes.cpp)
target_include_directories(volfuse_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(volfuse_geometry PUBLIC volfuse_core)
# Tubes around polylines; atoms, sticks and bonds; marching-cubes isosurfaces.
target_sources(volfuse_geometry PRIVATE tubes.cpp atoms.cpp marching_cubes.cpp ribbon.cpp)
