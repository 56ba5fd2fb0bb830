// Shader sources and #include expansion (see shader_source.hpp).
#include "shader_source.hpp"

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <volfuse/error.hpp>

namespace volfuse::gl {

const std::vector<std::pair<std::string_view, std::string_view>>& embedded_shaders();

std::string shader_source(std::string_view name) {
    if (const char* dir = std::getenv("VOLFUSE_SHADER_DIR")) {
        std::ifstream in(std::string(dir) + "/" + std::string(name));
        if (!in)
            throw InputError(std::string("VOLFUSE_SHADER_DIR=") + dir,
                             "no shader '" + std::string(name) +
                                 "' in it (the developer switch reads every shader from there; "
                                 "unset it to use the embedded ones)");
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    for (const auto& [shader_name, text] : embedded_shaders())
        if (shader_name == name)
            return std::string(text);
    throw std::logic_error("shader_source(): shader '" + std::string(name) +
                           "' is not embedded in this build (src/gl/CMakeLists.txt lists them)");
}

namespace {

// The file named by an `#include "name"` line, or empty for any other line.
std::string included_file(const std::string& line) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, 8, "#include") != 0)
        return {};
    const std::size_t open = line.find('"', start + 8);
    const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
    return close == std::string::npos ? std::string() : line.substr(open + 1, close - open - 1);
}

// Digits at `pos`, advancing it; false when there are none.
bool read_number(const std::string& text, std::size_t& pos, std::size_t& value) {
    const std::size_t start = pos;
    value = 0;
    while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9')
        value = value * 10 + std::size_t(text[pos++] - '0');
    return pos > start;
}

// The assembled line number of a log line that starts with a location, Mesa's
// "0:12(3)" or NVIDIA's "0(12)", and where that location ends; false otherwise.
bool log_location(const std::string& line, std::size_t& line_number, std::size_t& end) {
    std::size_t pos = 0, source = 0, column = 0;
    if (!read_number(line, pos, source) || pos >= line.size())
        return false;
    if (line[pos] == ':') { // Mesa
        ++pos;
        if (!read_number(line, pos, line_number) || pos >= line.size() || line[pos] != '(')
            return false;
        ++pos;
        if (!read_number(line, pos, column) || pos >= line.size() || line[pos] != ')')
            return false;
    } else if (line[pos] == '(') { // NVIDIA
        ++pos;
        if (!read_number(line, pos, line_number) || pos >= line.size() || line[pos] != ')')
            return false;
        if (pos + 1 < line.size() && line[pos + 1] == ' ') // "0(12) : error"
            ++pos;
    } else {
        return false;
    }
    end = pos + 1;
    return true;
}

// Appends `name` with its includes expanded; a file already in `included` is skipped, so
// every file is expanded once per shader (as with #pragma once).
void expand(std::string_view name, AssembledShader& out, std::set<std::string>& included,
            int depth) {
    if (!included.insert(std::string(name)).second)
        return;
    if (depth > 8)
        throw GlError("shader '" + std::string(name) + "': #include nested too deeply");
    std::istringstream in(shader_source(name));
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (const std::string file = included_file(line); !file.empty()) {
            expand(file, out, included, depth + 1);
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
    std::set<std::string> included;
    expand(name, out, included, 0);
    return out;
}

std::string AssembledShader::describe_log(const std::string& log) const {
    std::istringstream in(log);
    std::string line, result;
    while (std::getline(in, line)) {
        std::size_t assembled = 0, end = 0;
        if (log_location(line, assembled, end)) {
            const std::string where = assembled >= 1 && assembled <= origins.size()
                                          ? origins[assembled - 1].file + ":" +
                                                std::to_string(origins[assembled - 1].line)
                                          : "line " + std::to_string(assembled);
            line = where + line.substr(end);
        }
        result += line + "\n";
    }
    return result;
}

} // namespace volfuse::gl
