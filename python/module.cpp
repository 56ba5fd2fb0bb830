// The `volfuse` Python module: its exceptions and the parts it is made of.
#include <volfuse/error.hpp>

#include "bindings.hpp"

namespace volfuse::python {

void bind_errors(py::module_& m) {
    // Bad input (a file, scene key or argument): the CLI's exit 1, a ValueError here.
    py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
    // No OpenGL 4.5 context or a driver failure: the CLI's exit 3.
    py::register_exception<GlError>(m, "GLError", PyExc_RuntimeError);
}

PYBIND11_MODULE(volfuse, m) {
    m.doc() = "volfuse: fused rendering of many volumes and translucent geometry (OpenGL 4.5). "
              "Scenes load from JSON files or dicts whose volumes and meshes may be numpy "
              "arrays; render() returns an HxWx4 numpy image.";
    bind_errors(m);
    bind_numpy_data(m);
    bind_scene(m);
    bind_render(m);
}

} // namespace volfuse::python
