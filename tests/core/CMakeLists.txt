# Tests of core: images, PNG, progress.
volfuse_test(core_image_test LABEL cpu SOURCES image_test.cpp LIBS volfuse_core PNG::PNG)
volfuse_test(core_plot_test LABEL cpu SOURCES plot_test.cpp LIBS volfuse_core)
