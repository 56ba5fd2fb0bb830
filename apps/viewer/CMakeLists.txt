# volfuse-view: the interactive viewer (GLFW window, Dear ImGui panels, a render worker thread
# that owns the library's EGL context). Built when GLFW and imgui are found (VOLFUSE_BUILD_VIEWER).
add_executable(volfuse-view
    main.cpp
    viewer.cpp
    input.cpp
    panels.cpp
    tf_editor.cpp
    pane_view.cpp
    render_worker.cpp
    progressive_seam.cpp
    scene_state.cpp
    orbit.cpp
    script.cpp
    frame_log.cpp)
target_link_libraries(volfuse-view PRIVATE volfuse_scene volfuse_render volfuse_fusion
    volfuse_progressive
    PkgConfig::GLFW PkgConfig::IMGUI PkgConfig::EPOXY CLI11::CLI11 nlohmann_json::nlohmann_json
    Threads::Threads)
target_include_directories(volfuse-view PRIVATE /usr/include/imgui/backends)
# GLFW declares no GL itself: epoxy does, in every file, whichever header comes first.
target_compile_definitions(volfuse-view PRIVATE GLFW_INCLUDE_NONE)
set_target_properties(volfuse-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Component apps: the Debian package volfuse, beside the CLI (cmake/Packaging.cmake).
install(TARGETS volfuse-view COMPONENT apps)
