// A float RGBA image and the measures that compare two of them.
// Pixels are row-major with row 0 at the top; colour is linear, not premultiplied
// after the background has been composited under, in [0, 1] (values may exceed 1
// before writing; PNG writing clamps).
#pragma once

#include <cstddef>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

namespace volfuse {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels; // width * height, row 0 at the top

    Image() = default;
    Image(int w, int h, glm::vec4 fill = glm::vec4(0.0f));
    glm::vec4& at(int x, int y) {
        return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
    const glm::vec4& at(int x, int y) const {
        return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
};

struct ImageDifference {
    double rmse = 0.0;    // over the RGB channels, values in [0, 1]
    double psnr_db = 0.0; // 20 log10(1 / rmse); +inf when identical
    double max_abs = 0.0; // largest absolute channel difference
    double share_over =
        0.0; // share of pixels with any RGB channel differing by more than threshold
};

// Throws std::invalid_argument when the sizes differ.
ImageDifference compare_images(const Image& a, const Image& b, double threshold = 1.0 / 255.0);

// |a - b| per channel times `scale`, alpha 1 (the thesis' Figure 4.9 difference images).
Image difference_image(const Image& a, const Image& b, double scale);

// PNG, 8 bits per channel RGBA, sRGB-unaware (values written as they are, clamped, rounded).
// write_png writes to a temporary file beside `path` and renames it, so no half-written file is
// left; both throw InputError naming the file.
void write_png(const std::filesystem::path& path, const Image& image);
Image read_png(const std::filesystem::path& path);

} // namespace volfuse
