// Test helpers (see testing.hpp).
#include "testing.hpp"

#include <cstdlib>
#include <iostream>

namespace volfuse::testing {

std::filesystem::path data_path(const std::string& relative) {
    const char* dir = std::getenv("VOLFUSE_DATA_DIR");
    return std::filesystem::path(dir ? dir : "data") / relative;
}

std::filesystem::path output_dir() {
    const char* dir = std::getenv("VOLFUSE_TEST_OUTPUT");
    std::filesystem::path out(dir ? dir : "test-output");
    std::filesystem::create_directories(out);
    return out;
}

::testing::AssertionResult images_match(const std::string& name, const Image& actual,
                                        const Image& expected, const ImageTolerance& tolerance) {
    if (actual.width != expected.width || actual.height != expected.height)
        return ::testing::AssertionFailure()
               << name << ": size " << actual.width << "x" << actual.height << " vs "
               << expected.width << "x" << expected.height;
    const ImageDifference d = compare_images(actual, expected, tolerance.threshold);
    std::cout << "[image] " << name << ": PSNR " << d.psnr_db << " dB, RMSE " << d.rmse << ", max "
              << d.max_abs << ", share over " << tolerance.threshold << ": " << d.share_over
              << "\n";
    if (d.psnr_db >= tolerance.min_psnr_db && d.share_over <= tolerance.max_share_over)
        return ::testing::AssertionSuccess();
    const std::filesystem::path out = output_dir();
    write_png(out / (name + "-actual.png"), actual);
    write_png(out / (name + "-expected.png"), expected);
    write_png(out / (name + "-diff.png"), difference_image(actual, expected, 10.0));
    return ::testing::AssertionFailure()
           << name << ": PSNR " << d.psnr_db << " dB (need >= " << tolerance.min_psnr_db
           << "), share over " << tolerance.threshold << " = " << d.share_over << " (allowed "
           << tolerance.max_share_over << "); images in " << out;
}

} // namespace volfuse::testing
