# The volfuse CLI: render, info, diff, bench, bsp. The executable goes to the build root.
add_executable(volfuse
    main.cpp
    cli_common.cpp
    cmd_render.cpp
    cmd_info.cpp
    cmd_diff.cpp
    cmd_bench.cpp
    cmd_bsp.cpp
    cmd_dch.cpp
    dch_figures.cpp)
target_link_libraries(volfuse PRIVATE volfuse_scene volfuse_render volfuse_fusion CLI11::CLI11
    nlohmann_json::nlohmann_json)
set_target_properties(volfuse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
