# Installing (cmake --install) and the Debian packages (cpack -G DEB): the CLI and the viewer in
# bin/, the library's public headers in include/volfuse/, its static libraries in lib/ with the
# CMake package lib/cmake/volfuse/ (find_package(volfuse) -> volfuse::volfuse), the Python
# module in VOLFUSE_PYTHON_INSTALL_DIR. The install() rules of the targets are beside them
# (src/, apps/, python/), each in one of three components, one .deb each: apps (volfuse), dev
# (libvolfuse-dev), python (python3-volfuse); `cmake --install` without --component installs
# all three. Shaders are compiled in, nothing is read from the source tree.
include(CMakePackageConfigHelpers)

set(volfuse_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/volfuse)
install(EXPORT volfuseTargets NAMESPACE volfuse:: DESTINATION ${volfuse_cmake_dir} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/volfuseConfig.cmake.in
    ${PROJECT_BINARY_DIR}/volfuseConfig.cmake INSTALL_DESTINATION ${volfuse_cmake_dir})
# 0.x releases are all one major version: SameMajorVersion promises nothing more until 1.0.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/volfuseConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/volfuseConfig.cmake
    ${PROJECT_BINARY_DIR}/volfuseConfigVersion.cmake DESTINATION ${volfuse_cmake_dir}
    COMPONENT dev)

# Three packages, NAME_VERSION_ARCH.deb, installing under /usr, the split Debian makes: the
# programs, the library for building against (-dev), the Python module (python3-). None needs
# another: the libraries are static, linked into the programs and the module alike. The Depends
# of the programs and the module: what dpkg-shlibdeps (dpkg-dev) finds them link, and the EGL
# and OpenGL dispatch libraries that epoxy opens at run time, which no linker sees.
set(VOLFUSE_PACKAGE_MAINTAINER
    "volfuse maintainers <maintainers@users.noreply.volfuse.example>"
    CACHE STRING "Maintainer field of the Debian packages")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME volfuse)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${VOLFUSE_PACKAGE_MAINTAINER}")
# CPACK_PACKAGE_DESCRIPTION_SUMMARY stays unset: CPack would put it above each component's own
# description as the summary line of all three. Each description's first line is its package's
# summary, the rest the control file's extended description (CPack indents it, and makes an
# empty line the " ." between paragraphs).
string(CONCAT volfuse_description_tail
    "Renders scenes in which many volumes (CT, MRI, simulation grids) overlap,\n"
    "composited in exact depth order with translucent meshes, headless through EGL\n"
    "on any OpenGL 4.5 driver.")
# Debian's epoxy takes desktop GL's entry points from libGL.so.1 under EGL too (LD_DEBUG=libs).
set(volfuse_gl_depends "libegl1, libgl1")

set(CPACK_DEBIAN_APPS_PACKAGE_NAME volfuse)
set(CPACK_DEBIAN_APPS_PACKAGE_SECTION science)
set(CPACK_DEBIAN_APPS_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_APPS_PACKAGE_DEPENDS "${volfuse_gl_depends}")
# Mesa's drivers: llvmpipe without a GPU.
set(CPACK_DEBIAN_APPS_PACKAGE_RECOMMENDS libgl1-mesa-dri)
string(CONCAT CPACK_DEBIAN_APPS_DESCRIPTION
    "fused rendering of many volumes and translucent geometry on OpenGL 4.5\n"
    "${volfuse_description_tail}\n\n"
    "This package holds the command-line program volfuse and the interactive\n"
    "viewer volfuse-view.")

# What building against the library needs: the static libraries reach their dependencies
# through the installed volfuseConfig.cmake's find_dependency calls (cmake/volfuseConfig.cmake.in),
# one -dev package each: Threads (glibc's), glm, nlohmann_json 3.10, PNG, ZLIB, GDCM, and
# pkg-config for epoxy, which has no CMake package. libepoxy-dev brings EGL's and GL's, and so
# the libraries epoxy opens at run time. cmake reads the package; static archives give
# dpkg-shlibdeps nothing to read.
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libvolfuse-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
string(CONCAT CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "cmake, libc6-dev | libc-dev, libglm-dev, "
    "nlohmann-json3-dev (>= 3.10), libpng-dev, zlib1g-dev, libgdcm-dev, pkg-config, libepoxy-dev")
string(CONCAT CPACK_DEBIAN_DEV_DESCRIPTION
    "fused volume rendering on OpenGL 4.5 - C++ development files\n"
    "${volfuse_description_tail}\n\n"
    "This package holds the C++20 library: its headers, its static libraries and\n"
    "the CMake package (find_package(volfuse) gives the target volfuse::volfuse).")

if(VOLFUSE_BUILD_PYTHON)
    set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-volfuse)
    set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
    set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
    # The module is built for one Python ABI (volfuse.cpython-3XY-...so), which only that
    # version loads.
    math(EXPR python_next_minor "${Python_VERSION_MINOR} + 1")
    string(CONCAT CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${volfuse_gl_depends}"
           ", python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~)"
           ", python3 (<< ${Python_VERSION_MAJOR}.${python_next_minor})")
    # numpy for the module's arrays (volumes in, frames out); Mesa's drivers as for the programs.
    set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS "python3-numpy, libgl1-mesa-dri")
    string(CONCAT CPACK_DEBIAN_PYTHON_DESCRIPTION
        "fused volume rendering on OpenGL 4.5 - Python 3 module\n"
        "${volfuse_description_tail}\n\n"
        "This package holds the Python module volfuse: scenes from files, dicts and\n"
        "numpy arrays, rendered to numpy arrays.")
endif()
include(CPack)
