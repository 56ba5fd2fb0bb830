// The uniforms of shaders/common/pixel_ray.glsl for a camera: every GL renderer's rays.
#pragma once

#include <epoxy/gl.h>

#include <volfuse/camera.hpp>

namespace volfuse::render {

// Sets u_image_size, u_eye, u_right, u_up and u_forward of `program` (u_right and u_up
// scaled by the image plane's half extents at distance 1, or at the eye plane for
// orthographic views, so ndc maps straight to rays).
void set_pixel_ray_uniforms(GLuint program, const Camera& camera, int width, int height);

} // namespace volfuse::render
