// A frame's counters on the GPU (shaders/common/stat_counters.glsl): up to 16 counters,
// each spread over kStatLines cache lines that the shaders add to, summed on read-back.
// Bound at storage-buffer binding 0.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/objects.hpp"

namespace volfuse::render {

class StatCounters {
public:
    static constexpr int kStatLines = 16;   // stat_counters.glsl's STAT_LINES
    static constexpr int kMaxCounters = 16; // one 64-byte line of uints

    StatCounters() = default;
    explicit StatCounters(int counters);

    void clear();      // every counter to zero
    void bind() const; // at GL_SHADER_STORAGE_BUFFER binding 0
    // Counter c summed over the lines, for each c.
    std::vector<std::uint64_t> read() const;

private:
    gl::Buffer buffer_;
    int counters_ = 0;
};

} // namespace volfuse::render
