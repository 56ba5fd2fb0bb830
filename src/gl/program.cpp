// Compiling, linking and caching program variants (see program.hpp).
#include "program.hpp"

#include <volfuse/error.hpp>

#include "shader_source.hpp"

namespace volfuse::gl {
namespace {

std::string defines_text(const std::vector<std::string>& defines) {
    std::string s;
    for (const std::string& d : defines)
        s += (s.empty() ? "" : ", ") + d;
    return s.empty() ? "none" : s;
}

// The info log of a shader or program object (GetIv/GetLog: the shader or program pair).
template <class GetIv, class GetLog>
std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
    GLint length = 0;
    get_iv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(length > 0 ? length : 1), '\0');
    get_log(object, length, nullptr, log.data());
    return log.c_str();
}

GLuint compile(GLenum stage, const std::string& name, const std::vector<std::string>& defines) {
    const AssembledShader src = assemble_shader(name, defines);
    GLuint shader = glCreateShader(stage);
    const char* text = src.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(shader, glGetShaderiv, glGetShaderInfoLog);
        glDeleteShader(shader);
        throw GlError("compiling shader " + name + " (defines: " + defines_text(defines) + "):\n" +
                      src.describe_log(log));
    }
    return shader;
}

} // namespace

ProgramCache::~ProgramCache() {
    for (auto& [key, program] : programs_)
        glDeleteProgram(program);
}

GLuint ProgramCache::get(const ProgramKey& key) {
    if (auto it = programs_.find(key); it != programs_.end())
        return it->second;
    GLuint program = glCreateProgram();
    std::vector<GLuint> shaders;
    if (key.vertex.empty()) {
        shaders.push_back(compile(GL_COMPUTE_SHADER, key.fragment, key.defines));
    } else {
        shaders.push_back(compile(GL_VERTEX_SHADER, key.vertex, key.defines));
        shaders.push_back(compile(GL_FRAGMENT_SHADER, key.fragment, key.defines));
    }
    for (GLuint s : shaders)
        glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : shaders)
        glDeleteShader(s);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(program, glGetProgramiv, glGetProgramInfoLog);
        glDeleteProgram(program);
        throw GlError("linking " + key.vertex + " + " + key.fragment +
                      " (defines: " + defines_text(key.defines) + "):\n" + log);
    }
    ++compiled_;
    programs_.emplace(key, program);
    return program;
}

void ProgramCache::use(GLuint program) {
    // The context's program, not the last this cache used: other renderers (another pane,
    // another rung) use the same context in between.
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    if (GLuint(current) != program) {
        glUseProgram(program);
        ++switches_;
    }
}

} // namespace volfuse::gl
