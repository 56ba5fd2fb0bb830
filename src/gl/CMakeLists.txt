# Thin layer over OpenGL 4.5 and EGL: context, shader sources and variants, objects, GL errors
# and the allocation check, timers.
# Knows no scene and no renderer.
add_library(volfuse_gl STATIC context.cpp errors.cpp shader_source.cpp program.cpp)
target_include_directories(volfuse_gl PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(volfuse_gl PUBLIC volfuse_core PkgConfig::EPOXY)
volfuse_embed_shaders(volfuse_gl ${PROJECT_SOURCE_DIR}/shaders
    common/bindings.h
    common/fullscreen.vert
    common/shading.glsl
    common/volumes.glsl
    raycast/raycast.frag
    raycast/ray_bounds.vert
    raycast/ray_bounds.frag
    common/pixel_ray.glsl
    common/stat_counters.glsl
    common/clip_planes.glsl
    adaptive/adaptive.comp
    cells/cell_volumes.glsl
    cells/mesh_surface.glsl
    raycast/cell_face.vert
    raycast/cell_exit.frag
    raycast/cell_raycast.frag
    slice/slice.vert
    slice/cell_slice.frag
    slice/mesh_face.frag
    slice/saturated_mask.frag
    abuffer/abuffer_common.glsl
    abuffer/fill.vert
    abuffer/fill.frag
    abuffer/classify.comp
    abuffer/resolve.comp)
