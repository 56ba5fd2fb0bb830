# Tests of the geometry generators (geometry/): tubes, atoms and bonds, marching cubes.
# mesh_checks holds the closedness, orientation, volume and area checks they share.
add_library(volfuse_mesh_checks STATIC mesh_checks.cpp)
target_link_libraries(volfuse_mesh_checks PUBLIC volfuse_core GTest::gtest)

foreach(name tubes atoms marching_cubes ribbon)
    volfuse_test(geometry_${name}_test LABEL cpu SOURCES ${name}_test.cpp
        LIBS volfuse_geometry volfuse_io volfuse_mesh_checks)
endforeach()
