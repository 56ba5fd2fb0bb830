# Installing (cmake --install) and the Debian package (cpack -G DEB): the CLI and the viewer in
# bin/, the library's public headers in include/volfuse/, its static libraries in lib/ with the
# CMake package lib/cmake/volfuse/ (find_package(volfuse) -> volfuse::volfuse), the Python
# module in VOLFUSE_PYTHON_INSTALL_DIR. The install() rules of the targets are beside them
# (src/, apps/, python/); shaders are compiled in, nothing is read from the source tree.
include(CMakePackageConfigHelpers)

set(volfuse_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/volfuse)
install(EXPORT volfuseTargets NAMESPACE volfuse:: DESTINATION ${volfuse_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/volfuseConfig.cmake.in
    ${PROJECT_BINARY_DIR}/volfuseConfig.cmake INSTALL_DESTINATION ${volfuse_cmake_dir})
# 0.x releases are all one major version: SameMajorVersion promises nothing more until 1.0.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/volfuseConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/volfuseConfig.cmake
    ${PROJECT_BINARY_DIR}/volfuseConfigVersion.cmake DESTINATION ${volfuse_cmake_dir})

# One package, volfuse_VERSION_ARCH.deb, installing under /usr. Depends: what dpkg-shlibdeps
# (dpkg-dev) finds the binaries and the Python module link, and the EGL and OpenGL dispatch
# libraries that epoxy opens at run time, which no linker sees. The -dev packages that
# find_package(volfuse) needs are suggested only: running the CLI needs none of them.
set(VOLFUSE_PACKAGE_MAINTAINER
    "volfuse maintainers <maintainers@users.noreply.volfuse.example>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME volfuse)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "fused rendering of many volumes and translucent geometry on OpenGL 4.5")
# Lines of the control file's extended description (CPack indents them).
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Renders scenes in which many volumes (CT, MRI, simulation grids) overlap,\n"
    "composited in exact depth order with translucent meshes, headless through EGL\n"
    "on any OpenGL 4.5 driver. The CLI volfuse, the viewer volfuse-view, the Python\n"
    "module and the C++ library (find_package(volfuse)).")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${VOLFUSE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Debian's epoxy takes desktop GL's entry points from libGL.so.1 under EGL too (LD_DEBUG=libs).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libgl1")
if(VOLFUSE_BUILD_PYTHON)
    # The module is built for one Python ABI (volfuse.cpython-3XY-...so), which only that
    # version loads.
    math(EXPR python_next_minor "${Python_VERSION_MINOR} + 1")
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
           ", python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~)"
           ", python3 (<< ${Python_VERSION_MAJOR}.${python_next_minor})")
endif()
# Mesa's drivers (llvmpipe without a GPU); numpy for the Python module's arrays.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, python3-numpy")
string(CONCAT CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, pkg-config, libglm-dev, nlohmann-json3-dev, "
    "libpng-dev, zlib1g-dev, libgdcm-dev, libepoxy-dev")
include(CPack)
