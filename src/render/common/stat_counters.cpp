// GPU frame counters (see stat_counters.hpp).
#include "render/common/stat_counters.hpp"

#include <cassert>

#include "render/common/bindings.hpp"

namespace volfuse::render {

namespace {

constexpr GLsizeiptr kBytes =
    GLsizeiptr(StatCounters::kStatLines) * StatCounters::kMaxCounters * sizeof(GLuint);

} // namespace

StatCounters::StatCounters(int counters) : buffer_(gl::create_buffer()), counters_(counters) {
    assert(counters > 0 && counters <= kMaxCounters);
    glNamedBufferStorage(buffer_.id(), kBytes, nullptr, GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
}

void StatCounters::clear() {
    const GLuint zero = 0;
    glClearNamedBufferData(buffer_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
}

void StatCounters::bind() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_STATS, buffer_.id());
}

std::vector<std::uint64_t> StatCounters::read() const {
    std::vector<GLuint> lines(std::size_t(kBytes) / sizeof(GLuint));
    glGetNamedBufferSubData(buffer_.id(), 0, kBytes, lines.data());
    std::vector<std::uint64_t> sums(std::size_t(counters_), 0);
    for (int l = 0; l < kStatLines; ++l)
        for (int c = 0; c < counters_; ++c)
            sums[std::size_t(c)] += lines[std::size_t(l * kMaxCounters + c)];
    return sums;
}

} // namespace volfuse::render
