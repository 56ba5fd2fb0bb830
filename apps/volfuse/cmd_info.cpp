// volfuse info: what a volume file holds and where it sits in world space (DESIGN.md §1).
#include <cstdio>
#include <iostream>
#include <memory>

#include <volfuse/io.hpp>
#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

#include "commands.hpp"

namespace volfuse::cli {

namespace {

struct InfoOptions {
    std::string file;
};

void print_vec3(const glm::dvec3& v) {
    std::printf("[%g, %g, %g]", v.x, v.y, v.z);
}

int run_info(const InfoOptions& o) {
    const Volume v = load_volume(o.file, terminal_progress("loading"));
    const glm::dvec3 spacing = v.spacing();
    const Box3 box = world_bounds(v.world_from_index, v.dims);
    std::printf("file:         %s\n", o.file.c_str());
    std::printf("dimensions:   %d x %d x %d (%zu voxels)\n", v.dims.x, v.dims.y, v.dims.z,
                v.voxel_count());
    std::printf("voxel type:   %s\n", voxel_type_name(v.source_type));
    std::printf("spacing:      %g x %g x %g\n", spacing.x, spacing.y, spacing.z);
    std::printf("value range:  %g .. %g\n", double(v.min_value), double(v.max_value));
    std::printf("world box:    ");
    print_vec3(box.lo);
    std::printf(" .. ");
    print_vec3(box.hi);
    std::printf("\nworld_from_index:\n");
    for (int row = 0; row < 4; ++row)
        std::printf("  %12.6g %12.6g %12.6g %12.6g\n", v.world_from_index[0][row],
                    v.world_from_index[1][row], v.world_from_index[2][row],
                    v.world_from_index[3][row]);
    std::fflush(stdout);
    return 0;
}

} // namespace

Command add_info_command(CLI::App& app) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand("info", "Print the dimensions, type, spacing, value range "
                                               "and world placement of a volume file");
    sub->add_option("file", o->file, "Volume file (or DICOM directory)")
        ->required()
        ->type_name("FILE");
    sub->footer(example("volfuse info data/mricron/ch2.nii.gz"));
    return {sub, [o] { return run_info(*o); }};
}

} // namespace volfuse::cli
