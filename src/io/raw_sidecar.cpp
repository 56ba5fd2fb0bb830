// Raw + JSON sidecar reader (format in raw_sidecar.hpp).
#include "io/raw_sidecar.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include <volfuse/error.hpp>

#include "io/orientation.hpp"
#include "io/readers.hpp"
#include "io/voxel_payload.hpp"

namespace volfuse::io {

namespace {

using nlohmann::json;

// `value` as a message shows what was found: a number, boolean or null as written, a string
// quoted and cut after 40 bytes (a character cut in two shows as U+FFFD), an array or object
// by its size only. Never the whole
// value: nlohmann's dump() recurses once per level, and a sidecar nested 300000 levels deep
// overflowed the stack in it (the parser and the destructor do not recurse).
std::string shown(const json& value) {
    if (value.is_array())
        return "an array of length " + std::to_string(value.size());
    if (value.is_object())
        return "an object with " + std::to_string(value.size()) + " keys";
    if (value.is_string()) {
        const std::string& text = value.get_ref<const std::string&>();
        return json(text.substr(0, 40)).dump(-1, ' ', false, json::error_handler_t::replace) +
               (text.size() > 40 ? "..." : "");
    }
    return value.dump();
}

VoxelType parse_type(const json& value, const std::string& where) {
    static const std::pair<const char*, VoxelType> names[] = {
        {"uint8", VoxelType::U8},    {"int8", VoxelType::I8},     {"uint16", VoxelType::U16},
        {"int16", VoxelType::I16},   {"uint32", VoxelType::U32},  {"int32", VoxelType::I32},
        {"float32", VoxelType::F32}, {"float64", VoxelType::F64},
    };
    if (value.is_string())
        for (auto& [name, type] : names)
            if (value.get<std::string>() == name)
                return type;
    throw InputError(where, "type: expected one of uint8, int8, uint16, int16, uint32, int32, "
                            "float32, float64, got " +
                                shown(value));
}

std::vector<double> numbers(const json& value, std::size_t count, const std::string& where,
                            const std::string& key) {
    if (!value.is_array() || value.size() != count)
        throw InputError(where, key + ": expected an array of " + std::to_string(count) +
                                    " numbers, got " + shown(value));
    std::vector<double> out;
    for (std::size_t n = 0; n < count; ++n) {
        if (!value[n].is_number() || !std::isfinite(value[n].get<double>()))
            throw InputError(where, key + "[" + std::to_string(n) +
                                        "]: expected a finite number, got " + shown(value[n]));
        out.push_back(value[n].get<double>());
    }
    return out;
}

} // namespace

RawSidecar parse_raw_sidecar(std::string_view json_text, const std::string& where) {
    json doc;
    try {
        doc = json::parse(json_text);
    } catch (const json::parse_error& e) {
        throw InputError(where, std::string("invalid JSON: ") + e.what());
    } catch (const json::out_of_range& e) {
        // A number past the doubles' range (1e999): error 406, without a position.
        throw InputError(where, std::string("invalid JSON: ") + e.what() +
                                    " (expected numbers within +-1.8e308)");
    }
    if (!doc.is_object())
        throw InputError(where, "expected a JSON object");
    static const std::set<std::string> known = {"dims",    "type",   "endian",          "offset",
                                                "spacing", "origin", "world_from_index"};
    for (auto& [key, unused] : doc.items())
        if (!known.count(key))
            throw InputError(where, key + ": unknown key; expected dims, type, endian, offset, "
                                          "spacing, origin or world_from_index");

    RawSidecar s;
    if (!doc.contains("dims"))
        throw InputError(where, "dims: required");
    const json& dims = doc["dims"];
    if (!dims.is_array() || dims.size() < 2 || dims.size() > 3)
        throw InputError(where, "dims: expected [nx, ny, nz] or [nx, ny], got " + shown(dims));
    for (std::size_t a = 0; a < dims.size(); ++a) {
        if (!dims[a].is_number_integer() || dims[a].get<std::int64_t>() < 1)
            throw InputError(where, "dims[" + std::to_string(a) +
                                        "]: expected an integer >= 1, got " + shown(dims[a]));
        s.dims[int(a)] = dims[a].get<std::int64_t>();
    }
    const std::size_t axes = dims.size();

    if (!doc.contains("type"))
        throw InputError(where, "type: required");
    s.type = parse_type(doc["type"], where);

    if (doc.contains("endian")) {
        const json& e = doc["endian"];
        if (e == "little")
            s.endian = Endian::Little;
        else if (e == "big")
            s.endian = Endian::Big;
        else
            throw InputError(where, "endian: expected \"little\" or \"big\", got " + shown(e));
    }
    if (doc.contains("offset")) {
        const json& o = doc["offset"];
        if (!o.is_number_integer() || o.get<std::int64_t>() < 0)
            throw InputError(where, "offset: expected a byte count >= 0, got " + shown(o));
        s.offset = o.get<std::uint64_t>();
    }

    if (doc.contains("world_from_index")) {
        if (doc.contains("spacing") || doc.contains("origin"))
            throw InputError(where, "world_from_index: give it or spacing/origin, not both");
        auto m = numbers(doc["world_from_index"], 16, where, "world_from_index");
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                s.world_from_index[c][r] = m[std::size_t(c * 4 + r)];
    } else {
        glm::dvec3 spacing(1.0), origin(0.0);
        if (doc.contains("spacing")) {
            auto v = numbers(doc["spacing"], axes, where, "spacing");
            for (std::size_t a = 0; a < axes; ++a) {
                if (v[a] <= 0.0)
                    throw InputError(where, "spacing[" + std::to_string(a) +
                                                "]: expected a positive number");
                spacing[int(a)] = v[a];
            }
        }
        if (doc.contains("origin")) {
            auto v = numbers(doc["origin"], axes, where, "origin");
            for (std::size_t a = 0; a < axes; ++a)
                origin[int(a)] = v[a];
        }
        s.world_from_index =
            affine_from_axes({spacing.x, 0, 0}, {0, spacing.y, 0}, {0, 0, spacing.z}, origin);
    }
    check_world_from_index(s.world_from_index, where, "world_from_index");
    return s;
}

std::filesystem::path find_raw_sidecar(const std::filesystem::path& raw) {
    std::filesystem::path beside = raw;
    beside += ".json";
    if (std::filesystem::exists(beside))
        return beside;
    std::filesystem::path replaced = raw;
    replaced.replace_extension(".json");
    if (std::filesystem::exists(replaced))
        return replaced;
    throw InputError(raw.string(), "no JSON sidecar describing it: expected " + beside.string() +
                                       " or " + replaced.string());
}

Volume read_raw_sidecar(const std::filesystem::path& path, const Progress& progress) {
    const auto sidecar_path = find_raw_sidecar(path);
    const auto text = read_file(sidecar_path);
    const RawSidecar s =
        parse_raw_sidecar(std::string_view(reinterpret_cast<const char*>(text.data()), text.size()),
                          sidecar_path.string());

    Payload payload;
    payload.file = path;
    payload.offset = s.offset;
    return read_payload_volume(payload, s.dims, s.type, s.endian, s.world_from_index, path,
                               sidecar_path.string(), progress);
}

} // namespace volfuse::io
