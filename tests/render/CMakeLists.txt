# Renderers against the CPU reference (label gl), and their CPU-side parts (label cpu).
volfuse_test(occupancy_test LABEL cpu SOURCES occupancy_test.cpp scenes.cpp
             LIBS volfuse_render)
volfuse_test(stat_counters_gltest LABEL gl SOURCES stat_counters_gltest.cpp LIBS volfuse_render)
volfuse_test(raycast_gltest LABEL gl SOURCES raycast_gltest.cpp scenes.cpp LIBS volfuse_render)
volfuse_test(cell_raycast_gltest LABEL gl SOURCES cell_raycast_gltest.cpp scenes.cpp
             LIBS volfuse_render volfuse_geometry volfuse_io)
volfuse_test(cell_slice_gltest LABEL gl SOURCES cell_slice_gltest.cpp scenes.cpp
             LIBS volfuse_render volfuse_geometry volfuse_io)
volfuse_test(abuffer_gltest LABEL gl SOURCES abuffer_gltest.cpp scenes.cpp
             LIBS volfuse_render volfuse_geometry volfuse_io)
volfuse_test(brick_gltest LABEL gl SOURCES brick_gltest.cpp scenes.cpp LIBS volfuse_render)
volfuse_test(oracle_gltest LABEL gl SOURCES oracle_gltest.cpp scenes.cpp LIBS volfuse_render)
volfuse_test(adaptive_gltest LABEL gl SOURCES adaptive_gltest.cpp scenes.cpp LIBS volfuse_render)
