# Tests of the volfuse CLI: run the built binary (its path is a compile definition).
add_library(volfuse_run_cli STATIC run_cli.cpp)
target_link_libraries(volfuse_run_cli PUBLIC volfuse_testing)
target_include_directories(volfuse_run_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(volfuse_run_cli PRIVATE VOLFUSE_CLI="$<TARGET_FILE:volfuse>")

volfuse_test(cli_test LABEL cpu SOURCES cli_test.cpp
             LIBS volfuse_run_cli volfuse_core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE VOLFUSE_VERSION="${PROJECT_VERSION}")
volfuse_test(exit_codes_test LABEL cpu SOURCES exit_codes_test.cpp LIBS volfuse_cli_exit_codes)
volfuse_test(cli_gltest LABEL gl SOURCES cli_gltest.cpp
             LIBS volfuse_run_cli volfuse_core nlohmann_json::nlohmann_json)
add_dependencies(volfuse_run_cli volfuse)
volfuse_test(bsp_cli_test LABEL cpu SOURCES bsp_cli_test.cpp
             LIBS volfuse_run_cli volfuse_core nlohmann_json::nlohmann_json)
target_compile_definitions(bsp_cli_test PRIVATE VOLFUSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
volfuse_test(errors_cli_gltest LABEL gl SOURCES errors_cli_gltest.cpp LIBS volfuse_run_cli)
volfuse_test(dch_cli_gltest LABEL gl SOURCES dch_cli_gltest.cpp
             LIBS volfuse_run_cli volfuse_core nlohmann_json::nlohmann_json)

# --version's git revision falls back to "unknown" away from a checkout's top or without git.
find_package(Git QUIET)
add_test(NAME git_revision_test
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/git_revision_test
            -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision_test.cmake)
set_tests_properties(git_revision_test PROPERTIES LABELS cpu)
