// Image construction and the measures that compare two images (RMSE, PSNR, share of pixels over a
// threshold) plus the scaled difference image. Only RGB enters the measures; alpha is ignored
// because every Image handed to these has the background composited under it already.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <volfuse/image.hpp>

namespace volfuse {

Image::Image(int w, int h, glm::vec4 fill)
    : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), fill) {
    if (w < 0 || h < 0)
        throw std::invalid_argument("Image: negative size " + std::to_string(w) + "x" +
                                    std::to_string(h));
}

namespace {

void require_same_size(const Image& a, const Image& b, const char* function) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument(std::string(function) + ": image sizes differ (" +
                                    std::to_string(a.width) + "x" + std::to_string(a.height) +
                                    " vs " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height) + ")");
}

} // namespace

ImageDifference compare_images(const Image& a, const Image& b, double threshold) {
    require_same_size(a, b, "compare_images()");
    ImageDifference d;
    if (a.pixels.empty()) {
        d.psnr_db = std::numeric_limits<double>::infinity();
        return d;
    }
    double sum_sq = 0.0;
    std::size_t over = 0;
    for (std::size_t p = 0; p < a.pixels.size(); ++p) {
        double pixel_max = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double e = std::abs(double(a.pixels[p][c]) - double(b.pixels[p][c]));
            sum_sq += e * e;
            pixel_max = std::max(pixel_max, e);
        }
        d.max_abs = std::max(d.max_abs, pixel_max);
        if (pixel_max > threshold)
            ++over;
    }
    d.rmse = std::sqrt(sum_sq / (3.0 * double(a.pixels.size())));
    d.psnr_db =
        d.rmse > 0.0 ? 20.0 * std::log10(1.0 / d.rmse) : std::numeric_limits<double>::infinity();
    d.share_over = double(over) / double(a.pixels.size());
    return d;
}

Image difference_image(const Image& a, const Image& b, double scale) {
    require_same_size(a, b, "difference_image()");
    Image out(a.width, a.height);
    for (std::size_t p = 0; p < a.pixels.size(); ++p) {
        const glm::vec3 e = glm::abs(glm::vec3(a.pixels[p]) - glm::vec3(b.pixels[p]));
        out.pixels[p] = glm::vec4(e * float(scale), 1.0f);
    }
    return out;
}

} // namespace volfuse
