# install_consumer_test: `cmake --install` of this build into a scratch prefix (and of each of
# its components, which must hold the same files between them), then a project of its own
# (consumer/) found through find_package(volfuse) that renders the demo scene on GL, and the
# installed CLI and Python module. Not in sanitizer or fuzzing builds: their static
# libraries need the sanitizer runtimes, which a consumer does not link (and those builds run
# no GL tests).
if(VOLFUSE_SANITIZE OR VOLFUSE_FUZZ)
    return()
endif()
# With the Python module, the test imports the installed one too (from the scratch prefix: not
# where an absolute VOLFUSE_PYTHON_INSTALL_DIR puts it).
set(python_args "")
if(VOLFUSE_BUILD_PYTHON AND NOT IS_ABSOLUTE "${VOLFUSE_PYTHON_INSTALL_DIR}")
    set(python_args -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${VOLFUSE_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_consumer_test
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
            -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DOUTPUT_DIR=${VOLFUSE_TEST_OUTPUT}
            "-DGENERATOR=${CMAKE_GENERATOR}" -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
            -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=$<CONFIG>
            ${python_args}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.cmake)
set_tests_properties(install_consumer_test PROPERTIES LABELS gl TIMEOUT 300)
