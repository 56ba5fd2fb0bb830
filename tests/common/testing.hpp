// Test helpers: the fetched data folder, and image comparison against a reference
// with explicit tolerances that writes actual, expected and difference images on failure.
#pragma once

#include <filesystem>
#include <gtest/gtest.h>
#include <string>

#include <volfuse/image.hpp>

namespace volfuse::testing {

// $VOLFUSE_DATA_DIR/relative (data/ of the source tree by default).
std::filesystem::path data_path(const std::string& relative);
// $VOLFUSE_TEST_OUTPUT (created on demand), where failing image tests write their images.
std::filesystem::path output_dir();

// Skips the current test with a message naming scripts/fetch-data when `path` is absent.
#define VOLFUSE_REQUIRE_DATA(path)                                                                 \
    do {                                                                                           \
        if (!std::filesystem::exists(path))                                                        \
            GTEST_SKIP() << "missing " << (path) << ": run scripts/fetch-data";                    \
    } while (0)

struct ImageTolerance {
    double min_psnr_db;    // whole-image PSNR over RGB must be at least this
    double max_share_over; // share of pixels whose error exceeds `threshold` must be at most this
    double threshold;      // absolute per-channel error counted by max_share_over
};

// Compares and, on failure, writes NAME-actual.png, NAME-expected.png and NAME-diff.png
// (difference scaled x10) to output_dir(). Prints the measured figures either way.
::testing::AssertionResult images_match(const std::string& name, const Image& actual,
                                        const Image& expected, const ImageTolerance& tolerance);

} // namespace volfuse::testing
