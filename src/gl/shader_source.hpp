// GLSL sources by name, embedded at build time (cmake/EmbedShaders.cmake), and
// the tiny preprocessor that assembles a stage: `#version`, the variant's
// `#define`s, then the file with `#include "name"` lines expanded (each file once: a second
// #include of a file is dropped, as #pragma once would). The assembled
// text carries no #line directives (drivers disagree on source-string numbers);
// instead every assembled line remembers its file and line, so a compile error is
// mapped back to them (AssembledShader::describe_log).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace volfuse::gl {

// The source of shader `name` (a path under shaders/, e.g. "raycast/raycast.frag").
// With VOLFUSE_SHADER_DIR set, read from that folder instead. Throws InputError naming
// VOLFUSE_SHADER_DIR when the file is not there, std::logic_error for a name not embedded.
std::string shader_source(std::string_view name);

struct AssembledShader {
    struct Origin {
        std::string file; // "<defines>" for the prepended lines
        int line;         // 1-based line in that file
    };
    std::string text;            // ready for glShaderSource
    std::vector<Origin> origins; // assembled line L (1-based) comes from origins[L - 1]
    // Rewrites a driver info log ("0:12(3): error ..." or "0(12) : error ...") into
    // "raycast/raycast.frag:12: error ...".
    std::string describe_log(const std::string& log) const;
};

// `defines` are whole lines without "#define ", e.g. "NUM_VOLUMES 3".
AssembledShader assemble_shader(std::string_view name, const std::vector<std::string>& defines);

} // namespace volfuse::gl
