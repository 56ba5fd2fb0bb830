// volfuse::load_lines() (include/volfuse/lines.hpp): picks the reader from the file's extension,
// compared without case, and checks that what the reader returns keeps the LineSet contract.
// The readers, one a file:
//
//   .trk  trk.cpp (header in trk_header.cpp)  TrackVis, both byte orders
//   .tck  tck.cpp                            MRtrix tracks, Float32/Float64, both byte orders
#include <cassert>
#include <system_error>

#include <volfuse/error.hpp>
#include <volfuse/lines.hpp>

#include "io/lines/tck.hpp"
#include "io/lines/trk.hpp"
#include "io/mesh/mesh_common.hpp"
#include "io/text_fields.hpp"

namespace volfuse {

namespace {

using Reader = LineSet (*)(const std::filesystem::path&, const Progress&);

Reader pick_reader(const std::filesystem::path& path) {
    const std::string extension = io::lowercase(path.extension().string());
    if (extension == ".trk")
        return io::read_trk;
    if (extension == ".tck")
        return io::read_tck;
    throw InputError(path.string(),
                     "unknown streamline format '" + extension + "': expected .trk or .tck");
}

[[maybe_unused]] bool keeps_contract(const LineSet& set) {
    for (const std::vector<glm::dvec3>& line : set.lines) {
        if (line.empty())
            return false;
        for (const glm::dvec3& p : line)
            if (!io::all_finite(p))
                return false;
    }
    return true;
}

} // namespace

LineSet load_lines(const std::filesystem::path& path, const Progress& progress) {
    const Reader reader = pick_reader(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string(), "no such file");
    LineSet set = reader(path, progress);
    assert(keeps_contract(set) && "load_lines(): the reader broke the LineSet contract");
    return set;
}

} // namespace volfuse
