# Run by CTest as cmake -P (tests/install/CMakeLists.txt): installs BUILD_DIR into
# WORK_DIR/prefix, and each of its install components into a prefix of its own to check that
# they hold those files once each, configures and builds CONSUMER_DIR against WORK_DIR/prefix
# with the build's generator and compiler, runs it (it writes OUTPUT_DIR/install_consumer.png)
# and the installed CLI, and, given PYTHON, imports the module installed in PREFIX/PYTHON_DIR.
# Each step that fails stops the test with what it printed.
cmake_minimum_required(VERSION 3.25)
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
# A fresh prefix every run: files left by an earlier run must not hide a missing install rule.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}" "${OUTPUT_DIR}")

# step(WHAT COMMAND...): runs COMMAND in WORK_DIR (outside the source tree); fails naming WHAT.
function(step what)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "install_consumer_test: ${what} failed (${result}):\n${out}")
    endif()
    message(STATUS "${what}: ok")
    set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("cmake --install ${BUILD_DIR} --prefix ${prefix} (is everything built?)"
    "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --config "${BUILD_TYPE}")
# cpack makes a package of each component (cmake/Packaging.cmake): an install rule without
# COMPONENT would put its files in a package volfuse-Unspecified, one in two components in two
# packages that dpkg refuses to install together.
file(GLOB_RECURSE installed LIST_DIRECTORIES false RELATIVE "${prefix}" "${prefix}/*")
set(in_components "")
foreach(component IN ITEMS apps dev python)
    set(component_prefix "${WORK_DIR}/component-${component}")
    step("cmake --install ${BUILD_DIR} --component ${component}" "${CMAKE_COMMAND}" --install
        "${BUILD_DIR}" --prefix "${component_prefix}" --config "${BUILD_TYPE}"
        --component ${component})
    file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${component_prefix}"
        "${component_prefix}/*")
    list(APPEND in_components ${files})
endforeach()
set(in_none ${installed})
if(in_components)
    list(REMOVE_ITEM in_none ${in_components})
endif()
set(seen "")
set(in_several "")
foreach(file IN LISTS in_components)
    if(file IN_LIST seen)
        list(APPEND in_several "${file}")
    endif()
    list(APPEND seen "${file}")
endforeach()
if(in_none OR in_several)
    message(FATAL_ERROR "install_consumer_test: installed files in none of the components apps, "
        "dev and python: '${in_none}'; in more than one: '${in_several}'")
endif()
# The project's warnings, as errors: the installed headers must compile cleanly for users too.
step("configuring the consumer (find_package(volfuse) from ${prefix})"
    "${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wshadow -Werror")
# Another volfuse on the machine (libvolfuse-dev in /usr) must not have been taken instead.
file(STRINGS "${consumer_build}/CMakeCache.txt" found REGEX "^volfuse_DIR:")
string(FIND "${found}" "volfuse_DIR:PATH=${prefix}/" at)
if(NOT at EQUAL 0)
    message(FATAL_ERROR "install_consumer_test: the consumer found '${found}', not the package "
                        "installed in ${prefix}")
endif()
step("building the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}")
step("running the consumer" "${consumer_build}/volfuse_consumer"
    "${OUTPUT_DIR}/install_consumer.png")
message(STATUS "${step_output}")
step("running the installed CLI" "${prefix}/bin/volfuse" render --demo --size 32x32
    -o "${WORK_DIR}/cli.png")
if(NOT EXISTS "${WORK_DIR}/cli.png")
    message(FATAL_ERROR "install_consumer_test: the installed CLI wrote no ${WORK_DIR}/cli.png")
endif()
if(PYTHON)
    # The installed module, not build/python's: its path must be the prefix's.
    set(module_dir "${prefix}/${PYTHON_DIR}")
    step("importing the installed Python module from ${module_dir}"
        "${CMAKE_COMMAND}" -E env "PYTHONPATH=${module_dir}" "${PYTHON}" -c
        "import sys, volfuse; assert volfuse.__file__.startswith(sys.argv[1]), volfuse.__file__; \
assert volfuse.render(volfuse.Scene.demo(), size=(16, 16)).shape == (16, 16, 4)"
        "${module_dir}/")
endif()
