// Micro benchmarks of per-scene CPU work: baking transfer functions, brick occupancy and
// its boundary mesh (run once per set_scene), and the reference's trilinear reconstruction.
#include <benchmark/benchmark.h>
#include <cmath>

#include "render/common/occupancy.hpp"

namespace {

using namespace volfuse;

std::shared_ptr<Volume> sphere_volume(int n) {
    auto v = std::make_shared<Volume>();
    v->dims = {n, n, n};
    std::vector<float> values(v->voxel_count());
    std::size_t i = 0;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / double(n) - 0.5;
                values[i++] = float(std::max(0.0, 1.0 - 2.5 * glm::length(p)));
            }
    v->values = std::move(values);
    v->compute_range();
    return v;
}

void BM_BakeTransferFunction(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(TransferFunction::preset("mri-brain"));
}
BENCHMARK(BM_BakeTransferFunction);

void BM_Occupancy(benchmark::State& state) {
    SceneVolume sv;
    sv.volume = sphere_volume(int(state.range(0)));
    sv.tf = TransferFunction::preset("ct-bone");
    for (auto _ : state) {
        std::vector<glm::vec3> tris;
        render::append_occupancy_boundary(sv, render::compute_occupancy(sv), tris);
        benchmark::DoNotOptimize(tris.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(sv.volume->voxel_count()));
}
BENCHMARK(BM_Occupancy)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_Trilinear(benchmark::State& state) {
    auto v = sphere_volume(64);
    double x = 0.0;
    for (auto _ : state) {
        x += 0.37;
        benchmark::DoNotOptimize(sample_trilinear(*v, {std::fmod(x, 63.0), 20.5, 31.25}));
    }
}
BENCHMARK(BM_Trilinear);

} // namespace

BENCHMARK_MAIN();
