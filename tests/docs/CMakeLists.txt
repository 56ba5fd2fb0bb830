# Docs checked against the tree: docs/errors.md's table of bad inputs and their messages.
volfuse_test(errors_table_test LABEL cpu SOURCES errors_table_test.cpp
             LIBS volfuse_scene volfuse_io volfuse_io_test_files)
target_include_directories(errors_table_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_compile_definitions(errors_table_test PRIVATE VOLFUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
