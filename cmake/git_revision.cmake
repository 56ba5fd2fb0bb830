# Writes OUTPUT from INPUT (configure_file) with VOLFUSE_VERSION set to VERSION and
# VOLFUSE_GIT_REVISION to `git describe --always --dirty` of SOURCE_DIR, or "unknown" when
# GIT_EXECUTABLE is empty, git fails or SOURCE_DIR is not the top of a git checkout (a tree
# unpacked inside another repository must not take that one's revision). Run as a script
# (cmake -P) at every build by apps/volfuse/CMakeLists.txt; configure_file leaves OUTPUT
# untouched when its text is the same, so a build without a new commit recompiles nothing.
cmake_minimum_required(VERSION 3.25)
set(revision "unknown")
if(GIT_EXECUTABLE)
    execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --show-toplevel
        WORKING_DIRECTORY "${SOURCE_DIR}"
        RESULT_VARIABLE top_result OUTPUT_VARIABLE top ERROR_QUIET
        OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(top_result EQUAL 0)
        file(REAL_PATH "${top}" top)
        file(REAL_PATH "${SOURCE_DIR}" source)
        if(top STREQUAL source)
            execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty
                WORKING_DIRECTORY "${SOURCE_DIR}"
                RESULT_VARIABLE describe_result OUTPUT_VARIABLE describe ERROR_QUIET
                OUTPUT_STRIP_TRAILING_WHITESPACE)
            if(describe_result EQUAL 0 AND NOT describe STREQUAL "")
                set(revision "${describe}")
            endif()
        endif()
    endif()
endif()
set(VOLFUSE_VERSION "${VERSION}")
set(VOLFUSE_GIT_REVISION "${revision}")
configure_file("${INPUT}" "${OUTPUT}" @ONLY)
