// Linked GLSL programs and the cache of their #define variants.
//
// A variant is (vertex shader, fragment or compute shader, define lines); the cache
// compiles each variant once per context and counts compilations and switches, which
// renderers report in their statistics.
#pragma once

#include <epoxy/gl.h>
#include <map>
#include <string>
#include <vector>

namespace volfuse::gl {

struct ProgramKey {
    std::string vertex;   // empty for compute programs
    std::string fragment; // fragment or compute shader name
    std::vector<std::string> defines;
    auto operator<=>(const ProgramKey&) const = default;
};

class ProgramCache {
public:
    ProgramCache() = default;
    ~ProgramCache();
    ProgramCache(const ProgramCache&) = delete;
    ProgramCache& operator=(const ProgramCache&) = delete;

    // Returns the linked program, compiling it on first use. Throws GlError with the shader
    // name and line on a compile or link error.
    GLuint get(const ProgramKey& key);
    // glUseProgram unless `program` is the context's current one, counting switches.
    void use(GLuint program);

    unsigned compiled() const { return compiled_; }
    unsigned switches() const { return switches_; }
    void reset_counters() { compiled_ = switches_ = 0; }

private:
    std::map<ProgramKey, GLuint> programs_;
    unsigned compiled_ = 0;
    unsigned switches_ = 0;
};

} // namespace volfuse::gl
