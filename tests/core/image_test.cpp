// Image measures (known answers), PNG reading of every colour type, the PNG round trip, and
// the atomic write; terminal_progress when stderr is not a terminal.
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <volfuse/error.hpp>
#include <volfuse/image.hpp>
#include <volfuse/progress.hpp>

#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::Image;

namespace {

// A fresh, empty directory for one test.
fs::path scratch_dir(const std::string& name) {
    fs::path dir = volfuse::testing::output_dir() / ("image_test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Writes raw samples with libpng's simplified API (independent of volfuse's writer).
void write_simple_png(const fs::path& path, png_uint_32 format, int w, int h, const void* data,
                      const void* colormap = nullptr, int colormap_entries = 0) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = png_uint_32(w);
    image.height = png_uint_32(h);
    image.format = format;
    image.colormap_entries = png_uint_32(colormap_entries);
    ASSERT_NE(png_image_write_to_file(&image, path.c_str(), 0, data, 0, colormap), 0)
        << image.message;
}

} // namespace

TEST(CompareImages, UniformOffsetGivesKnownRmseAndPsnr) {
    const Image a(4, 3, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    const Image b(4, 3, glm::vec4(0.3f, 0.3f, 0.3f, 0.0f)); // alpha is not compared
    const volfuse::ImageDifference d = volfuse::compare_images(a, b);
    EXPECT_NEAR(d.rmse, 0.1, 1e-6);
    EXPECT_NEAR(d.psnr_db, 20.0, 1e-4);
    EXPECT_NEAR(d.max_abs, 0.1, 1e-6);
    EXPECT_DOUBLE_EQ(d.share_over, 1.0);
}

TEST(CompareImages, OneChannelOfOnePixel) {
    const Image a(2, 2, glm::vec4(0.0f));
    Image b = a;
    b.at(1, 0).g = 0.5f;
    const volfuse::ImageDifference d = volfuse::compare_images(a, b, 0.25);
    // 12 channels, one of them off by 0.5: rmse = sqrt(0.25 / 12).
    EXPECT_NEAR(d.rmse, std::sqrt(0.25 / 12.0), 1e-9);
    EXPECT_NEAR(d.psnr_db, 20.0 * std::log10(1.0 / std::sqrt(0.25 / 12.0)), 1e-6); // 16.812 dB
    EXPECT_NEAR(d.max_abs, 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(d.share_over, 0.25);
    EXPECT_DOUBLE_EQ(volfuse::compare_images(a, b, 0.5).share_over, 0.0); // "more than" threshold
}

TEST(CompareImages, IdenticalImagesHaveInfinitePsnr) {
    const Image a(3, 3, glm::vec4(0.4f, 0.5f, 0.6f, 1.0f));
    const volfuse::ImageDifference d = volfuse::compare_images(a, a);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_TRUE(std::isinf(d.psnr_db) && d.psnr_db > 0);
    EXPECT_EQ(d.share_over, 0.0);
}

TEST(CompareImages, SizeMismatchThrows) {
    EXPECT_THROW(volfuse::compare_images(Image(2, 2), Image(2, 3)), std::invalid_argument);
    EXPECT_THROW(volfuse::difference_image(Image(2, 2), Image(3, 2), 1.0), std::invalid_argument);
}

TEST(DifferenceImage, ScalesAbsoluteDifferenceWithOpaqueAlpha) {
    Image a(1, 1, glm::vec4(0.5f, 0.2f, 0.0f, 0.3f));
    Image b(1, 1, glm::vec4(0.4f, 0.25f, 0.0f, 0.9f));
    const Image d = volfuse::difference_image(a, b, 10.0);
    EXPECT_NEAR(d.at(0, 0).r, 1.0f, 1e-5f);
    EXPECT_NEAR(d.at(0, 0).g, 0.5f, 1e-5f);
    EXPECT_EQ(d.at(0, 0).b, 0.0f);
    EXPECT_EQ(d.at(0, 0).a, 1.0f);
}

TEST(Png, RoundTripIsExactOnByteValuesAndClampsAndRounds) {
    const fs::path dir = scratch_dir("roundtrip");
    Image image(7, 5);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            image.at(x, y) = glm::vec4(float((x * 37 + y) % 256), float((y * 91 + 3) % 256),
                                       float((x * y * 13) % 256), float((200 + x) % 256)) /
                             255.0f;
    image.at(0, 0) = glm::vec4(1.5f, -0.25f, 0.5f / 255.0f + 0.001f, 0.4999f / 255.0f);
    volfuse::write_png(dir / "a.png", image);
    const Image back = volfuse::read_png(dir / "a.png");
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 5);
    EXPECT_EQ(back.at(0, 0), glm::vec4(1.0f, 0.0f, 1.0f / 255.0f, 0.0f)); // clamped and rounded
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (x != 0 || y != 0) {
                EXPECT_EQ(back.at(x, y), image.at(x, y)) << x << "," << y;
            }
    // Only the target is left in the directory (the temporary file was renamed).
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Png, Reads16BitGrayExactly) {
    const fs::path path = scratch_dir("gray16") / "g16.png";
    const std::uint16_t samples[6] = {0, 1, 257, 32768, 65534, 65535};
    write_simple_png(path, PNG_FORMAT_LINEAR_Y, 3, 2, samples);
    const Image image = volfuse::read_png(path);
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 2);
    for (int i = 0; i < 6; ++i) {
        const glm::vec4 p = image.at(i % 3, i / 3);
        EXPECT_FLOAT_EQ(p.r, float(samples[i]) / 65535.0f) << i;
        EXPECT_EQ(p.r, p.g);
        EXPECT_EQ(p.r, p.b);
        EXPECT_EQ(p.a, 1.0f);
    }
}

TEST(Png, Reads8BitGrayAlphaRgbAndPalette) {
    const fs::path dir = scratch_dir("types");
    const std::uint8_t ga[4] = {10, 20, 250, 128};
    write_simple_png(dir / "ga.png", PNG_FORMAT_GA, 2, 1, ga);
    const Image g = volfuse::read_png(dir / "ga.png");
    EXPECT_EQ(g.at(0, 0), glm::vec4(10, 10, 10, 20) / 255.0f);
    EXPECT_EQ(g.at(1, 0), glm::vec4(250, 250, 250, 128) / 255.0f);

    const std::uint8_t rgb[6] = {1, 2, 3, 200, 100, 50};
    write_simple_png(dir / "rgb.png", PNG_FORMAT_RGB, 1, 2, rgb);
    const Image c = volfuse::read_png(dir / "rgb.png");
    EXPECT_EQ(c.at(0, 0), glm::vec4(1, 2, 3, 255) / 255.0f);
    EXPECT_EQ(c.at(0, 1), glm::vec4(200, 100, 50, 255) / 255.0f);

    const std::uint8_t colormap[6] = {255, 0, 0, 0, 128, 255};
    const std::uint8_t indices[3] = {1, 0, 1};
    write_simple_png(dir / "pal.png", PNG_FORMAT_RGB_COLORMAP, 3, 1, indices, colormap, 2);
    const Image p = volfuse::read_png(dir / "pal.png");
    EXPECT_EQ(p.at(0, 0), glm::vec4(0, 128, 255, 255) / 255.0f);
    EXPECT_EQ(p.at(1, 0), glm::vec4(255, 0, 0, 255) / 255.0f);
}

TEST(Png, WriteIntoMissingDirectoryThrowsAndLeavesNothing) {
    const fs::path dir = scratch_dir("missing");
    const fs::path target = dir / "no-such-dir" / "out.png";
    try {
        volfuse::write_png(target, Image(2, 2));
        FAIL() << "expected InputError";
    } catch (const volfuse::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "no-such-dir"));
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Png, EmptyImageIsRefusedAndTheOldFileKept) {
    const fs::path dir = scratch_dir("empty");
    volfuse::write_png(dir / "keep.png", Image(1, 1, glm::vec4(1.0f)));
    EXPECT_THROW(volfuse::write_png(dir / "keep.png", Image()), volfuse::InputError);
    EXPECT_EQ(volfuse::read_png(dir / "keep.png").at(0, 0), glm::vec4(1.0f));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Png, BadFilesThrowInputErrorNamingTheFile) {
    const fs::path dir = scratch_dir("bad");
    EXPECT_THROW(volfuse::read_png(dir / "absent.png"), volfuse::InputError);
    std::ofstream(dir / "text.png") << "not a png at all";
    try {
        volfuse::read_png(dir / "text.png");
        FAIL() << "expected InputError";
    } catch (const volfuse::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("text.png"), std::string::npos) << e.what();
    }
    // A valid PNG cut short: libpng's error callback must surface as InputError.
    volfuse::write_png(dir / "whole.png", Image(64, 64, glm::vec4(0.5f)));
    const auto size = fs::file_size(dir / "whole.png");
    fs::copy_file(dir / "whole.png", dir / "cut.png");
    fs::resize_file(dir / "cut.png", size / 2);
    EXPECT_THROW(volfuse::read_png(dir / "cut.png"), volfuse::InputError);
}

TEST(Progress, TerminalProgressIsEmptyWhenStderrIsNotATerminal) {
    if (::isatty(STDERR_FILENO))
        GTEST_SKIP() << "stderr is a terminal";
    EXPECT_FALSE(bool(volfuse::terminal_progress("loading")));
}
