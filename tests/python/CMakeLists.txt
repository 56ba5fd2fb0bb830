# The Python module under pytest (Debian's python3-pytest), label gl: it renders.
add_test(NAME python_test
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_test PROPERTIES LABELS gl
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VOLFUSE_DATA_DIR=${VOLFUSE_DATA_DIR};VOLFUSE_CLI=$<TARGET_FILE:volfuse>;VOLFUSE_TEST_OUTPUT=${VOLFUSE_TEST_OUTPUT}")
