# One library per folder; see DESIGN.md §3 for which may use which.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(transfer)
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(geometry)
add_subdirectory(fusion)
add_subdirectory(sampling)
add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(progressive)

# What other projects link: volfuse::volfuse (find_package(volfuse), cmake/volfuseConfig.cmake.in)
# stands for all of the libraries above, so that consumers do not depend on how the library is
# split into folders. They are installed as they are, static, in one export set; their private
# headers in src/ stay in the build tree (BUILD_INTERFACE), only include/volfuse/ is installed.
add_library(volfuse_library INTERFACE)
target_link_libraries(volfuse_library INTERFACE volfuse_scene volfuse_render volfuse_progressive
    volfuse_fusion)
# The public headers are C++20 (voxel_data.hpp uses std::span).
target_compile_features(volfuse_library INTERFACE cxx_std_20)
# `volfuse` is the CLI's target name; the exported one is volfuse::volfuse all the same.
set_target_properties(volfuse_library PROPERTIES EXPORT_NAME volfuse)
add_library(volfuse::volfuse ALIAS volfuse_library)
# Every library volfuse_library reaches (CMake refuses to generate when one is missing here).
# Component dev, with the headers and the CMake package: the Debian package libvolfuse-dev
# (cmake/Packaging.cmake).
install(TARGETS volfuse_library volfuse_core volfuse_io volfuse_transfer volfuse_scene
    volfuse_reference volfuse_geometry volfuse_fusion volfuse_sampling volfuse_gl
    volfuse_render_common volfuse_render_raycast volfuse_render_slice volfuse_render_abuffer
    volfuse_render_adaptive volfuse_render volfuse_progressive
    EXPORT volfuseTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/volfuse DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    COMPONENT dev)
