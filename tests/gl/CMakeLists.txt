# The GL layer: context, shader assembly and variants (label gl: needs EGL).
volfuse_test(gl_layer_gltest LABEL gl SOURCES gl_layer_gltest.cpp LIBS volfuse_gl)
