// volfuse.Scene (from a JSON file or a dict whose "file" values may be in-memory volumes,
// meshes and lines), volfuse.Camera and the transfer function presets.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <stdexcept>

#include <volfuse/error.hpp>
#include <volfuse/scene_loader.hpp>

#include "bindings.hpp"
#include "python_types.hpp"

namespace volfuse::python {
namespace {

// Replaces the volfuse.Volume, volfuse.Mesh and volfuse.Lines objects given as "file" of the
// dict's volumes, meshes and lines by names the loader takes from `overrides`.
py::dict with_memory_files(const py::dict& given, SceneOverrides& overrides) {
    py::dict copy = py::module_::import("copy").attr("copy")(given);
    for (const char* list : {"volumes", "meshes", "lines"}) {
        if (!copy.contains(list) || !py::isinstance<py::list>(copy[list]))
            continue; // the loader reports what is wrong with it
        py::list entries;
        int i = 0;
        for (py::handle entry : py::list(copy[list])) {
            if (py::isinstance<py::dict>(entry)) {
                py::dict e = py::module_::import("copy").attr("copy")(entry);
                if (e.contains("file")) {
                    const py::object file = e["file"];
                    const std::string name =
                        "<python " + std::string(list) + "[" + std::to_string(i) + "]>";
                    if (py::isinstance<PyVolume>(file)) {
                        overrides.volumes[name] = file.cast<const PyVolume&>().volume;
                        e["file"] = name;
                    } else if (py::isinstance<PyMesh>(file)) {
                        overrides.meshes[name] = file.cast<const PyMesh&>().mesh;
                        e["file"] = name;
                    } else if (py::isinstance<PyLines>(file)) {
                        overrides.lines[name] = file.cast<const PyLines&>().lines;
                        e["file"] = name;
                    }
                }
                entries.append(e);
            } else {
                entries.append(entry);
            }
            ++i;
        }
        copy[list] = entries;
    }
    return copy;
}

SceneOverrides size_override(const std::optional<std::pair<int, int>>& size) {
    SceneOverrides o;
    if (size) {
        if (size->first < 1 || size->second < 1)
            throw InputError("size", "expected (width, height) of at least 1 pixel");
        o.width = size->first;
        o.height = size->second;
    }
    return o;
}

glm::dvec3 vec3_of(const std::array<double, 3>& v) {
    return {v[0], v[1], v[2]};
}
std::array<double, 3> array_of(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}

// A preset's control points as an n x 5 array of [s, r, g, b, a], the rows a scene's
// "points" and Renderer.set_transfer_function take (to plot it, or edit it into another).
py::array_t<double> preset_points(const std::string& name) {
    TransferFunction tf;
    try {
        tf = TransferFunction::preset(name);
    } catch (const std::invalid_argument& e) {
        throw InputError("preset_points", e.what());
    }
    py::array_t<double> rows({py::ssize_t(tf.points().size()), py::ssize_t(5)});
    auto w = rows.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
        const ControlPoint& p = tf.points()[std::size_t(i)];
        w(i, 0) = p.s;
        for (int c = 0; c < 4; ++c)
            w(i, c + 1) = p.rgba[c];
    }
    return rows;
}

} // namespace

void bind_scene(py::module_& m) {
    m.def("presets", &TransferFunction::preset_names,
          "The names of the transfer function presets (a scene's transfer_function.preset).");
    m.def("preset_points", &preset_points, py::arg("name"),
          "A preset's control points: an n x 5 array of [s, r, g, b, a], s in [0, 1] across "
          "the volume's window, a the opacity per opacity_unit.");
    py::class_<Camera>(m, "Camera", "A perspective or orthographic camera (world units).")
        .def(py::init<>())
        .def_property(
            "projection",
            [](const Camera& c) {
                return c.projection == Projection::Perspective ? "perspective" : "orthographic";
            },
            [](Camera& c, const std::string& p) {
                if (p != "perspective" && p != "orthographic")
                    throw InputError("projection", "expected 'perspective' or 'orthographic'");
                c.projection =
                    p == "perspective" ? Projection::Perspective : Projection::Orthographic;
            })
        .def_property(
            "eye", [](const Camera& c) { return array_of(c.eye); },
            [](Camera& c, const std::array<double, 3>& v) { c.eye = vec3_of(v); })
        .def_property(
            "target", [](const Camera& c) { return array_of(c.target); },
            [](Camera& c, const std::array<double, 3>& v) { c.target = vec3_of(v); })
        .def_property(
            "up", [](const Camera& c) { return array_of(c.up); },
            [](Camera& c, const std::array<double, 3>& v) { c.up = vec3_of(v); })
        .def_readwrite("fov", &Camera::fov_y_deg, "perspective: vertical field of view, degrees")
        .def_readwrite("height", &Camera::height, "orthographic: the view's height")
        .def("orbit", &orbit, py::arg("degrees"),
             "This camera turned about the target around its up axis.")
        .def("__repr__", [](const Camera& c) {
            char text[256];
            std::snprintf(text, sizeof(text),
                          "volfuse.Camera(eye=(%g, %g, %g), target=(%g, %g, %g))", c.eye.x, c.eye.y,
                          c.eye.z, c.target.x, c.target.y, c.target.z);
            return std::string(text);
        });

    py::class_<PyScene>(m, "Scene",
                        "A scene: volumes, meshes, camera and render settings "
                        "(docs/scene-format.md).")
        .def(py::init([](const py::dict& description, const std::string& base_dir,
                         const std::optional<std::pair<int, int>>& size) {
                 SceneOverrides overrides = size_override(size);
                 const py::dict plain = with_memory_files(description, overrides);
                 const std::string text =
                     py::module_::import("json").attr("dumps")(plain).cast<std::string>();
                 return PyScene{
                     std::make_shared<Scene>(parse_scene(text, base_dir, "<dict>", {}, overrides))};
             }),
             py::arg("description"), py::arg("base_dir") = ".", py::arg("size") = py::none(),
             "From a dict in the JSON scene format; a volume's, mesh's or lines entry's \"file\" "
             "may be a volfuse.Volume, volfuse.Mesh or volfuse.Lines; other files are relative "
             "to base_dir.")
        .def_static(
            "load",
            [](const std::string& path, const std::optional<std::pair<int, int>>& size) {
                return PyScene{std::make_shared<Scene>(load_scene(path, {}, size_override(size)))};
            },
            py::arg("path"), py::arg("size") = py::none(),
            "Reads a JSON scene file; size=(w, h) replaces the image size before the default "
            "camera is framed.")
        .def_static(
            "demo", [] { return PyScene{std::make_shared<Scene>(demo_scene())}; },
            "The built-in demo scene.")
        .def_property_readonly("width", [](const PyScene& s) { return s.scene->width; })
        .def_property_readonly("height", [](const PyScene& s) { return s.scene->height; })
        .def_property_readonly("source", [](const PyScene& s) { return s.scene->source; })
        .def_property_readonly("renderer",
                               [](const PyScene& s) { return s.scene->render.renderer; })
        .def_property(
            "camera", [](const PyScene& s) { return s.scene->camera; },
            [](PyScene& s, const Camera& c) { s.scene->camera = c; })
        .def_property_readonly("volumes",
                               [](const PyScene& s) {
                                   std::vector<std::string> names;
                                   for (const SceneVolume& v : s.scene->volumes)
                                       names.push_back(v.name);
                                   return names;
                               })
        .def_property_readonly("meshes", [](const PyScene& s) {
            std::vector<std::string> names;
            for (const SceneMesh& mesh : s.scene->meshes)
                names.push_back(mesh.name);
            return names;
        });
}

} // namespace volfuse::python
