// GPU time of a stretch of GL commands, from two GL_TIMESTAMP queries (not one
// GL_TIME_ELAPSED query: llvmpipe in Mesa 22.3 answers the first of those in a context
// with the time since boot).
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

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

// GPU time per named stage of a frame: begin(), then mark(stage) at the end of each stage
// (a name marked twice adds up); read() waits for the results.
class StageTimer {
public:
    void begin() {
        used_ = 0;
        names_.clear();
        stamp();
    }
    void mark(std::string stage) {
        names_.push_back(std::move(stage));
        stamp();
    }
    std::vector<std::pair<std::string, double>> read() const {
        std::vector<std::pair<std::string, double>> stages;
        GLuint64 last = 0;
        for (std::size_t i = 0; i < used_; ++i) {
            GLuint64 t = 0;
            glGetQueryObjectui64v(queries_[i].id(), GL_QUERY_RESULT, &t);
            if (i > 0) {
                const std::string& name = names_[i - 1];
                const double ms = double(t - last) * 1e-6;
                const auto it = std::find_if(stages.begin(), stages.end(),
                                             [&](const auto& s) { return s.first == name; });
                if (it == stages.end())
                    stages.emplace_back(name, ms);
                else
                    it->second += ms;
            }
            last = t;
        }
        return stages;
    }

private:
    void stamp() {
        if (used_ == queries_.size())
            queries_.push_back(create_query(GL_TIMESTAMP));
        glQueryCounter(queries_[used_++].id(), GL_TIMESTAMP);
    }
    std::vector<Query> queries_;
    std::vector<std::string> names_;
    std::size_t used_ = 0;
};

} // namespace volfuse::gl
