// The Python-side handles of the library's shared data.
#pragma once

#include <memory>

#include <volfuse/lines.hpp>
#include <volfuse/mesh.hpp>
#include <volfuse/scene.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::python {

struct PyVolume {
    std::shared_ptr<const Volume> volume;
};

struct PyMesh {
    std::shared_ptr<const TriangleMesh> mesh;
};

struct PyLines {
    std::shared_ptr<const LineSet> lines;
};

// A loaded scene; renderers keep it alive (they read it while they draw).
struct PyScene {
    std::shared_ptr<Scene> scene;
};

} // namespace volfuse::python
