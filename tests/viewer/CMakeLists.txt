# The viewer end to end: volfuse-view under xvfb-run (a real GLX window on Xvfb, llvmpipe)
# playing scripted events. One ctest entry per case so each stays well under a minute.
# CI has xvfb-run (scripts/install-deps); without it these fail, saying so.
find_program(XVFB_RUN xvfb-run)
add_executable(viewer_gltest viewer_gltest.cpp)
target_link_libraries(viewer_gltest PRIVATE volfuse_core volfuse_testing volfuse_run_cli
    nlohmann_json::nlohmann_json
    GTest::gtest_main)
target_compile_definitions(viewer_gltest PRIVATE
    VOLFUSE_VIEW="$<TARGET_FILE:volfuse-view>" VOLFUSE_CLI="$<TARGET_FILE:volfuse>"
    VOLFUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VOLFUSE_XVFB_RUN="${XVFB_RUN}")
add_dependencies(viewer_gltest volfuse-view volfuse)
# One entry per case (the executable alone runs them all).
foreach(case OrbitMatchesTheCli NearSpacingRefinesToTheSameImage FirstFrameAfterADragIsInBudget
             BadSceneIsShownNotFatal FourPanesRender)
    add_test(NAME viewer_${case} COMMAND viewer_gltest --gtest_filter=Viewer.${case})
    set_tests_properties(viewer_${case} PROPERTIES LABELS gl TIMEOUT 300
        ENVIRONMENT "VOLFUSE_DATA_DIR=${VOLFUSE_DATA_DIR};VOLFUSE_TEST_OUTPUT=${VOLFUSE_TEST_OUTPUT}")
endforeach()
