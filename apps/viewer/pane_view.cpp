// Pane textures and the billboard that shows them (pane_view.hpp).
#include "pane_view.hpp"

#include <algorithm>
#include <cmath>
#include <epoxy/gl.h>
#include <stdexcept>
#include <string>

namespace volfuse::viewer {

namespace {

// The billboard is a grid of quads (corner coordinates in [0, 1]^2); clip-space w varies
// across it, so GL's perspective-correct interpolation places every texel where the plane
// puts it, also when the view has turned.
constexpr int kGrid = 8;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_corner; // (0, 0) bottom-left .. (1, 1) top-right of the image
uniform mat4 u_clip_from_world;
uniform vec3 u_origin; // the billboard's centre: the image camera's target
uniform vec3 u_right;  // half its width along the image camera's right axis
uniform vec3 u_up;     // half its height along the image camera's up axis
out vec2 v_texcoord;
void main() {
    vec3 world = u_origin + (2.0 * a_corner.x - 1.0) * u_right + (2.0 * a_corner.y - 1.0) * u_up;
    gl_Position = u_clip_from_world * vec4(world, 1.0);
    v_texcoord = vec2(a_corner.x, 1.0 - a_corner.y); // texture row 0 is the image's top
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec2 v_texcoord;
uniform sampler2D u_image;
out vec4 o_color;
void main() { o_color = vec4(texture(u_image, v_texcoord).rgb, 1.0); }
)";

unsigned compile(GLenum kind, const char* source) {
    const GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("BillboardDrawer: shader: ") + log);
    }
    return shader;
}

std::uint8_t to_byte(float v) {
    if (!(v > 0.0f))
        return 0;
    return std::uint8_t(std::lround(std::min(v, 1.0f) * 255.0f)); // as write_png rounds
}

} // namespace

PaneTexture::PaneTexture() {
    glGenTextures(1, &texture_);
}

PaneTexture::~PaneTexture() {
    glDeleteTextures(1, &texture_);
}

void PaneTexture::set(const Image& image, const Camera& camera) {
    camera_ = camera;
    bytes_.resize(image.pixels.size() * 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            bytes_[i * 4 + std::size_t(c)] = to_byte(image.pixels[i][c]);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (image.width != width_ || image.height != height_) {
        width_ = image.width;
        height_ = image.height;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     bytes_.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE,
                        bytes_.data());
    }
}

BillboardDrawer::BillboardDrawer() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok)
        throw std::runtime_error("BillboardDrawer: the program does not link");
    u_clip_from_world_ = glGetUniformLocation(program_, "u_clip_from_world");
    u_origin_ = glGetUniformLocation(program_, "u_origin");
    u_right_ = glGetUniformLocation(program_, "u_right");
    u_up_ = glGetUniformLocation(program_, "u_up");
    u_image_ = glGetUniformLocation(program_, "u_image");

    std::vector<float> corners;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const float x0 = float(i) / kGrid, x1 = float(i + 1) / kGrid;
            const float y0 = float(j) / kGrid, y1 = float(j + 1) / kGrid;
            corners.insert(corners.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
        }
    vertex_count_ = int(corners.size() / 2);
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(float)), corners.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
}

BillboardDrawer::~BillboardDrawer() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void BillboardDrawer::draw(const PaneTexture& pane, const Camera& camera, const PixelRect& rect,
                           int framebuffer_height, const glm::vec4& background) const {
    if (rect.width <= 0 || rect.height <= 0)
        return;
    const int gl_y = framebuffer_height - rect.y - rect.height;
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, gl_y, rect.width, rect.height);
    glViewport(rect.x, gl_y, rect.width, rect.height);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (pane.empty()) {
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    // The billboard: the plane through the image camera's target, spanning its view there.
    const Camera& from = pane.camera();
    const CameraBasis basis = camera_basis(from);
    const double aspect = double(pane.width()) / double(pane.height());
    const double distance = glm::length(from.target - from.eye);
    const double half_h = from.projection == Projection::Orthographic
                              ? from.height / 2.0
                              : distance * std::tan(glm::radians(from.fov_y_deg) / 2.0);
    const glm::dvec3 right = basis.right * half_h * aspect;
    const glm::dvec3 up = basis.up * half_h;
    // The current camera, at the aspect of the rect (the image's, as fit_rect keeps it).
    const double to_distance = glm::length(camera.target - camera.eye);
    const double reach =
        distance + glm::length(camera.target - from.target) + glm::length(right) + glm::length(up);
    const double near_plane = std::max(1e-4 * to_distance, to_distance - 4.0 * reach);
    const glm::dmat4 clip_from_world =
        projection_matrix(camera, rect.width, rect.height, near_plane, to_distance + 4.0 * reach) *
        view_matrix(camera);
    const glm::mat4 m(clip_from_world);
    glUseProgram(program_);
    glUniformMatrix4fv(u_clip_from_world_, 1, GL_FALSE, &m[0][0]);
    const glm::vec3 origin(from.target), r(right), u(up);
    glUniform3fv(u_origin_, 1, &origin[0]);
    glUniform3fv(u_right_, 1, &r[0]);
    glUniform3fv(u_up_, 1, &u[0]);
    glUniform1i(u_image_, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, pane.texture());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

PixelRect fit_rect(const PixelRect& area, double aspect) {
    PixelRect r = area;
    if (area.width <= 0 || area.height <= 0)
        return r;
    if (double(area.width) / double(area.height) > aspect) {
        r.width = std::max(1, int(std::lround(area.height * aspect)));
        r.x = area.x + (area.width - r.width) / 2;
    } else {
        r.height = std::max(1, int(std::lround(area.width / aspect)));
        r.y = area.y + (area.height - r.height) / 2;
    }
    return r;
}

Image read_framebuffer(const PixelRect& rect, int framebuffer_height) {
    std::vector<std::uint8_t> bytes(std::size_t(rect.width) * std::size_t(rect.height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(rect.x, framebuffer_height - rect.y - rect.height, rect.width, rect.height,
                 GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    Image image(rect.width, rect.height);
    for (int y = 0; y < rect.height; ++y)
        for (int x = 0; x < rect.width; ++x) {
            const std::uint8_t* p =
                &bytes[(std::size_t(rect.height - 1 - y) * std::size_t(rect.width) +
                        std::size_t(x)) *
                       4];
            image.at(x, y) = glm::vec4(p[0], p[1], p[2], 255.0f) / 255.0f;
        }
    return image;
}

OffscreenTarget::OffscreenTarget(int width, int height) {
    glGenTextures(1, &color_);
    glBindTexture(GL_TEXTURE_2D, color_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("OffscreenTarget: the framebuffer is incomplete");
}

OffscreenTarget::~OffscreenTarget() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &color_);
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void OffscreenTarget::unbind() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

} // namespace volfuse::viewer
