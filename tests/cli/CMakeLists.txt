# Tests of the volfuse CLI: run the built binary (its path is a compile definition).
volfuse_test(cli_test LABEL cpu SOURCES cli_test.cpp LIBS volfuse_core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE VOLFUSE_CLI="$<TARGET_FILE:volfuse>")
add_dependencies(cli_test volfuse)
