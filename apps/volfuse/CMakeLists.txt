# The volfuse CLI: render, info, diff, bench, bsp, dch. The executable goes to the build root.
# version_strings.cpp is written at every build (cmake/git_revision.cmake): the project version
# and `git describe` of the source tree, for --version.
find_package(Git QUIET)
set(version_strings ${CMAKE_CURRENT_BINARY_DIR}/version_strings.cpp)
add_custom_target(volfuse_version_strings
    COMMAND ${CMAKE_COMMAND} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
            -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version_strings.cpp.in
            -DOUTPUT=${version_strings} -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
    BYPRODUCTS ${version_strings}
    VERBATIM)

# The exception -> exit code rule, a library of its own so tests/cli can check every class.
add_library(volfuse_cli_exit_codes STATIC exit_codes.cpp)
target_include_directories(volfuse_cli_exit_codes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(volfuse_cli_exit_codes PUBLIC volfuse_core)

add_executable(volfuse
    main.cpp
    cli_common.cpp
    cmd_render.cpp
    progressive_run.cpp
    cmd_info.cpp
    cmd_diff.cpp
    cmd_bench.cpp
    cmd_bsp.cpp
    cmd_dch.cpp
    dch_figures.cpp
    version.cpp
    ${version_strings})
add_dependencies(volfuse volfuse_version_strings)
target_include_directories(volfuse PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(volfuse PRIVATE volfuse_cli_exit_codes volfuse_scene volfuse_render
    volfuse_progressive volfuse_fusion CLI11::CLI11
    nlohmann_json::nlohmann_json)
set_target_properties(volfuse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Component apps: the Debian package volfuse (cmake/Packaging.cmake).
install(TARGETS volfuse COMPONENT apps)
