# Progressive refinement: the ladder, cost model, scheduler and image resampling (cpu), and
# the rung renderers over shared uploads (gl).
volfuse_test(progressive_test LABEL cpu SOURCES progressive_test.cpp LIBS volfuse_progressive)
volfuse_test(progressive_gltest LABEL gl SOURCES progressive_gltest.cpp ../render/scenes.cpp
             LIBS volfuse_progressive)
