// Orientation helpers shared by the readers (see orientation.hpp).
#include "io/orientation.hpp"

#include <cmath>
#include <sstream>

#include <volfuse/error.hpp>

namespace volfuse::io {

glm::dmat4 affine_from_axes(const glm::dvec3& axis_i, const glm::dvec3& axis_j,
                            const glm::dvec3& axis_k, const glm::dvec3& origin) {
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(axis_i, 0.0);
    m[1] = glm::dvec4(axis_j, 0.0);
    m[2] = glm::dvec4(axis_k, 0.0);
    m[3] = glm::dvec4(origin, 1.0);
    return m;
}

glm::dmat4 lps_to_ras(const glm::dmat4& m) {
    glm::dmat4 out = m;
    for (int c = 0; c < 4; ++c) {
        out[c][0] = -m[c][0];
        out[c][1] = -m[c][1];
    }
    return out;
}

glm::dvec3 completing_axis(const glm::dvec3& a, const glm::dvec3& b) {
    glm::dvec3 n = glm::cross(a, b);
    double length = glm::length(n);
    return length > 0.0 ? n / length : glm::dvec3(0.0, 0.0, 1.0);
}

void check_world_from_index(const glm::dmat4& m, const std::string& where,
                            const std::string& what) {
    auto text = [&] {
        std::ostringstream s;
        s << " (rows:";
        for (int r = 0; r < 3; ++r)
            s << " [" << m[0][r] << ", " << m[1][r] << ", " << m[2][r] << ", " << m[3][r] << "]";
        s << ")";
        return s.str();
    };
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                throw InputError(where, what + " has a non-finite entry" + text());
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        throw InputError(where, what + " is not affine (last row must be 0 0 0 1)" + text());
    glm::dmat3 a(m);
    double scale = glm::length(a[0]) * glm::length(a[1]) * glm::length(a[2]);
    // |det| / product of column lengths is the sine-like volume factor of the three axes:
    // 0 when an axis is zero or two are parallel.
    if (!(scale > 0.0) || std::abs(glm::determinant(a)) < 1e-9 * scale)
        throw InputError(where, what + " is singular: the voxel axes span no volume" + text());
}

} // namespace volfuse::io
