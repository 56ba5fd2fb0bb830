# Tests of fusion/: polyhedra and plane splitting, BSP properties over random scenes,
# and the build timing / complexity table (printed).
volfuse_test(fusion_test LABEL cpu
    SOURCES split_test.cpp bsp_test.cpp bsp_property_test.cpp
    LIBS volfuse_fusion)
volfuse_test(fusion_timing_test LABEL cpu
    SOURCES bsp_timing_test.cpp
    LIBS volfuse_fusion)
volfuse_test(fusion_summary_test LABEL cpu
    SOURCES fusion_summary_test.cpp
    LIBS volfuse_fusion volfuse_transfer) # SceneVolume holds a TransferFunction
