# cmake/git_revision.cmake away from a checkout's top (run by CTest as cmake -P): a folder in
# the build tree, which may lie inside the source checkout, gets "unknown", not the enclosing
# checkout's revision; so does any folder when git is not found. Inputs: SCRIPT (the script
# under test), WORK_DIR (a scratch folder), GIT_EXECUTABLE (may be empty).
cmake_minimum_required(VERSION 3.25)
set(tree "${WORK_DIR}/not-a-checkout")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${tree}")
file(WRITE "${WORK_DIR}/in.txt" "@VOLFUSE_VERSION@ @VOLFUSE_GIT_REVISION@")
foreach(git IN ITEMS "${GIT_EXECUTABLE}" "")
    execute_process(COMMAND "${CMAKE_COMMAND}" "-DGIT_EXECUTABLE=${git}" "-DSOURCE_DIR=${tree}"
        -DVERSION=1.2.3 "-DINPUT=${WORK_DIR}/in.txt" "-DOUTPUT=${WORK_DIR}/out.txt"
        -P "${SCRIPT}"
        RESULT_VARIABLE result)
    file(READ "${WORK_DIR}/out.txt" text)
    string(STRIP "${text}" text)
    if(NOT result EQUAL 0 OR NOT text STREQUAL "1.2.3 unknown")
        message(FATAL_ERROR "git '${git}': exit ${result}, wrote '${text}', expected '1.2.3 unknown'")
    endif()
    file(REMOVE "${WORK_DIR}/out.txt")
endforeach()
