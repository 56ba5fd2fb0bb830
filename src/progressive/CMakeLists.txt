# Progressive refinement (seed 001): the quality ladder, its cost model and scheduler,
# reprojection, and the renderer that draws a rung; over volfuse_render.
add_library(volfuse_progressive STATIC ladder.cpp resample.cpp cost_model.cpp
    progressive_renderer.cpp)
target_include_directories(volfuse_progressive PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(volfuse_progressive PUBLIC volfuse_render volfuse_core)
