// Shader sources and #include expansion (see shader_source.hpp).
#include "shader_source.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <utility>

#include <volfuse/error.hpp>

namespace volfuse::gl {

const std::vector<std::pair<std::string_view, std::string_view>>& embedded_shaders();

std::string shader_source(std::string_view name) {
    if (const char* dir = std::getenv("VOLFUSE_SHADER_DIR")) {
        std::ifstream in(std::string(dir) + "/" + std::string(name));
        if (!in)
            throw GlError("shader '" + std::string(name) +
                          "' not found in VOLFUSE_SHADER_DIR=" + dir);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    for (const auto& [shader_name, text] : embedded_shaders())
        if (shader_name == name)
            return std::string(text);
    throw GlError("shader '" + std::string(name) + "' is not embedded in this build");
}

namespace {

void expand(std::string_view name, AssembledShader& out, int depth) {
    if (depth > 8)
        throw GlError("shader '" + std::string(name) + "': #include nested too deeply");
    std::istringstream in(shader_source(name));
    std::string line;
    int number = 0;
    static const std::regex include_re(R"(^\s*#include\s+"([^"]+)\"\s*$)");
    std::smatch m;
    while (std::getline(in, line)) {
        ++number;
        if (std::regex_match(line, m, include_re)) {
            expand(m[1].str(), out, depth + 1);
        } else {
            out.text += line + "\n";
            out.origins.push_back({std::string(name), number});
        }
    }
}

} // namespace

AssembledShader assemble_shader(std::string_view name, const std::vector<std::string>& defines) {
    AssembledShader out;
    out.text = "#version 450 core\n";
    out.origins.push_back({"<defines>", 1});
    for (const std::string& d : defines) {
        out.text += "#define " + d + "\n";
        out.origins.push_back({"<defines>", int(out.origins.size()) + 1});
    }
    expand(name, out, 0);
    return out;
}

std::string AssembledShader::describe_log(const std::string& log) const {
    // Mesa: "0:12(3): error: ..."; NVIDIA: "0(12) : error ...".
    static const std::regex mesa(R"((\d+):(\d+)\(\d+\))");
    static const std::regex nvidia(R"((\d+)\((\d+)\) )");
    std::istringstream in(log);
    std::string line, result;
    std::smatch m;
    while (std::getline(in, line)) {
        if (std::regex_search(line, m, mesa) || std::regex_search(line, m, nvidia)) {
            const std::size_t assembled = std::stoul(m[2].str());
            const std::string where = assembled >= 1 && assembled <= origins.size()
                                          ? origins[assembled - 1].file + ":" +
                                                std::to_string(origins[assembled - 1].line)
                                          : "line " + m[2].str();
            line = m.prefix().str() + where + m.suffix().str();
        }
        result += line + "\n";
    }
    return result;
}

} // namespace volfuse::gl
