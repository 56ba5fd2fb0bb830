// The PLY reader (see ply.hpp). The header is parsed and checked first (ply_header.cpp); then
// every element count is checked against the bytes after the header, at the least size one
// item can take, before anything is allocated; then the elements are read in file order by
// one set of element readers written against either storage (ply_values.hpp).
#include "io/mesh/ply.hpp"

#include <string_view>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/mesh/ply_header.hpp"
#include "io/mesh/ply_values.hpp"
#include "io/raw_data.hpp"

namespace volfuse::io {

namespace {

// What a vertex property is used for.
enum class Role { Skip, X, Y, Z, NX, NY, NZ, Red, Green, Blue };

struct VertexLayout {
    std::vector<Role> roles;     // one per property of the vertex element
    std::vector<double> divisor; // one per property: colours are divided by it
    bool has_normals = false;
    bool has_colors = false;
};

Role role_of(std::string_view name) {
    if (name == "x")
        return Role::X;
    if (name == "y")
        return Role::Y;
    if (name == "z")
        return Role::Z;
    if (name == "nx")
        return Role::NX;
    if (name == "ny")
        return Role::NY;
    if (name == "nz")
        return Role::NZ;
    if (name == "red" || name == "diffuse_red")
        return Role::Red;
    if (name == "green" || name == "diffuse_green")
        return Role::Green;
    if (name == "blue" || name == "diffuse_blue")
        return Role::Blue;
    return Role::Skip;
}

double color_divisor(PlyType type, const std::string& where, const std::string& name) {
    switch (type) {
    case PlyType::UInt8:
        return 255.0;
    case PlyType::UInt16:
        return 65535.0;
    case PlyType::Float32:
    case PlyType::Float64:
        return 1.0;
    default:
        throw InputError(where, "colour property " + name + " of type " + ply_type_name(type) +
                                    ": expected uchar, ushort, float or double");
    }
}

VertexLayout vertex_layout(const PlyElement& element, const std::string& file) {
    const std::string where = at_line(file, element.line);
    VertexLayout layout;
    int found[10] = {};
    for (const PlyProperty& p : element.properties) {
        Role role = role_of(p.name);
        if (role != Role::Skip && p.is_list)
            throw InputError(where, "vertex property " + p.name + " is a list: expected a scalar");
        if (role != Role::Skip && found[int(role)]++)
            throw InputError(where, "vertex property " + p.name + " appears twice");
        layout.roles.push_back(role);
        layout.divisor.push_back(role >= Role::Red ? color_divisor(p.type, where, p.name) : 1.0);
    }
    auto count = [&](Role a, Role b, Role c) {
        return found[int(a)] + found[int(b)] + found[int(c)];
    };
    if (count(Role::X, Role::Y, Role::Z) != 3)
        throw InputError(where, "element vertex: expected the properties x, y and z");
    const int normals = count(Role::NX, Role::NY, Role::NZ);
    const int colors = count(Role::Red, Role::Green, Role::Blue);
    if (normals != 0 && normals != 3)
        throw InputError(where, "element vertex: expected all of nx, ny, nz or none");
    if (colors != 0 && colors != 3)
        throw InputError(where, "element vertex: expected all of red, green, blue or none");
    layout.has_normals = normals == 3;
    layout.has_colors = colors == 3;
    return layout;
}

int face_index_property(const PlyElement& element, const std::string& file) {
    int index = find_property(element, "vertex_indices");
    if (index < 0)
        index = find_property(element, "vertex_index");
    const std::string where = at_line(file, element.line);
    if (index < 0)
        throw InputError(where, "element face: expected a list property vertex_indices or "
                                "vertex_index");
    const PlyProperty& p = element.properties[std::size_t(index)];
    if (!p.is_list || !ply_type_is_integer(p.type))
        throw InputError(where, "face property " + p.name + ": expected a list of integers");
    return index;
}

template <class Values> void skip_property(Values& values, const PlyProperty& p) {
    if (!p.is_list) {
        values.skip(p.type);
        return;
    }
    const std::size_t length = values.list_length(p.count_type, p.type);
    for (std::size_t j = 0; j < length; ++j)
        values.skip(p.type);
}

template <class Values>
void read_vertices(Values& values, const PlyElement& element, const VertexLayout& layout,
                   TriangleMesh& mesh, ProgressTicker& ticker) {
    const std::size_t count = std::size_t(element.count);
    mesh.positions.resize(count);
    if (layout.has_normals)
        mesh.normals.resize(count);
    if (layout.has_colors)
        mesh.colors.resize(count);
    auto where = [&] { return values.where(); };
    for (std::size_t i = 0; i < count; ++i) {
        values.begin_item(element);
        glm::dvec3 position(0.0), normal(0.0), color(0.0);
        for (std::size_t k = 0; k < element.properties.size(); ++k) {
            const PlyProperty& p = element.properties[k];
            switch (layout.roles[k]) {
            case Role::Skip:
                skip_property(values, p);
                break;
            case Role::X:
                position.x = values.real(p.type);
                break;
            case Role::Y:
                position.y = values.real(p.type);
                break;
            case Role::Z:
                position.z = values.real(p.type);
                break;
            case Role::NX:
                normal.x = values.real(p.type);
                break;
            case Role::NY:
                normal.y = values.real(p.type);
                break;
            case Role::NZ:
                normal.z = values.real(p.type);
                break;
            case Role::Red:
                color.r = values.real(p.type) / layout.divisor[k];
                break;
            case Role::Green:
                color.g = values.real(p.type) / layout.divisor[k];
                break;
            case Role::Blue:
                color.b = values.real(p.type) / layout.divisor[k];
                break;
            }
        }
        mesh.positions[i] = checked_position(position, where);
        if (layout.has_normals)
            mesh.normals[i] = unit_normal(normal, where);
        if (layout.has_colors)
            mesh.colors[i] = checked_color(color, where);
        values.end_item(element);
        ticker.tick();
    }
}

template <class Values>
void read_faces(Values& values, const PlyElement& element, int index_property,
                std::size_t vertex_count, TriangleMesh& mesh, ProgressTicker& ticker) {
    std::vector<std::uint32_t> corners;
    auto where = [&] { return values.where(); };
    for (std::int64_t i = 0; i < element.count; ++i) {
        values.begin_item(element);
        for (std::size_t k = 0; k < element.properties.size(); ++k) {
            const PlyProperty& p = element.properties[k];
            if (int(k) != index_property) {
                skip_property(values, p);
                continue;
            }
            // list_length checked the length against the bytes (or values) left.
            corners.resize(values.list_length(p.count_type, p.type));
            for (std::uint32_t& corner : corners)
                corner = checked_index(values.integer(p.type), vertex_count, where);
        }
        add_polygon(mesh.triangles, corners, where);
        values.end_item(element);
        ticker.tick();
    }
}

template <class Values>
void skip_element(Values& values, const PlyElement& element, ProgressTicker& ticker) {
    for (std::int64_t i = 0; i < element.count; ++i) {
        values.begin_item(element);
        for (const PlyProperty& p : element.properties)
            skip_property(values, p);
        values.end_item(element);
        ticker.tick();
    }
}

// The least bytes one item of `element` takes: its scalars, and its lists when empty.
std::size_t min_item_bytes(const PlyElement& element, bool ascii) {
    std::size_t bytes = 0;
    for (const PlyProperty& p : element.properties)
        bytes += ascii ? AsciiPlyValues::kMinValueBytes
                       : ply_type_size(p.is_list ? p.count_type : p.type);
    return bytes;
}

template <class Values>
TriangleMesh read_elements(Values& values, const PlyHeader& header, const std::string& file,
                           const Progress& progress) {
    const PlyElement* vertices = nullptr;
    const PlyElement* faces = nullptr;
    std::size_t bytes_left = values.bytes_left();
    std::size_t total_items = 0;
    for (const PlyElement& element : header.elements) {
        const std::string where = at_line(file, element.line);
        const std::size_t min_bytes = min_item_bytes(element, header.format == PlyFormat::Ascii);
        const std::size_t count =
            checked_count(element.count, min_bytes, bytes_left, where, element.name + " items");
        bytes_left -= count * min_bytes;
        total_items += count;
        const PlyElement** slot = element.name == "vertex" ? &vertices
                                  : element.name == "face" ? &faces
                                                           : nullptr;
        if (slot && *slot)
            throw InputError(where, "a second element " + element.name + ": expected one");
        if (slot)
            *slot = &element;
        if ((element.name == "tristrips" || element.name == "edge_strips") && count > 0)
            throw InputError(where, "element " + element.name +
                                        ": triangle strips are not supported, expected faces");
    }
    VertexLayout layout;
    std::size_t vertex_count = 0;
    if (vertices) {
        layout = vertex_layout(*vertices, file);
        vertex_count =
            checked_vertex_count(std::uint64_t(vertices->count), at_line(file, vertices->line));
    }
    const int index_property = faces ? face_index_property(*faces, file) : -1;

    TriangleMesh mesh;
    if (faces)
        mesh.triangles.reserve(std::size_t(faces->count)); // checked against the file's size
    ProgressTicker ticker(progress, total_items);
    for (const PlyElement& element : header.elements) {
        if (&element == vertices)
            read_vertices(values, element, layout, mesh, ticker);
        else if (&element == faces)
            read_faces(values, element, index_property, vertex_count, mesh, ticker);
        else
            skip_element(values, element, ticker);
    }
    values.finish();
    ticker.finish();
    return mesh;
}

} // namespace

TriangleMesh read_ply(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const PlyHeader header = parse_ply_header(text, file);
    if (header.format == PlyFormat::Ascii) {
        AsciiPlyValues values(text.substr(header.data_offset), header.end_line, file);
        return read_elements(values, header, file, progress);
    }
    BinaryPlyValues values(bytes, header.data_offset, file,
                           header.format == PlyFormat::BinaryLittleEndian ? Endian::Little
                                                                          : Endian::Big);
    return read_elements(values, header, file, progress);
}

} // namespace volfuse::io
