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

GLuint compile(GLenum stage, const std::string& name, const std::vector<std::string>& defines) {
    const AssembledShader src = assemble_shader(name, defines);
    GLuint shader = glCreateShader(stage);
    const char* text = src.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 1), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw GlError("compiling shader " + name + " (defines: " + defines_text(defines) + "):\n" +
                      src.describe_log(log.c_str()));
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
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 1), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        glDeleteProgram(program);
        throw GlError("linking " + key.vertex + " + " + key.fragment +
                      " (defines: " + defines_text(key.defines) + "):\n" + log.c_str());
    }
    ++compiled_;
    programs_.emplace(key, program);
    return program;
}

void ProgramCache::use(GLuint program) {
    if (program != current_) {
        glUseProgram(program);
        current_ = program;
        ++switches_;
    }
}

} // namespace volfuse::gl
