# Tests of the CPU reference renderer (CPU only): closed forms, ray/box intervals,
# the shading gradient, convergence of the default step, and the renderer's behaviour.
volfuse_test(reference_test LABEL cpu
    SOURCES test_scenes.cpp closed_form_test.cpp ray_box_test.cpp gradient_test.cpp
            convergence_test.cpp renderer_test.cpp
    LIBS volfuse_reference)
# The default step on real data (Colin27); skips when data/ is absent.
volfuse_test(reference_data_test LABEL cpu
    SOURCES reference_data_test.cpp
    LIBS volfuse_reference volfuse_io)
# The triangle BVH against brute force (random soups, degenerate cases, the bunny).
volfuse_test(bvh_test LABEL cpu
    SOURCES bvh_test.cpp
    LIBS volfuse_reference volfuse_io)
