// Exact Euclidean distance transform (see distance_transform.hpp).
#include "sampling/distance_transform.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <volfuse/parallel.hpp>

namespace volfuse::sampling {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kBundle = 16; // lines worked together: 64 bytes of floats a point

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

// Along x, each line's distances to its nearest feature by two sweeps (a line without one
// stays infinite), squared.
void first_pass(const std::vector<std::uint8_t>& feature, std::size_t nx, double h,
                std::vector<float>& d2) {
    const std::size_t lines = feature.size() / nx;
    std::atomic<std::size_t> next{0};
    run_on_threads(worker_count(0, lines / 256 + 1), [&](unsigned) {
        for (std::size_t line; (line = next++) < lines;) {
            const std::uint8_t* f = feature.data() + line * nx;
            float* d = d2.data() + line * nx;
            double last = -kInf; // the last feature's index so far
            for (std::size_t p = 0; p < nx; ++p) {
                if (f[p])
                    last = double(p);
                d[p] = float(h * h * (double(p) - last) * (double(p) - last));
            }
            last = kInf;
            for (std::size_t p = nx; p-- > 0;) {
                if (f[p])
                    last = double(p);
                d[p] = std::min(d[p], float(h * h * (last - double(p)) * (last - double(p))));
            }
        }
    });
}

} // namespace

void distance_transform(const std::vector<std::uint8_t>& feature, const glm::ivec3& dims,
                        const glm::dvec3& spacing, std::vector<float>& distance) {
    const std::size_t nx = std::size_t(dims.x), ny = std::size_t(dims.y);
    // Squared distances, in place, as float: the envelope of each line is worked in double.
    std::vector<float>& d2 = distance;
    d2.resize(feature.size());
    if (d2.empty())
        return;
    first_pass(feature, nx, spacing.x, d2);
    const std::size_t stride[3] = {1, nx, nx * ny};
    for (int axis = 1; axis < 3; ++axis) {
        const std::size_t n = std::size_t(dims[axis]);
        // Lines along `axis` in bundles of up to kBundle neighbours along x, so that they are
        // read and written a cache line at a time; the bundles of a pass are independent,
        // split over threads.
        const std::size_t width = std::min(kBundle, nx);
        const std::size_t bundles_x = (nx + width - 1) / width;
        const int other = axis == 2 ? 1 : 2; // the axis, besides x, that the bundles run over
        const std::size_t bundles = bundles_x * std::size_t(dims[other]);
        std::atomic<std::size_t> next{0};
        run_on_threads(worker_count(0, bundles / 64 + 1), [&](unsigned) {
            std::vector<double> line(n), out, z;
            std::vector<int> v;
            std::vector<float> block(n * width);
            for (std::size_t b; (b = next++) < bundles;) {
                const std::size_t x0 = (b % bundles_x) * width;
                const std::size_t lines = std::min(width, nx - x0);
                const std::size_t first = x0 + (b / bundles_x) * stride[other];
                for (std::size_t p = 0; p < n; ++p)
                    std::copy_n(&d2[first + p * stride[axis]], lines, &block[p * lines]);
                for (std::size_t l = 0; l < lines; ++l) {
                    for (std::size_t p = 0; p < n; ++p)
                        line[p] = double(block[p * lines + l]);
                    envelope(line, spacing[axis], out, v, z);
                    for (std::size_t p = 0; p < n; ++p)
                        block[p * lines + l] = float(out[p]);
                }
                for (std::size_t p = 0; p < n; ++p)
                    std::copy_n(&block[p * lines], lines, &d2[first + p * stride[axis]]);
            }
        });
    }
    for (float& d : d2)
        d = std::sqrt(d);
}

} // namespace volfuse::sampling
