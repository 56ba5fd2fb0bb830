# volfuse: fused rendering of many volumes and translucent geometry on OpenGL 4.5.
cmake_minimum_required(VERSION 3.25)
project(volfuse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VOLFUSE_WERROR "Treat compiler warnings as errors" OFF)
option(VOLFUSE_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(VOLFUSE_BUILD_TESTS "Build the test suite" ON)
option(VOLFUSE_BUILD_BENCH "Build the Google Benchmark micro benchmarks" ON)
# libFuzzer targets of fuzz/, one per reader (clang only, in a build directory of its own:
# scripts/fuzz configures build-fuzz with clang++-14). Everything in such a build is compiled
# with coverage and the address and undefined-behaviour sanitizers; the g++ build is untouched.
option(VOLFUSE_FUZZ "Build the libFuzzer targets (clang, fuzz/)" OFF)
# The Python module (python/, pybind11 from Debian); not in sanitizer or fuzzing builds,
# whose runtimes a plain python3 cannot load.
if(VOLFUSE_SANITIZE OR VOLFUSE_FUZZ)
    set(python_default OFF)
else()
    set(python_default ON)
endif()
option(VOLFUSE_BUILD_PYTHON "Build the Python module (python/)" ${python_default})
if(VOLFUSE_BUILD_PYTHON)
    # The module links the static libraries into a shared object.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_options(-Wall -Wextra -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+
    # at -O2 (GCC bug 105329); fixed in GCC 13.
    add_compile_options(-Wno-restrict)
endif()
if(VOLFUSE_WERROR)
    add_compile_options(-Werror)
endif()
if(VOLFUSE_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(VOLFUSE_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "VOLFUSE_FUZZ needs clang for libFuzzer: configure a build directory "
                            "of its own with -DCMAKE_CXX_COMPILER=clang++-14 (scripts/fuzz does)")
    endif()
    # Undefined behaviour aborts (a finding), it is not only printed.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

# Install layout (bin/, include/volfuse/, lib/, lib/cmake/volfuse/): cmake/Packaging.cmake.
include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GDCM REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# The interactive viewer (apps/viewer) needs GLFW 3 and Dear ImGui with its GLFW and OpenGL 3
# backends (Debian: libglfw3-dev libimgui-dev libstb-dev); it is on by default where they are.
pkg_check_modules(GLFW QUIET IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(GLFW_FOUND AND IMGUI_FOUND)
    set(volfuse_viewer_default ON)
else()
    set(volfuse_viewer_default OFF)
endif()
option(VOLFUSE_BUILD_VIEWER "Build the interactive viewer volfuse-view (GLFW, Dear ImGui)"
       ${volfuse_viewer_default})
if(VOLFUSE_BUILD_VIEWER AND NOT (GLFW_FOUND AND IMGUI_FOUND))
    message(FATAL_ERROR "VOLFUSE_BUILD_VIEWER needs GLFW 3 and Dear ImGui (pkg-config glfw3, "
                        "imgui): apt-get install libglfw3-dev libimgui-dev libstb-dev, or "
                        "configure with -DVOLFUSE_BUILD_VIEWER=OFF")
elseif(NOT VOLFUSE_BUILD_VIEWER AND GLFW_FOUND AND IMGUI_FOUND)
    message(STATUS "volfuse-view (the interactive viewer) is not built: VOLFUSE_BUILD_VIEWER=OFF")
elseif(NOT VOLFUSE_BUILD_VIEWER)
    set(missing "")
    if(NOT GLFW_FOUND)
        string(APPEND missing " GLFW 3 (pkg-config glfw3)")
    endif()
    if(NOT IMGUI_FOUND)
        string(APPEND missing " Dear ImGui (pkg-config imgui)")
    endif()
    message(STATUS "volfuse-view (the interactive viewer) is not built: missing${missing}; "
                   "apt-get install libglfw3-dev libimgui-dev libstb-dev, then configure "
                   "with -DVOLFUSE_BUILD_VIEWER=ON")
endif()

include(cmake/EmbedShaders.cmake)

add_subdirectory(src)
add_subdirectory(apps)
if(VOLFUSE_BUILD_PYTHON)
    # Debian's python3 (python3-numpy, python3-pytest) unless Python_EXECUTABLE is given:
    # a python3 earlier on the PATH (pyenv, a venv) may lack numpy.
    if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
        set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    set(PYBIND11_FINDPYTHON ON)
    find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
    find_package(pybind11 CONFIG REQUIRED)
    # Where `cmake --install` and python3-volfuse put the module: Debian's python3 finds it in
    # /usr/lib/python3/dist-packages (its modules carry their ABI tag, so one folder serves all
    # versions); under /usr/local it looks in lib/python3.X/dist-packages instead.
    set(VOLFUSE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
        "Install folder of the Python module, relative to the install prefix")
    add_subdirectory(python)
endif()
if(VOLFUSE_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()
if(VOLFUSE_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(VOLFUSE_FUZZ)
    add_subdirectory(fuzz)
endif()

include(cmake/Packaging.cmake)
