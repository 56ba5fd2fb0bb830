// Volumes, meshes and streamlines from numpy arrays (volfuse.Volume, volfuse.Mesh,
// volfuse.Lines).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <string>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "bindings.hpp"
#include "python_types.hpp"

namespace volfuse::python {
namespace {

// Keeps a Python object alive for as long as voxels point into it; the last owner may be a
// renderer destroyed without the GIL held, so the release takes it.
std::shared_ptr<const void> keep_alive(py::object object) {
    auto* held = new py::object(std::move(object));
    return std::shared_ptr<const void>(held, [](const void* p) {
        py::gil_scoped_acquire gil;
        delete static_cast<const py::object*>(p);
    });
}

template <class T> VoxelData voxels_of(const py::array& array) {
    // Fortran order is the files' (i fastest); anything else is copied into it by numpy.
    const bool as_is =
        (array.flags() & py::array::f_style) && array.attr("flags").attr("aligned").cast<bool>();
    py::array_t<T, py::array::f_style> ordered =
        as_is ? py::reinterpret_borrow<py::array_t<T, py::array::f_style>>(array)
              : py::array_t<T, py::array::f_style>::ensure(array);
    if (!ordered)
        throw py::error_already_set();
    const void* data = ordered.data();
    const auto count = std::size_t(ordered.size());
    return VoxelData::view(voxel_type_of<T>(), data, count, keep_alive(std::move(ordered)), false);
}

VoxelData typed_voxels(const py::array& array) {
    const py::dtype dt = array.dtype();
    constexpr bool little = std::endian::native == std::endian::little;
    if ((dt.byteorder() == '>' && little) || (dt.byteorder() == '<' && !little))
        throw InputError("volfuse.Volume",
                         "the array's bytes are not in the machine's order; "
                         "convert it with array.astype(array.dtype.newbyteorder('='))");
    switch (dt.kind()) {
    case 'u':
        switch (dt.itemsize()) {
        case 1:
            return voxels_of<std::uint8_t>(array);
        case 2:
            return voxels_of<std::uint16_t>(array);
        case 4:
            return voxels_of<std::uint32_t>(array);
        }
        break;
    case 'i':
        switch (dt.itemsize()) {
        case 1:
            return voxels_of<std::int8_t>(array);
        case 2:
            return voxels_of<std::int16_t>(array);
        case 4:
            return voxels_of<std::int32_t>(array);
        }
        break;
    case 'f':
        switch (dt.itemsize()) {
        case 4:
            return voxels_of<float>(array);
        case 8:
            return voxels_of<double>(array);
        }
        break;
    }
    throw InputError("volfuse.Volume",
                     "voxel type " + dt.attr("name").cast<std::string>() +
                         ": expected uint8, int8, uint16, int16, uint32, int32, float32 or "
                         "float64 (the readers' types)");
}

glm::dmat4 affine_of(const py::object& affine) {
    if (affine.is_none())
        return glm::dmat4(1.0);
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(affine);
    if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
        throw InputError("volfuse.Volume", "affine: expected a 4x4 array (world from index, as "
                                           "nibabel's img.affine)");
    glm::dmat4 m(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m[c][r] = a.at(r, c); // glm is column-major
    return m;
}

py::array_t<double> affine_array(const glm::dmat4& m) {
    py::array_t<double> a({4, 4});
    auto w = a.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            w(r, c) = m[c][r];
    return a;
}

template <class T, int N> std::vector<T> rows_of(const py::object& object, const char* what) {
    using E = typename T::value_type;
    const auto a = py::array_t<E, py::array::c_style | py::array::forcecast>::ensure(object);
    if (!a || a.ndim() != 2 || a.shape(1) != N)
        throw InputError("volfuse.Mesh",
                         std::string(what) + ": expected an n x " + std::to_string(N) + " array");
    std::vector<T> rows(std::size_t(a.shape(0)));
    const auto r = a.template unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
        for (int c = 0; c < N; ++c)
            rows[std::size_t(i)][c] = r(i, c);
    return rows;
}

// numpy's spelling of an array's shape: "(3,)", "(4, 2)".
std::string shape_text(const py::array& a) {
    std::string text = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
        text += (d ? ", " : "") + std::to_string(a.shape(d));
    return text + (a.ndim() == 1 ? ",)" : ")");
}

// One streamline: an n x 3 array of finite numbers (world mm), n >= 2, as its points.
std::vector<glm::dvec3> streamline_of(const py::handle& item, std::size_t index) {
    const std::string where = "streamlines[" + std::to_string(index) + "]";
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(item);
    if (!a)
        throw InputError("volfuse.Lines", where + ": expected an n x 3 array of numbers, got " +
                                              Py_TYPE(item.ptr())->tp_name);
    if (a.ndim() != 2 || a.shape(1) != 3)
        throw InputError("volfuse.Lines", where +
                                              ": expected an n x 3 array (a row x, y, z per "
                                              "point), got shape " +
                                              shape_text(a));
    if (a.shape(0) < 2)
        throw InputError("volfuse.Lines", where + ": " + std::to_string(a.shape(0)) +
                                              (a.shape(0) == 1 ? " point" : " points") +
                                              "; a streamline needs at least 2");
    std::vector<glm::dvec3> points(std::size_t(a.shape(0)));
    const auto r = a.unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        points[std::size_t(i)] = {r(i, 0), r(i, 1), r(i, 2)};
        if (!std::isfinite(r(i, 0)) || !std::isfinite(r(i, 1)) || !std::isfinite(r(i, 2)))
            throw InputError("volfuse.Lines", where + ": point " + std::to_string(i) +
                                                  " is not finite (NaN or infinity)");
    }
    return points;
}

// Streamlines from any sequence of n x 3 arrays: a list, a tuple, or nibabel's and dipy's
// ArraySequence (tractogram.streamlines); one array alone is refused, not read row by row.
LineSet lines_of(const py::object& streamlines) {
    if (py::isinstance<py::array>(streamlines))
        throw InputError("volfuse.Lines", "expected a list of n x 3 arrays (one per streamline), "
                                          "got a single array; a lone streamline goes in a list: "
                                          "volfuse.Lines([points])");
    if (py::isinstance<py::str>(streamlines) || py::isinstance<py::dict>(streamlines) ||
        !py::isinstance<py::iterable>(streamlines))
        throw InputError("volfuse.Lines",
                         std::string("expected a list of n x 3 arrays (one per streamline), got ") +
                             Py_TYPE(streamlines.ptr())->tp_name);
    LineSet set;
    for (py::handle item : streamlines)
        set.lines.push_back(streamline_of(item, set.lines.size()));
    if (set.lines.empty())
        throw InputError("volfuse.Lines", "no streamlines: the list is empty");
    return set;
}

std::size_t point_count(const LineSet& set) {
    std::size_t n = 0;
    for (const auto& line : set.lines)
        n += line.size();
    return n;
}

} // namespace

std::shared_ptr<const Volume> volume_from_array(const py::array& array, const py::object& affine) {
    if (array.ndim() != 3)
        throw InputError("volfuse.Volume", "expected a 3D array indexed [i, j, k], got " +
                                               std::to_string(array.ndim()) + " dimensions");
    for (int a = 0; a < 3; ++a)
        if (array.shape(a) < 1 || array.shape(a) > std::numeric_limits<int>::max())
            throw InputError("volfuse.Volume", "every axis needs 1 .. 2^31 - 1 voxels");
    auto v = std::make_shared<Volume>();
    v->dims = glm::ivec3(int(array.shape(0)), int(array.shape(1)), int(array.shape(2)));
    v->values = typed_voxels(array);
    v->world_from_index = affine_of(affine);
    if (glm::determinant(glm::dmat3(v->world_from_index)) == 0.0)
        throw InputError("volfuse.Volume", "affine: its 3x3 part is singular");
    return v;
}

void bind_numpy_data(py::module_& m) {
    py::class_<PyVolume>(m, "Volume",
                         "A volume: voxels indexed [i, j, k] and a world_from_index "
                         "affine.")
        .def(py::init([](const py::array& array, const py::object& affine) {
                 return PyVolume{volume_from_array(array, affine)};
             }),
             py::arg("array"), py::arg("affine") = py::none(),
             "Over a 3D numpy array (Fortran order is used without copying) and a 4x4 affine "
             "(nibabel's img.affine; None: the identity).")
        .def_static(
            "load",
            [](const std::string& path) {
                return PyVolume{std::make_shared<const Volume>(load_volume(path))};
            },
            py::arg("path"), "Reads a volume file (NIfTI, NRRD, MetaImage, DICOM, VTK, ...).")
        .def_property_readonly("shape",
                               [](const PyVolume& v) {
                                   return py::make_tuple(v.volume->dims.x, v.volume->dims.y,
                                                         v.volume->dims.z);
                               })
        .def_property_readonly(
            "dtype", [](const PyVolume& v) { return voxel_type_name(v.volume->values.type()); })
        .def_property_readonly(
            "affine", [](const PyVolume& v) { return affine_array(v.volume->world_from_index); })
        .def("__repr__", [](const PyVolume& v) {
            const glm::ivec3 d = v.volume->dims;
            return "volfuse.Volume(" + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" +
                   std::to_string(d.z) + " " + voxel_type_name(v.volume->values.type()) + ")";
        });

    py::class_<PyMesh>(m, "Mesh", "A triangle mesh: vertex positions and triangles.")
        .def(py::init([](const py::object& vertices, const py::object& triangles,
                         const py::object& normals) {
                 auto mesh = std::make_shared<TriangleMesh>();
                 mesh->positions = rows_of<glm::dvec3, 3>(vertices, "vertices");
                 mesh->triangles = rows_of<glm::uvec3, 3>(triangles, "triangles");
                 if (!normals.is_none())
                     mesh->normals = rows_of<glm::dvec3, 3>(normals, "normals");
                 for (const glm::uvec3& t : mesh->triangles)
                     for (int c = 0; c < 3; ++c)
                         if (t[c] >= mesh->positions.size())
                             throw InputError(
                                 "volfuse.Mesh",
                                 "triangles: index " + std::to_string(t[c]) + " past the " +
                                     std::to_string(mesh->positions.size()) + " vertices");
                 if (!mesh->normals.empty() && mesh->normals.size() != mesh->positions.size())
                     throw InputError("volfuse.Mesh", "normals: expected one per vertex");
                 return PyMesh{std::move(mesh)};
             }),
             py::arg("vertices"), py::arg("triangles"), py::arg("normals") = py::none())
        .def_static(
            "load",
            [](const std::string& path) {
                return PyMesh{std::make_shared<const TriangleMesh>(load_mesh(path))};
            },
            py::arg("path"), "Reads a mesh file (PLY, OBJ, STL, OFF).")
        .def_property_readonly("vertex_count",
                               [](const PyMesh& mesh) { return mesh.mesh->positions.size(); })
        .def_property_readonly("triangle_count",
                               [](const PyMesh& mesh) { return mesh.mesh->triangles.size(); });

    py::class_<PyLines>(m, "Lines",
                        "Streamlines (polylines in world mm), drawn as tubes where a scene's "
                        "lines[i].file names them.")
        .def(py::init([](const py::object& streamlines) {
                 return PyLines{std::make_shared<const LineSet>(lines_of(streamlines))};
             }),
             py::arg("streamlines"),
             "From a list of n x 3 arrays of world mm, n >= 2 (nibabel's or dipy's "
             "streamlines).")
        .def_static(
            "load",
            [](const std::string& path) {
                return PyLines{std::make_shared<const LineSet>(load_lines(path))};
            },
            py::arg("path"), "Reads a TrackVis .trk or MRtrix .tck file.")
        .def("__len__", [](const PyLines& l) { return l.lines->lines.size(); })
        .def_property_readonly("point_count",
                               [](const PyLines& l) { return point_count(*l.lines); })
        .def("__repr__", [](const PyLines& l) {
            return "volfuse.Lines(" + std::to_string(l.lines->lines.size()) + " streamlines, " +
                   std::to_string(point_count(*l.lines)) + " points)";
        });
}

} // namespace volfuse::python
