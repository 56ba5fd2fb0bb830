// Magnifying a rung's image and reprojecting the last one (include/volfuse/progressive.hpp).
#include <algorithm>
#include <cmath>

#include <volfuse/progressive.hpp>

namespace volfuse {
namespace {

// Bilinear lookup at image position (px, py) in pixels, top-left origin, pixel centres at
// +0.5; clamped to the edge pixels.
glm::vec4 bilinear(const Image& image, double px, double py) {
    const double x = std::clamp(px - 0.5, 0.0, double(image.width - 1));
    const double y = std::clamp(py - 0.5, 0.0, double(image.height - 1));
    const int x0 = int(x), y0 = int(y);
    const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
    const float fx = float(x - x0), fy = float(y - y0);
    const glm::vec4 top = glm::mix(image.at(x0, y0), image.at(x1, y0), fx);
    const glm::vec4 bottom = glm::mix(image.at(x0, y1), image.at(x1, y1), fx);
    return glm::mix(top, bottom, fy);
}

} // namespace

Image resample_image(const Image& image, int width, int height) {
    if (image.width == width && image.height == height)
        return image;
    Image out(width, height);
    const double sx = double(image.width) / width, sy = double(image.height) / height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            out.at(x, y) = bilinear(image, (x + 0.5) * sx, (y + 0.5) * sy);
    return out;
}

Image reproject(const Image& last, const Camera& from, const Camera& to,
                const glm::vec4& background) {
    const int w = last.width, h = last.height;
    Image out(w, h, background);
    const glm::dvec3 normal = camera_basis(from).forward;
    const glm::dmat4 clip_from_world =
        projection_matrix(from, w, h, 0.01, 100.0) * view_matrix(from);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Ray ray = camera_ray(to, w, h, x + 0.5, y + 0.5);
            const double facing = glm::dot(ray.dir, normal);
            if (std::abs(facing) < 1e-9)
                continue;
            const double t = glm::dot(from.target - ray.origin, normal) / facing;
            if (t <= 0.0)
                continue;
            const glm::dvec4 clip = clip_from_world * glm::dvec4(ray.origin + t * ray.dir, 1.0);
            if (clip.w <= 0.0)
                continue;
            const double px = (clip.x / clip.w + 1.0) * 0.5 * w;
            const double py = (1.0 - clip.y / clip.w) * 0.5 * h;
            if (px < 0.0 || py < 0.0 || px > w || py > h)
                continue;
            out.at(x, y) = bilinear(last, px, py);
        }
    return out;
}

} // namespace volfuse
