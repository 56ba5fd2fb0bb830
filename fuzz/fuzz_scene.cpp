// Fuzz target: scene files (JSON, docs/scene-format.md): the strict JSON parser, the validation
// into a SceneDesc and, for the descriptions small enough, building the Scene.
//
// The input is the scene's text, parsed in memory as parse_scene() does; files it names are
// looked for in the empty scratch folder (so they are missing, which the builder must refuse).
// build_scene() runs only when the procedural volumes hold at most kMaxBuildVoxels voxels in all:
// the format allows 2048^3 (scene_desc.hpp, kMaxProceduralSize), which is a size the user asked
// for, not a bug, and would only measure the machine's memory.
#include <cstdint>

#include <volfuse/error.hpp>

#include "fuzz_input.hpp"
#include "json_reader.hpp"
#include "scene_desc.hpp"

namespace {

constexpr std::uint64_t kMaxBuildVoxels = std::uint64_t(1) << 18;

bool small_enough_to_build(const volfuse::scene::SceneDesc& desc) {
    std::uint64_t voxels = 0;
    for (const volfuse::scene::VolumeDesc& v : desc.volumes)
        if (v.procedural)
            voxels += std::uint64_t(v.procedural->size.x) * std::uint64_t(v.procedural->size.y) *
                      std::uint64_t(v.procedural->size.z);
    return voxels <= kMaxBuildVoxels;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::string source = "fuzz.json";
    volfuse::fuzz::expect_input_error([&] {
        const nlohmann::json document = volfuse::scene::parse_json_text(text, source);
        const volfuse::scene::SceneDesc desc = volfuse::scene::parse_scene_desc(document, source);
        if (small_enough_to_build(desc))
            volfuse::scene::build_scene(desc, volfuse::fuzz::scratch_dir(), {}, {});
    });
    return 0;
}
