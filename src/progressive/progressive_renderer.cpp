// A renderer per rung over shared uploads (include/volfuse/progressive.hpp).
#include <algorithm>
#include <chrono>
#include <limits>
#include <map>

#include <volfuse/error.hpp>
#include <volfuse/progressive.hpp>

namespace volfuse {
namespace {

constexpr int kMeasureFrames = 2;

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// Each scene volume at `level` of its pyramid: level - 1 box-averaged once more.
std::vector<std::shared_ptr<const Volume>>
coarser(const std::vector<std::shared_ptr<const Volume>>& finer) {
    std::vector<std::shared_ptr<const Volume>> out;
    for (const auto& v : finer)
        out.push_back(std::make_shared<const Volume>(downsample(*v, 2)));
    return out;
}

} // namespace

ProgressiveRenderer::ProgressiveRenderer(const Scene& scene, std::string renderer, double budget_ms,
                                         std::vector<Rung> ladder, const Progress& progress,
                                         LevelResources given)
    : scene_(scene), renderer_(renderer.empty() ? default_renderer(scene) : std::move(renderer)),
      budget_ms_(budget_ms), ladder_(ladder.empty() ? default_ladder(scene) : std::move(ladder)),
      costs_(ladder_, scene.width, scene.height) {
    const auto start = std::chrono::steady_clock::now();
    if (ladder_.empty())
        throw InputError(scene.source, "progressive: the ladder has no rungs");
    // Per level, the volumes (level 0: the scene's; the others `given`'s when they are
    // copies of these) and the uploads its rungs share.
    std::vector<std::shared_ptr<const Volume>> own;
    for (const SceneVolume& sv : scene.volumes)
        own.push_back(sv.volume);
    auto& volumes = levels_.volumes;
    if (given.volumes.count(0) && given.volumes[0] == own)
        volumes = std::move(given.volumes);
    volumes[0] = own;
    auto& shared = levels_.uploads;
    for (std::size_t r = 0; r < ladder_.size(); ++r) {
        const Rung& rung = ladder_[r];
        for (int l = 1; l <= rung.level; ++l)
            if (!volumes.count(l))
                volumes[l] = coarser(volumes[l - 1]);
        scenes_.push_back(std::make_unique<Scene>(rung_scene(scene, rung, volumes[rung.level])));
        const Scene& s = *scenes_.back();
        if (!shared.count(rung.level) && given.uploads.count(rung.level) &&
            resources_mismatch(*given.uploads[rung.level], s).empty())
            shared[rung.level] = given.uploads[rung.level];
        renderers_.push_back(make_renderer(renderer_));
        renderers_.back()->set_scene(s, shared[rung.level]);
        shared[rung.level] = renderers_.back()->resources();
        if (progress)
            progress(double(r + 1) / double(2 * ladder_.size()));
    }
    // The cost model: rungs from the coarsest, each drawn once to compile its programs and
    // then kMeasureFrames times (the fastest counts: a shared machine only adds), until one
    // passes the budget; the rest are predicted from them.
    for (std::size_t r = 0; r < ladder_.size(); ++r) {
        renderers_[r]->render(scene.camera);
        double fastest = std::numeric_limits<double>::infinity();
        for (int i = 0; i < kMeasureFrames; ++i)
            fastest = std::min(fastest, timed_render(scene.camera, r, {})->stats.wall_ms);
        costs_.measured(r, fastest);
        if (progress)
            progress(0.5 + 0.5 * double(r + 1) / double(ladder_.size()));
        if (costs_.predicted(r) > budget_ms_)
            break;
    }
    if (progress)
        progress(1.0);
    setup_ms_ = ms_since(start);
}

ProgressiveRenderer::~ProgressiveRenderer() = default;

Frame ProgressiveRenderer::render(const Camera& camera, std::size_t rung) {
    return *render(camera, rung, {});
}

std::optional<Frame> ProgressiveRenderer::render(const Camera& camera, std::size_t rung,
                                                 const Interrupt& interrupted) {
    std::optional<Frame> frame = timed_render(camera, rung, interrupted);
    if (frame) // an abandoned rung's time says nothing of the whole rung's
        costs_.measured(rung, frame->stats.wall_ms);
    return frame;
}

std::optional<Frame> ProgressiveRenderer::timed_render(const Camera& camera, std::size_t rung,
                                                       const Interrupt& interrupted) {
    const auto start = std::chrono::steady_clock::now();
    std::optional<Frame> frame = renderers_.at(rung)->render_interruptible(camera, interrupted);
    if (!frame)
        return frame;
    frame->image = resample_image(frame->image, scene_.width, scene_.height);
    frame->stats.wall_ms = ms_since(start);
    return frame;
}

} // namespace volfuse
