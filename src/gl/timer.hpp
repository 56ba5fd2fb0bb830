// GPU time of a stretch of GL commands, from a GL_TIME_ELAPSED query.
#pragma once

#include "objects.hpp"

namespace volfuse::gl {

class GpuTimer {
public:
    GpuTimer() : query_(create_query(GL_TIME_ELAPSED)) {}
    void begin() { glBeginQuery(GL_TIME_ELAPSED, query_.id()); }
    void end() { glEndQuery(GL_TIME_ELAPSED); }
    // Waits for the result; milliseconds between begin() and end() on the GPU.
    double elapsed_ms() const {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query_.id(), GL_QUERY_RESULT, &ns);
        return double(ns) * 1e-6;
    }

private:
    Query query_;
};

} // namespace volfuse::gl
