// The TrackVis reader (see trk.hpp): the header, then one streamline after another, each count
// checked against the bytes left before anything is allocated for it.
#include "io/lines/trk.hpp"

#include <volfuse/error.hpp>

#include "io/lines/trk_header.hpp"
#include "io/mesh/mesh_common.hpp"
#include "io/raw_data.hpp"

namespace volfuse::io {

LineSet read_trk(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const TrkHeader header = read_trk_header(bytes, file);
    const glm::dmat4 to_world = trackvis_to_rasmm(header, file);

    ByteReader reader(bytes, file, header.order);
    reader.seek(kTrkHeaderBytes);
    const std::size_t point_bytes = 4 * (3 + std::size_t(header.n_scalars));
    const std::size_t property_bytes = 4 * std::size_t(header.n_properties);
    // Each streamline takes at least its count and its properties.
    const std::size_t count =
        header.count == 0 ? 0
                          : checked_count(header.count, 4 + property_bytes, reader.remaining(),
                                          at_byte(file, 988) + " (n_count)", "streamlines");

    LineSet set;
    set.lines.reserve(count); // checked against the file's size
    ProgressTicker ticker(progress, reader.remaining() / 64);
    for (std::size_t s = 0; header.count == 0 ? reader.remaining() > 0 : s < count; ++s) {
        const std::size_t start = reader.offset();
        const std::int32_t n = reader.i32();
        const std::string what = "points in streamline " + std::to_string(s);
        const std::size_t points =
            checked_count(n, point_bytes, reader.remaining(), at_byte(file, start), what);
        if (points * point_bytes + property_bytes > reader.remaining())
            throw InputError(at_byte(file, start),
                             std::to_string(points) + " " + what + " and " +
                                 std::to_string(header.n_properties) + " properties need " +
                                 std::to_string(points * point_bytes + property_bytes) +
                                 " bytes, but only " + std::to_string(reader.remaining()) +
                                 " are left in the file");
        std::vector<glm::dvec3> line;
        line.reserve(points);
        for (std::size_t i = 0; i < points; ++i) {
            const std::size_t point_start = reader.offset();
            glm::dvec3 p;
            p.x = reader.f32();
            p.y = reader.f32();
            p.z = reader.f32();
            reader.skip(point_bytes - 12);
            if (!all_finite(p))
                throw_bad_vector("streamline point", p, "finite numbers",
                                 at_byte(file, point_start));
            line.push_back(glm::dvec3(to_world * glm::dvec4(p, 1.0)));
        }
        reader.skip(property_bytes);
        if (!line.empty())
            set.lines.push_back(std::move(line));
        ticker.tick();
    }
    if (reader.remaining() != 0)
        throw InputError(at_byte(file, reader.offset()),
                         "expected the end of the file after the " + std::to_string(count) +
                             " streamlines of n_count, found " +
                             std::to_string(reader.remaining()) + " more bytes");
    ticker.finish();
    return set;
}

} // namespace volfuse::io
