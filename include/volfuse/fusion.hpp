// The BSP fusion of a scene as users see it (thesis 002 §4.5-4.6, Figures 4.6-4.7): the
// tree's statistics, the render queue of complete cells front to back with the objects
// present in each, and an image of those cells, translucent and outlined, coloured by the
// set of objects they hold. The tree is the one the cell renderers build (every volume's
// box cut by its clip planes, every mesh as the convex solid it bounds); all geometry is
// world space.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/image.hpp>
#include <volfuse/scene.hpp>

namespace volfuse {

// "fast" or "minimum-complexity", as the scene file spells them.
const char* bsp_scheme_name(BspScheme scheme);

// A set of objects found together in at least one cell, and its colour in the cell image.
struct FusionSet {
    std::vector<int> volume_indices;  // into Scene::volumes, increasing
    std::vector<int> mesh_indices;    // into Scene::meshes, increasing
    std::vector<std::string> volumes; // the names of those volumes, same order
    std::vector<std::string> meshes;  // the names of those meshes, same order
    glm::vec3 color{0.0f};            // linear rgb in [0, 1]
    int cells = 0;                    // how many cells hold exactly this set
};

// One complete cell (BSP leaf) of the render queue.
struct FusionCell {
    int set = 0;               // index into FusionSummary::sets
    double volume_world = 0.0; // world units cubed
    int faces = 0;             // polygons of its hull
};

struct FusionSummary {
    BspScheme scheme = BspScheme::Fast;
    int nodes = 0;      // internal nodes + leaves
    int leaves = 0;     // complete cells holding at least one object
    long fragments = 0; // fragments summed over all nodes, root included
    long polygons = 0;  // faces of those fragments
    double build_ms = 0.0;
    // Distinct object sets ordered by their number of objects, then by their volume and
    // mesh indices. The colours follow this order (a fixed categorical palette, then
    // golden-ratio hue steps), so a set keeps its colour for every camera and both schemes
    // of one scene.
    std::vector<FusionSet> sets;
    std::vector<FusionCell> queue;   // front to back for the camera given
    std::vector<int> absent_volumes; // volumes in no cell (clipped away), increasing
};

// Builds the tree and reads the queue off it for `camera` (perspective: from its eye;
// orthographic: along its view direction). Throws InputError naming the scene and the
// mesh when a mesh is not a closed convex solid.
FusionSummary summarize_fusion(const Scene& scene, const Camera& camera, BspScheme scheme);
// The same for the scene's own camera.
FusionSummary summarize_fusion(const Scene& scene, BspScheme scheme);

struct CellImageOptions {
    int width = 512; // pixels, >= 1
    int height = 512;
    float fill_opacity = 0.4f;   // opacity a cell adds where a ray crosses it, in [0, 1]
    float edge_opacity = 0.9f;   // opacity of the hull edges, in [0, 1]
    double edge_width_px = 1.5;  // full width of an edge line in pixels, > 0
    glm::vec3 edge_color{0.08f}; // linear rgb
    glm::vec4 background{1.0f};  // composited under at the end (white: diagram look)
    unsigned threads = 0;        // 0: one per hardware thread
};

// CPU-rendered picture of the cells seen by `camera`: per pixel, the cells the ray crosses,
// front to back, each composited with its set's colour (FusionSummary::sets of the same
// scene and scheme) at fill_opacity, its brightness 0.6 + 0.4 |cos| of the angle between
// the ray and the face it enters by, with the hull edges within half a line width of the
// ray drawn before (entry face) and after (exit face) it, so front and back edges show
// like a wireframe. Premultiplied front-to-back compositing as DESIGN.md §1; the scene's
// own background is not used. Throws std::invalid_argument for a size below 1x1 or a
// non-positive edge width, InputError as summarize_fusion().
Image render_cell_image(const Scene& scene, const Camera& camera, BspScheme scheme,
                        const CellImageOptions& options = {});

} // namespace volfuse
