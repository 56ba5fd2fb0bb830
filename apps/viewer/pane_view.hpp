// Drawing the panes' images in the window (OpenGL 3.3 core of the window's context, through
// epoxy). Each pane holds the last image it got and the camera it was rendered with; it is
// drawn as a billboard: the image put on the plane through that camera's target, facing it,
// and seen through the current camera (seed 001 §5.4.3), so while a drag waits for a new
// frame the last one turns and scales with the view. When the two cameras agree the billboard
// covers the image rectangle exactly.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/image.hpp>

namespace volfuse::viewer {

// A rectangle in framebuffer pixels, origin top-left.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

class PaneTexture {
public:
    PaneTexture();
    ~PaneTexture();
    PaneTexture(const PaneTexture&) = delete;
    PaneTexture& operator=(const PaneTexture&) = delete;

    // Uploads `image` (RGBA float, row 0 at the top) rendered with `camera`.
    void set(const Image& image, const Camera& camera);
    bool empty() const { return width_ == 0; }
    int width() const { return width_; }
    int height() const { return height_; }
    const Camera& camera() const { return camera_; }
    unsigned texture() const { return texture_; }

private:
    unsigned texture_ = 0;
    int width_ = 0, height_ = 0;
    Camera camera_;
    std::vector<std::uint8_t> bytes_;
};

class BillboardDrawer {
public:
    BillboardDrawer();
    ~BillboardDrawer();
    BillboardDrawer(const BillboardDrawer&) = delete;
    BillboardDrawer& operator=(const BillboardDrawer&) = delete;

    // Draws `pane` seen through `camera` into `rect` of the bound framebuffer, which is
    // `framebuffer_height` pixels high; the rect is cleared to `background` first.
    void draw(const PaneTexture& pane, const Camera& camera, const PixelRect& rect,
              int framebuffer_height, const glm::vec4& background) const;

private:
    unsigned program_ = 0, vao_ = 0, vbo_ = 0;
    int u_clip_from_world_ = -1, u_origin_ = -1, u_right_ = -1, u_up_ = -1, u_image_ = -1;
    int vertex_count_ = 0;
};

// The fitting rectangle of an image of `aspect` (width / height) centred in `area`.
PixelRect fit_rect(const PixelRect& area, double aspect);

// Reads `rect` of the bound framebuffer back as an Image (row 0 at the top).
Image read_framebuffer(const PixelRect& rect, int framebuffer_height);

// An offscreen RGBA8 framebuffer (the screenshot's composite of the panes).
class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;
    void bind() const;    // binds it for drawing and reading
    static void unbind(); // back to the window's framebuffer

private:
    unsigned framebuffer_ = 0, color_ = 0;
};

} // namespace volfuse::viewer
