# Brick layouts, atlas packing, residency under a budget, the sampling oracle, the adaptive
# slice and pyramid rules (plain C++, label cpu).
volfuse_test(brick_layout_test LABEL cpu SOURCES brick_layout_test.cpp LIBS volfuse_sampling)
volfuse_test(residency_test LABEL cpu SOURCES residency_test.cpp LIBS volfuse_sampling)
volfuse_test(oracle_test LABEL cpu SOURCES oracle_test.cpp LIBS volfuse_sampling)
volfuse_test(adaptive_slices_test LABEL cpu SOURCES adaptive_slices_test.cpp LIBS volfuse_sampling)
