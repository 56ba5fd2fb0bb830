// Progressive refinement (seed 001, §4 and §5.4.3): an image at once and better ones while
// the view rests.
//
// A ladder of rungs trades quality for time along the paper's three axes: the volume's
// resolution (§4.1, levels of its 2x2x2 box-average pyramid, built once before rendering),
// the distance between samples or cut planes (§4.2.1: periodic, or denser near the eye)
// and the sampling within
// the image plane (§4.3, an image rendered smaller and magnified). Every rung is at least
// as fine as the one before on every axis, and the last is the scene as it is. A cost
// model, measured when the ladder is made and corrected by every frame, picks the finest
// rung that fits a frame budget after a view change; the scheduler then climbs one rung
// per frame while the view rests. Until the first new rung is ready, the last image is
// reprojected to the new camera (§5.4.3: the old picture rotated and scaled).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/image.hpp>
#include <volfuse/progress.hpp>
#include <volfuse/renderer.hpp>
#include <volfuse/scene.hpp>

namespace volfuse {

// How a rung spaces its samples (or slices) along the view direction (§4.2.1, Figure 5).
enum class Spacing {
    Uniform, // one distance, render.step times the rung's step scale
    // That distance in the front eighth of the volume's box, growing by one more in each
    // eighth behind it (render.oracle "depth"): the part nearest the eye, which shows most,
    // sampled finest, about 0.35 of the samples. Where the renderer or a scene of several
    // volumes ignores the oracle, uniform; the adaptive renderer's rungs follow the depth
    // oracle instead of the data one.
    Near,
};

// Spacing's names, "uniform" and "near", as the CLI's and the viewer's --spacing and their
// outputs spell them.
const std::map<std::string, Spacing>& spacing_names();
const char* spacing_name(Spacing spacing);

struct Rung {
    int level = 0;         // volumes drawn from pyramid level `level`, 2^level times coarser
    double step_scale = 1; // render.step times this between samples (or slices)
    int image_divisor = 1; // rendered at width / d x height / d (rounded up), magnified
    Spacing spacing = Spacing::Uniform;
    bool operator==(const Rung&) const = default;
};

// "L1 s2 /2" for messages and tables ("L1 s2 near /2" for near spacing).
std::string rung_label(const Rung& rung);

// The default ladder for `scene`: (level, step scale, image divisor) = (2, 4, 4), (1, 2, 4),
// (1, 2, 2), (0, 1, 2), (0, 1, 1), with levels capped where a volume axis would fall below
// 16 voxels and divisors where the image would fall below 16 pixels (rungs that become
// equal are merged), every rung but the last spaced by `spacing`. Without volumes only the
// image divisor is left.
std::vector<Rung> default_ladder(const Scene& scene, Spacing spacing = Spacing::Uniform);

// The scene a rung draws: `scene` with step and image size scaled and, for level > 0, its
// volumes replaced by `coarse` (their level-`level` copies, one per scene volume). Below
// the last rung its oracle is none (the data oracle's set-up would cost more than the
// rung), or depth for near spacing.
Scene rung_scene(const Scene& scene, const Rung& rung,
                 const std::vector<std::shared_ptr<const Volume>>& coarse);

// `image` magnified (or minified) bilinearly to width x height, pixel centres mapped
// through the image's extent.
Image resample_image(const Image& image, int width, int height);

// §5.4.3: `last`, rendered through `from`, seen through `to` at the same size: each pixel of
// `to` looks up where its ray meets the plane through from.target facing `from`, in `last`
// (bilinear); pixels whose ray misses the plane or lands outside `last` get `background`.
Image reproject(const Image& last, const Camera& from, const Camera& to,
                const glm::vec4& background);

// Predicted milliseconds per rung: measured rungs by their last frames (an exponential
// average), the others on a line a + b work fitted to the measured ones, work being pixels
// over step scale (samples per ray go as 1 / step; the volume's level changes little).
class CostModel {
public:
    explicit CostModel(std::vector<Rung> ladder, int width, int height);
    void measured(std::size_t rung, double ms);
    double predicted(std::size_t rung) const;
    // The finest rung predicted to take at most budget_ms; rung 0 when none is.
    std::size_t first_within(double budget_ms) const;
    bool has_measured(std::size_t rung) const { return ms_[rung] > 0.0; }

private:
    double work(std::size_t rung) const;
    std::vector<Rung> ladder_;
    int width_, height_;
    std::vector<double> ms_; // per rung, 0 until measured
};

// Which rung to draw next: after a view change the first that fits the budget, then one
// finer per frame while the view rests, nothing once the last is drawn.
class RefinementScheduler {
public:
    RefinementScheduler(std::size_t rungs, double budget_ms);
    // The view (camera, scene edits) changed: the next rung is the first within budget.
    void view_changed(const CostModel& costs);
    // The rung to draw now, or nullopt when the image is final for this view.
    std::optional<std::size_t> next() const { return next_; }
    // The rung drawn: the next one is finer, if any.
    void drawn(std::size_t rung);
    double budget_ms() const { return budget_ms_; }

private:
    std::size_t rungs_;
    double budget_ms_;
    std::optional<std::size_t> next_;
};

// The level copies of a scene's volumes and the uploads each level's rungs draw from. A
// ProgressiveRenderer over the same volumes (a renderer switch, a transfer-function edit)
// takes them instead of downsampling and uploading again.
struct LevelResources {
    std::map<int, std::vector<std::shared_ptr<const Volume>>> volumes; // level 0: the scene's
    std::map<int, std::shared_ptr<SceneResources>> uploads;
};

// One renderer per rung over the rung's scene, all of a level sharing one upload of that
// level's volumes (SceneResources); frames are magnified to the scene's size.
class ProgressiveRenderer {
public:
    // Makes the level copies and the renderers (named `renderer`, "" for the scene's
    // default) and measures the cost model: each rung from the coarsest is drawn from
    // scene.camera once to compile its programs, then timed, until one takes more than
    // `budget_ms`. The level copies come from `given` (another's levels()) where its level
    // 0 is the scene's volumes, and each level's rungs draw from its uploads where they can
    // serve the rung's scene (resources_mismatch), else from their own. Throws what
    // make_renderer and set_scene throw.
    ProgressiveRenderer(const Scene& scene, std::string renderer, double budget_ms = 30.0,
                        std::vector<Rung> ladder = {}, const Progress& progress = {},
                        LevelResources given = {});
    ~ProgressiveRenderer();

    const std::vector<Rung>& ladder() const { return ladder_; }
    const CostModel& costs() const { return costs_; }
    const std::string& renderer_name() const { return renderer_; }
    double budget_ms() const { return budget_ms_; }
    double setup_ms() const { return setup_ms_; } // level copies, uploads, measuring
    // The full-resolution rungs' uploads, for other renderers of the scene to share.
    std::shared_ptr<SceneResources> resources() const { return renderers_.back()->resources(); }
    // Every level's copies and uploads, for the next ProgressiveRenderer of these volumes.
    const LevelResources& levels() const { return levels_; }
    // Draws `rung` through `camera`, the image at the scene's size; its stats are the
    // rung's renderer's (wall_ms includes the magnification). Corrects the cost model.
    Frame render(const Camera& camera, std::size_t rung);
    // The same, abandoned (nullopt, the cost model left as it was) when `interrupted` says so
    // between the parts of the rung's frame (Renderer::render_interruptible): new input
    // arriving mid-rung.
    std::optional<Frame> render(const Camera& camera, std::size_t rung,
                                const Interrupt& interrupted);

private:
    // Not counted in the model.
    std::optional<Frame> timed_render(const Camera& camera, std::size_t rung,
                                      const Interrupt& interrupted);

    const Scene& scene_;
    std::string renderer_;
    double budget_ms_;
    std::vector<Rung> ladder_;
    std::vector<std::unique_ptr<Scene>> scenes_; // per rung; stable for its renderer
    std::vector<std::unique_ptr<Renderer>> renderers_;
    CostModel costs_;
    LevelResources levels_;
    double setup_ms_ = 0.0;
};

} // namespace volfuse
