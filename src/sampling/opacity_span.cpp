// Opacity range queries (see opacity_span.hpp).
#include "sampling/opacity_span.hpp"

#include <algorithm>
#include <bit>
#include <cassert>

namespace volfuse::sampling {

OpacitySpan::OpacitySpan(std::vector<float> opacity) {
    assert(!opacity.empty());
    const std::size_t n = opacity.size();
    lo_.push_back(opacity);
    hi_.push_back(std::move(opacity));
    for (std::size_t width = 2; width <= n; width *= 2) {
        const std::vector<float>&lo = lo_.back(), &hi = hi_.back();
        const std::size_t half = width / 2, count = n - width + 1;
        std::vector<float> next_lo(count), next_hi(count);
        for (std::size_t i = 0; i < count; ++i) {
            next_lo[i] = std::min(lo[i], lo[i + half]);
            next_hi[i] = std::max(hi[i], hi[i + half]);
        }
        lo_.push_back(std::move(next_lo));
        hi_.push_back(std::move(next_hi));
    }
}

float OpacitySpan::variation(std::size_t a, std::size_t b) const {
    if (a > b)
        std::swap(a, b);
    assert(b < size());
    const std::size_t length = b - a + 1;
    const int k = std::bit_width(length) - 1; // 2^k <= length < 2^(k + 1)
    const std::size_t tail = b + 1 - (std::size_t(1) << k);
    const float hi = std::max(hi_[std::size_t(k)][a], hi_[std::size_t(k)][tail]);
    const float lo = std::min(lo_[std::size_t(k)][a], lo_[std::size_t(k)][tail]);
    return hi - lo;
}

} // namespace volfuse::sampling
