// Rendering from Python: volfuse.render(), the persistent volfuse.Renderer, bsp() and dch().
#include <algorithm>
#include <cmath>
#include <optional>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <stdexcept>

#include <volfuse/error.hpp>
#include <volfuse/fusion.hpp>
#include <volfuse/renderer.hpp>

#include "bindings.hpp"
#include "python_types.hpp"

namespace volfuse::python {
namespace {

// The frame as H x W x 4 (row 0 at the top): float32 as rendered, or uint8 rounded and
// clamped as the PNG writer does.
py::array image_array(const Image& image, const std::string& dtype) {
    const auto h = py::ssize_t(image.height), w = py::ssize_t(image.width);
    if (dtype == "float32") {
        py::array_t<float> a({h, w, py::ssize_t(4)});
        std::copy_n(&image.pixels[0].x, image.pixels.size() * 4, a.mutable_data());
        return a;
    }
    if (dtype == "uint8") {
        py::array_t<std::uint8_t> a({h, w, py::ssize_t(4)});
        std::uint8_t* out = a.mutable_data();
        const float* in = &image.pixels[0].x;
        for (std::size_t i = 0; i < image.pixels.size() * 4; ++i)
            out[i] = std::uint8_t(std::lround(std::clamp(in[i], 0.0f, 1.0f) * 255.0f));
        return a;
    }
    throw InputError("dtype", "expected 'float32' or 'uint8', got '" + dtype + "'");
}

py::dict stats_dict(const RenderStats& st) {
    py::dict d;
    d["gpu_ms"] = st.gpu_ms;
    d["wall_ms"] = st.wall_ms;
    d["rays"] = st.rays;
    d["samples"] = st.samples;
    d["programs_compiled"] = st.programs_compiled;
    d["program_switches"] = st.program_switches;
    d["cells"] = st.cells;
    d["fragments"] = st.fragments;
    d["syntheses"] = st.syntheses;
    d["max_depth_complexity"] = st.max_depth;
    d["bricks"] = st.bricks;
    d["volume_bytes"] = st.volume_bytes;
    d["bricks_uploaded"] = st.bricks_uploaded;
    d["levels"] = st.levels;
    return d;
}

BspScheme scheme_of(const std::string& name) {
    if (name == "fast")
        return BspScheme::Fast;
    if (name == "minimum-complexity")
        return BspScheme::MinimumComplexity;
    throw InputError("scheme", "expected 'fast' or 'minimum-complexity', got '" + name + "'");
}

// A renderer over its own copy of a scene (the copy changes with the transfer functions
// and the image size; the volumes stay shared), keeping its uploads between frames.
class PyRenderer {
public:
    PyRenderer(const PyScene& scene, const std::string& name,
               const std::optional<std::pair<int, int>>& size)
        : scene_(std::make_shared<Scene>(*scene.scene)) {
        if (size) {
            if (size->first < 1 || size->second < 1)
                throw InputError("size", "expected (width, height) of at least 1 pixel");
            scene_->width = size->first;
            scene_->height = size->second;
        }
        name_ = name.empty() ? (scene_->render.renderer.empty() ? default_renderer(*scene_)
                                                                : scene_->render.renderer)
                             : name;
        renderer_ = make_renderer(name_);
        py::gil_scoped_release unlocked;
        renderer_->set_scene(*scene_);
    }

    py::array render(const std::optional<Camera>& camera, const std::string& dtype) {
        Frame frame;
        {
            py::gil_scoped_release unlocked;
            frame = renderer_->render(camera.value_or(scene_->camera));
        }
        last_ = frame.stats;
        depth_ = std::move(frame.depth_complexity);
        return image_array(frame.image, dtype);
    }

    // A new transfer function for volume `index`: control points [[s, r, g, b, a], ...]
    // or a preset's name. The uploads are kept where the renderer can (a volume drawn
    // whole); otherwise they are made again.
    void set_transfer_function(std::size_t index, const py::object& tf, double opacity_unit) {
        if (index >= scene_->volumes.size())
            throw InputError("set_transfer_function", "volume " + std::to_string(index) +
                                                          ": the scene has " +
                                                          std::to_string(scene_->volumes.size()));
        TransferFunction made;
        try {
            if (py::isinstance<py::str>(tf)) {
                made = TransferFunction::preset(tf.cast<std::string>(), opacity_unit);
            } else {
                std::vector<ControlPoint> points;
                for (const auto& p : tf.cast<std::vector<std::array<double, 5>>>())
                    points.push_back({p[0], {p[1], p[2], p[3], p[4]}});
                made = TransferFunction(std::move(points), opacity_unit);
            }
        } catch (const std::invalid_argument& e) {
            throw InputError("set_transfer_function", e.what());
        }
        auto next = std::make_shared<Scene>(*scene_);
        next->volumes[index].tf = std::move(made);
        py::gil_scoped_release unlocked;
        try {
            renderer_->set_scene(*next, renderer_->resources());
            reused_ = true;
        } catch (const std::logic_error&) { // a budget plan depends on the TF: upload again
            renderer_->set_scene(*next);
            reused_ = false;
        }
        scene_ = std::move(next); // the renderer reads the new scene from now on
    }

    const std::string& name() const { return name_; }
    py::dict stats() const { return stats_dict(last_); }
    bool reused_uploads() const { return reused_; }
    const Scene& scene() const { return *scene_; }
    const std::vector<std::uint32_t>& depth_complexity() const { return depth_; }

private:
    std::shared_ptr<Scene> scene_;
    std::string name_;
    std::unique_ptr<Renderer> renderer_;
    RenderStats last_;
    std::vector<std::uint32_t> depth_;
    bool reused_ = true;
};

} // namespace

void bind_render(py::module_& m) {
    py::class_<PyRenderer>(m, "Renderer",
                           "A renderer that keeps a scene's uploads between frames: re-render "
                           "with another camera or transfer function without uploading again.")
        .def(py::init<const PyScene&, const std::string&,
                      const std::optional<std::pair<int, int>>&>(),
             py::arg("scene"), py::arg("renderer") = "", py::arg("size") = py::none())
        .def("render", &PyRenderer::render, py::arg("camera") = py::none(),
             py::arg("dtype") = "float32",
             "The frame through `camera` (default: the scene's) as an H x W x 4 array.")
        .def("set_transfer_function", &PyRenderer::set_transfer_function, py::arg("volume"),
             py::arg("transfer_function"), py::arg("opacity_unit") = 1.0)
        .def_property_readonly("name", &PyRenderer::name)
        .def_property_readonly("stats", &PyRenderer::stats, "The last frame's statistics.")
        .def_property_readonly("reused_uploads", &PyRenderer::reused_uploads,
                               "Whether the last set_transfer_function kept the uploads.");

    m.def(
        "render",
        [](const PyScene& scene, const std::string& renderer,
           const std::optional<std::pair<int, int>>& size, const std::optional<Camera>& camera,
           const std::string& dtype, bool return_stats) -> py::object {
            PyRenderer r(scene, renderer, size);
            py::array image = r.render(camera, dtype);
            if (return_stats)
                return py::make_tuple(image, r.stats());
            return image;
        },
        py::arg("scene"), py::arg("renderer") = "", py::arg("size") = py::none(),
        py::arg("camera") = py::none(), py::arg("dtype") = "float32",
        py::arg("return_stats") = false,
        "One frame of `scene` as an H x W x 4 array (float32, or uint8 as the PNG writer "
        "rounds), with the statistics dict when return_stats; renderer '' takes the scene's, "
        "else the fastest that draws it.");

    m.def(
        "bsp",
        [](const PyScene& scene, const std::string& scheme) {
            const FusionSummary s = summarize_fusion(*scene.scene, scheme_of(scheme));
            py::dict d;
            d["scheme"] = bsp_scheme_name(s.scheme);
            d["nodes"] = s.nodes;
            d["leaves"] = s.leaves;
            d["fragments"] = s.fragments;
            d["polygons"] = s.polygons;
            d["build_ms"] = s.build_ms;
            py::list sets;
            for (const FusionSet& set : s.sets) {
                py::dict e;
                e["volumes"] = set.volumes;
                e["meshes"] = set.meshes;
                e["cells"] = set.cells;
                sets.append(e);
            }
            d["sets"] = sets;
            py::list queue;
            for (const FusionCell& c : s.queue)
                queue.append(py::make_tuple(c.set, c.volume_world, c.faces));
            d["queue"] = queue; // (set, volume in world units cubed, faces), front to back
            d["absent_volumes"] = s.absent_volumes;
            return d;
        },
        py::arg("scene"), py::arg("scheme") = "fast",
        "The BSP fusion of the scene's volumes and convex meshes, as `volfuse bsp` prints it.");

    m.def(
        "dch",
        [](const PyScene& scene, const std::optional<std::pair<int, int>>& size) {
            PyRenderer r(scene, "abuffer", size);
            r.render(std::nullopt, "float32");
            const Scene& s = r.scene();
            py::array_t<std::uint32_t> depth({py::ssize_t(s.height), py::ssize_t(s.width)});
            std::copy(r.depth_complexity().begin(), r.depth_complexity().end(),
                      depth.mutable_data());
            std::vector<std::uint64_t> histogram;
            for (std::uint32_t k : r.depth_complexity()) {
                if (k >= histogram.size())
                    histogram.resize(k + 1, 0);
                ++histogram[k];
            }
            return py::make_tuple(depth, histogram);
        },
        py::arg("scene"), py::arg("size") = py::none(),
        "The A-buffer's fragments per pixel (H x W, row 0 at the top) and their histogram "
        "(pixels per depth complexity).");
}

} // namespace volfuse::python
