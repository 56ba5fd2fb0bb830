// The MRtrix .tck reader (see tck.hpp): the key-value header, then the triplets.
#include "io/lines/tck.hpp"

#include <cmath>
#include <map>
#include <string_view>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

struct TckHeader {
    std::map<std::string, std::string> fields; // key -> value (repeated keys joined by '\n')
    std::map<std::string, int> lines;          // key -> the line it first appears on
    std::size_t end = 0;                       // byte offset just past the END line
};

TckHeader read_header(std::string_view text, const std::string& file) {
    LineCursor cursor(text);
    TextLine line;
    if (!cursor.next(line) || trim(line.text) != "mrtrix tracks")
        throw InputError(at_line(file, 1), "expected 'mrtrix tracks' (an MRtrix track file)");
    TckHeader header;
    std::string key;
    while (cursor.next(line)) {
        const std::string_view content = trim(line.text);
        if (content.empty())
            continue;
        if (content == "END") {
            header.end = line.end;
            return header;
        }
        const std::size_t colon = content.find(':');
        if (colon != std::string_view::npos) {
            key = std::string(trim(content.substr(0, colon)));
            const std::string value(trim(content.substr(colon + 1)));
            auto [it, inserted] = header.fields.try_emplace(key, value);
            if (inserted)
                header.lines[key] = line.number;
            else
                it->second += "\n" + value;
        } else if (key.empty()) {
            throw InputError(at_line(file, line.number), "expected 'key: value', found '" +
                                                             std::string(content.substr(0, 40)) +
                                                             "'");
        } else {
            header.fields[key] += "\n" + std::string(content);
        }
    }
    throw InputError(file, "the header has no END line (expected 'END' after the key: value "
                           "lines)");
}

struct DataLayout {
    std::size_t value_bytes = 4; // 4 or 8
    Endian order = Endian::Little;
    std::size_t offset = 0; // of the first triplet
};

DataLayout data_layout(const TckHeader& header, std::size_t file_size, const std::string& file) {
    DataLayout layout;
    const auto datatype = header.fields.find("datatype");
    if (datatype == header.fields.end())
        throw InputError(file, "no 'datatype' in the header: expected Float32LE, Float32BE, "
                               "Float64LE or Float64BE");
    const std::string where_type = at_line(file, header.lines.at("datatype"));
    const std::string& type = datatype->second;
    if (type == "Float32LE" || type == "Float32BE" || type == "Float64LE" || type == "Float64BE") {
        layout.value_bytes = type[5] == '6' ? 8 : 4;
        layout.order = type.substr(7) == "BE" ? Endian::Big : Endian::Little;
    } else {
        throw InputError(where_type, "datatype '" + type +
                                         "': expected Float32LE, Float32BE, Float64LE or "
                                         "Float64BE");
    }
    const auto data_file = header.fields.find("file");
    if (data_file == header.fields.end()) {
        layout.offset = header.end; // what nibabel assumes
        return layout;
    }
    const std::string where_file = at_line(file, header.lines.at("file"));
    const std::vector<std::string_view> words = split_words(data_file->second);
    if (words.size() != 2 || words[0] != ".")
        throw InputError(where_file, "file '" + data_file->second +
                                         "': expected '. OFFSET' (data in this file; separate "
                                         "data files are not supported)");
    const std::int64_t offset = parse_int(words[1], where_file, "file offset");
    if (offset < std::int64_t(header.end) || std::uint64_t(offset) > file_size)
        throw InputError(where_file, "data offset " + std::to_string(offset) +
                                         ": expected one past the header (" +
                                         std::to_string(header.end) + ") and within the file (" +
                                         std::to_string(file_size) + " bytes)");
    layout.offset = std::size_t(offset);
    return layout;
}

} // namespace

LineSet read_tck(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const TckHeader header = read_header(text, file);
    const DataLayout layout = data_layout(header, bytes.size(), file);

    ByteReader reader(bytes, file, layout.order);
    reader.seek(layout.offset);
    const std::size_t triplet_bytes = 3 * layout.value_bytes;
    LineSet set;
    std::vector<glm::dvec3> line;
    ProgressTicker ticker(progress, reader.remaining() / triplet_bytes);
    while (true) {
        const std::size_t start = reader.offset();
        if (reader.remaining() < triplet_bytes)
            throw InputError(at_byte(file, start),
                             "the data end without the end marker: expected a triplet of "
                             "infinities after the last streamline");
        glm::dvec3 p;
        for (int c = 0; c < 3; ++c)
            p[c] = layout.value_bytes == 8 ? reader.f64() : double(reader.f32());
        ticker.tick();
        if (all_finite(p)) {
            line.push_back(p);
        } else if (std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z)) {
            if (!line.empty())
                set.lines.push_back(std::move(line));
            line = {};
        } else if (std::isinf(p.x) && std::isinf(p.y) && std::isinf(p.z)) {
            if (!line.empty())
                throw InputError(at_byte(file, start),
                                 "end marker inside a streamline of " +
                                     std::to_string(line.size()) +
                                     " points: expected a NaN triplet to end it first");
            if (reader.remaining() != 0)
                throw InputError(at_byte(file, reader.offset()),
                                 "expected the end of the file after the end marker, found " +
                                     std::to_string(reader.remaining()) + " more bytes");
            break;
        } else {
            throw_bad_vector("streamline point", p,
                             "finite numbers, three NaNs (end of a streamline) or three "
                             "infinities (end of the data)",
                             at_byte(file, start));
        }
    }
    ticker.finish();
    return set;
}

} // namespace volfuse::io
