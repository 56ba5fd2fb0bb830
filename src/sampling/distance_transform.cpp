// Exact Euclidean distance transform (see distance_transform.hpp).
#include "sampling/distance_transform.hpp"

#include <cmath>
#include <limits>

namespace volfuse::sampling {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One line of squared distances f (n samples, `h` apart) replaced by
// min_q (h (p - q))^2 + f(q): the lower envelope of the parabolas rooted at each q.
void envelope(std::vector<double>& f, double h, std::vector<double>& out, std::vector<int>& v,
              std::vector<double>& z) {
    const int n = int(f.size());
    v.assign(std::size_t(n), 0);
    z.assign(std::size_t(n) + 1, 0.0);
    out.assign(std::size_t(n), kInf);
    const double h2 = h * h;
    int k = -1; // the rightmost parabola of the envelope
    for (int q = 0; q < n; ++q) {
        if (f[std::size_t(q)] == kInf)
            continue;
        if (k < 0) {
            k = 0;
            v[0] = q;
            z[0] = -kInf;
            z[1] = kInf;
            continue;
        }
        // Where parabola q overtakes parabola v[k], in index units.
        auto cross = [&](int a, int b) {
            return ((f[std::size_t(b)] + h2 * b * b) - (f[std::size_t(a)] + h2 * a * a)) /
                   (2.0 * h2 * (b - a));
        };
        double s = cross(v[std::size_t(k)], q);
        while (k > 0 && s <= z[std::size_t(k)]) {
            --k;
            s = cross(v[std::size_t(k)], q);
        }
        ++k;
        v[std::size_t(k)] = q;
        z[std::size_t(k)] = s;
        z[std::size_t(k) + 1] = kInf;
    }
    if (k < 0)
        return;
    for (int p = 0, j = 0; p < n; ++p) {
        while (z[std::size_t(j) + 1] < p)
            ++j;
        const double d = h * (p - v[std::size_t(j)]);
        out[std::size_t(p)] = d * d + f[std::size_t(v[std::size_t(j)])];
    }
}

} // namespace

std::vector<float> distance_transform(const std::vector<std::uint8_t>& feature,
                                      const glm::ivec3& dims, const glm::dvec3& spacing) {
    const std::size_t nx = std::size_t(dims.x), ny = std::size_t(dims.y);
    std::vector<double> d2(feature.size());
    for (std::size_t i = 0; i < feature.size(); ++i)
        d2[i] = feature[i] ? 0.0 : kInf;
    std::vector<double> line, out, z;
    std::vector<int> v;
    const std::size_t stride[3] = {1, nx, nx * ny};
    for (int axis = 0; axis < 3; ++axis) {
        const std::size_t n = std::size_t(dims[axis]);
        // Every line along `axis`: its first point runs over the other two axes.
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        for (std::size_t u = 0; u < std::size_t(dims[a1]); ++u)
            for (std::size_t w = 0; w < std::size_t(dims[a2]); ++w) {
                const std::size_t first = u * stride[a1] + w * stride[a2];
                line.resize(n);
                for (std::size_t p = 0; p < n; ++p)
                    line[p] = d2[first + p * stride[axis]];
                envelope(line, spacing[axis], out, v, z);
                for (std::size_t p = 0; p < n; ++p)
                    d2[first + p * stride[axis]] = out[p];
            }
    }
    std::vector<float> distance(d2.size());
    for (std::size_t i = 0; i < d2.size(); ++i)
        distance[i] = float(std::sqrt(d2[i]));
    return distance;
}

} // namespace volfuse::sampling
