# Tests: *_test.cpp run on the CPU alone (label cpu); *_gltest.cpp need an EGL
# context (label gl). `ctest -L cpu` / `ctest -L gl` select them. Tests that need
# the real data of scripts/fetch-data skip with a message when data/ is absent.
set(VOLFUSE_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(VOLFUSE_TEST_OUTPUT ${PROJECT_BINARY_DIR}/test-output)

# volfuse_test(NAME LABEL cpu|gl SOURCES ... LIBS ...)
function(volfuse_test name)
    cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} volfuse_testing GTest::gtest_main)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL}
        ENVIRONMENT "VOLFUSE_DATA_DIR=${VOLFUSE_DATA_DIR};VOLFUSE_TEST_OUTPUT=${VOLFUSE_TEST_OUTPUT}")
endfunction()

add_subdirectory(common)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(transfer)
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(fusion)
add_subdirectory(sampling)
add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(progressive)
add_subdirectory(cli)
add_subdirectory(geometry)
if(VOLFUSE_BUILD_VIEWER)
    add_subdirectory(viewer)
endif()
