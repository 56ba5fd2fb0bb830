// Float render targets and their read-back (see frame_target.hpp).
#include "render/common/frame_target.hpp"

#include <algorithm>
#include <cassert>
#include <vector>

#include <volfuse/error.hpp>

#include "gl/errors.hpp"

namespace volfuse::render {

namespace {

// Bytes a texel of the colour formats renderers draw into takes.
std::uint64_t texel_bytes(GLenum format) {
    switch (format) {
    case GL_RGBA32F:
        return 16;
    case GL_RGBA16F:
        return 8;
    default:
        assert(format == GL_RGBA8 && "FrameTarget: a colour format without its size");
        return 4;
    }
}

} // namespace

FrameTarget::FrameTarget(int width, int height, GLenum format, const std::string& owner)
    : width_(width), height_(height) {
    texture_ = gl::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(texture_.id(), 1, format, width, height);
    gl::check_allocation({"", "image.size",
                          "the " + owner + " renderer's " + std::to_string(width) + "x" +
                              std::to_string(height) + " colour target",
                          std::uint64_t(width) * std::uint64_t(height) * texel_bytes(format),
                          "render a smaller image (image.size or --size)"});
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    fbo_ = gl::create_framebuffer();
    glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, texture_.id(), 0);
    if (glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError(owner + ": render target is incomplete (float colour buffers needed)");
}

Image FrameTarget::read_image(const glm::dvec4& background) const {
    Image image(width_, height_);
    std::vector<glm::vec4> rows(std::size_t(width_) * std::size_t(height_));
    glGetTextureImage(texture_.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(rows.size() * sizeof(glm::vec4)),
                      rows.data());
    const glm::vec4 bg(background);
    for (int y = 0; y < height_; ++y) // GL's row 0 is the bottom; Image's is the top
        for (int x = 0; x < width_; ++x) {
            const glm::vec4 c = rows[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
            image.at(x, height_ - 1 - y) =
                glm::vec4(glm::vec3(c) + (1.0f - c.a) * glm::vec3(bg), c.a + (1.0f - c.a) * bg.a);
        }
    return image;
}

} // namespace volfuse::render
