// GPU time of a stretch of GL commands, from two GL_TIMESTAMP queries (not one
// GL_TIME_ELAPSED query: llvmpipe in Mesa 22.3 answers the first of those in a context
// with the time since boot).
#pragma once

#include "objects.hpp"

namespace volfuse::gl {

class GpuTimer {
public:
    GpuTimer() : start_(create_query(GL_TIMESTAMP)), end_(create_query(GL_TIMESTAMP)) {}
    void begin() { glQueryCounter(start_.id(), GL_TIMESTAMP); }
    void end() { glQueryCounter(end_.id(), GL_TIMESTAMP); }
    // Waits for the result; milliseconds between begin() and end() on the GPU.
    double elapsed_ms() const {
        GLuint64 t0 = 0, t1 = 0;
        glGetQueryObjectui64v(start_.id(), GL_QUERY_RESULT, &t0);
        glGetQueryObjectui64v(end_.id(), GL_QUERY_RESULT, &t1);
        return double(t1 - t0) * 1e-6;
    }

private:
    Query start_, end_;
};

} // namespace volfuse::gl
