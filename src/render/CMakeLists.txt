# Rendering methods, one folder each; common/ holds what they share. volfuse_render is
# the factory (make_renderer) over all of them.
add_library(volfuse_render_common STATIC common/occupancy.cpp common/gpu_volume.cpp
    common/frame_target.cpp common/frame_stats.cpp common/pixel_ray_uniforms.cpp common/cell_programs.cpp
    common/ray_bounds.cpp common/stat_counters.cpp common/volume_atlas.cpp
    common/resident_scene.cpp common/view_projection.cpp common/oracle_texture.cpp
    common/preintegration_texture.cpp common/scene_resources.cpp)
# The project root too: render/common/bindings.hpp includes shaders/common/bindings.h.
target_include_directories(volfuse_render_common PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(volfuse_render_common PUBLIC volfuse_core volfuse_transfer volfuse_gl
    volfuse_fusion volfuse_sampling)

add_library(volfuse_render_raycast STATIC raycast/raycast_renderer.cpp
    raycast/cell_raycast_renderer.cpp)
target_link_libraries(volfuse_render_raycast PUBLIC volfuse_render_common)

add_library(volfuse_render_slice STATIC slice/slab_polygon.cpp slice/cell_slice_renderer.cpp)
target_link_libraries(volfuse_render_slice PUBLIC volfuse_render_common)

add_library(volfuse_render_abuffer STATIC abuffer/abuffer_renderer.cpp)
target_link_libraries(volfuse_render_abuffer PUBLIC volfuse_render_common)

add_library(volfuse_render_adaptive STATIC adaptive/adaptive_renderer.cpp)
target_link_libraries(volfuse_render_adaptive PUBLIC volfuse_render_common)

add_library(volfuse_render STATIC renderers.cpp)
target_link_libraries(volfuse_render PUBLIC volfuse_render_raycast volfuse_reference)
target_link_libraries(volfuse_render PUBLIC volfuse_render_slice volfuse_render_abuffer
    volfuse_render_adaptive)
