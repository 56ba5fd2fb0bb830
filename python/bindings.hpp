// What the parts of the Python module register (module.cpp calls each once).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <volfuse/mesh.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::python {

namespace py = pybind11;

void bind_errors(py::module_& m);     // module.cpp
void bind_numpy_data(py::module_& m); // numpy_data.cpp: Volume, Mesh, Lines
void bind_scene(py::module_& m);      // scene_binding.cpp: Scene, Camera, presets
void bind_render(py::module_& m);     // render_binding.cpp: render, Renderer, bsp, dch

// A volume over `array` (3D, any voxel type of the readers, index (i, j, k)) with
// `affine` (4x4 world_from_index, nibabel's img.affine, or None for the identity): its
// voxels are the array's own memory when it is Fortran-ordered (i fastest, as in the
// files), else a copy in that order. Throws InputError for other shapes or types.
std::shared_ptr<const Volume> volume_from_array(const py::array& array, const py::object& affine);

} // namespace volfuse::python
