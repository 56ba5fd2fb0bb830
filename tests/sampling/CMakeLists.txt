# Brick layouts and atlas packing (plain C++, label cpu).
volfuse_test(brick_layout_test LABEL cpu SOURCES brick_layout_test.cpp LIBS volfuse_sampling)
