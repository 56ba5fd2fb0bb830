# The Python module `volfuse` (pybind11 from Debian's pybind11-dev): scenes from files,
# dicts and numpy arrays, frames as numpy arrays. Built into build/python (import it with
# PYTHONPATH=build/python); its tests are pytest files in tests/python.
pybind11_add_module(volfuse_python module.cpp numpy_data.cpp scene_binding.cpp
    render_binding.cpp)
set_target_properties(volfuse_python PROPERTIES OUTPUT_NAME volfuse
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(volfuse_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(volfuse_python PRIVATE volfuse_scene volfuse_render volfuse_progressive
    nlohmann_json::nlohmann_json)
# Component python: the Debian package python3-volfuse (cmake/Packaging.cmake).
install(TARGETS volfuse_python LIBRARY DESTINATION ${VOLFUSE_PYTHON_INSTALL_DIR} COMPONENT python)
