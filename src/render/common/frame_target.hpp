// A float colour target (texture + framebuffer) of the image size, and reading it back as
// the final picture.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include <volfuse/image.hpp>

#include "gl/objects.hpp"

namespace volfuse::render {

class FrameTarget {
public:
    FrameTarget() = default;
    // `owner`: the renderer, as "raycast". Throws GpuMemoryError when the GPU has no room
    // for it, GlError naming `owner` when the framebuffer is incomplete.
    FrameTarget(int width, int height, GLenum format, const std::string& owner);

    GLuint texture() const { return texture_.id(); }
    GLuint fbo() const { return fbo_.id(); }

    // The RGBA contents with `background` composited under premultiplied colour
    // (C + (1 - A) bg), rows flipped so that row 0 is the top.
    Image read_image(const glm::dvec4& background) const;

private:
    int width_ = 0, height_ = 0;
    gl::Texture texture_;
    gl::Framebuffer fbo_;
};

} // namespace volfuse::render
