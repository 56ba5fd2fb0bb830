// PNG reading and writing through libpng.
//
// Reading accepts every PNG colour type and bit depth (gray, gray+alpha, RGB, RGBA, palette;
// 1 to 16 bits) by asking libpng to expand to RGBA at 8 or 16 bits; values become floats in
// [0, 1] exactly as stored (no gamma or colour-profile conversion). Writing produces 8-bit RGBA
// into a temporary file beside the target and renames it over the target, so a failure leaves
// no file behind. libpng reports errors through a callback that must not return: ours throws
// InputError, which unwinds through libpng's C frames (built with unwind tables on every Debian
// architecture, the same approach png++ takes); RAII guards free libpng's structs.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <png.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <volfuse/error.hpp>
#include <volfuse/image.hpp>

namespace volfuse {

namespace {

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
    const auto* file = static_cast<const std::string*>(png_get_error_ptr(png));
    throw InputError(*file, std::string("invalid PNG: ") + message);
}

void on_png_warning(png_structp, png_const_charp) {
    // Warnings (unknown chunks, colour-profile remarks) do not change the pixels we read.
}

std::string errno_text() {
    return std::strerror(errno);
}

// Owns a FILE*; closes it unless released.
struct FileGuard {
    std::FILE* file = nullptr;
    ~FileGuard() {
        if (file)
            std::fclose(file);
    }
};

struct PngReadGuard {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReadGuard() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct PngWriteGuard {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWriteGuard() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// 8-bit channel value for a float: clamped to [0, 1], rounded; NaN becomes 0.
png_byte to_byte(float v) {
    if (!(v > 0.0f))
        return 0;
    return png_byte(std::lround(std::min(v, 1.0f) * 255.0f));
}

void encode_png(std::FILE* file, const std::string& name, const Image& image) {
    PngWriteGuard guard;
    guard.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&name),
                                        on_png_error, on_png_warning);
    if (!guard.png)
        throw InputError(name, "libpng: cannot create a write struct");
    guard.info = png_create_info_struct(guard.png);
    if (!guard.info)
        throw InputError(name, "libpng: cannot create an info struct");
    png_init_io(guard.png, file);
    png_set_IHDR(guard.png, guard.info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(guard.png, guard.info);
    std::vector<png_byte> row(std::size_t(image.width) * 4);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4& p = image.at(x, y);
            for (int c = 0; c < 4; ++c)
                row[std::size_t(x) * 4 + std::size_t(c)] = to_byte(p[c]);
        }
        png_write_row(guard.png, row.data());
    }
    png_write_end(guard.png, nullptr);
}

// Writes the PNG to `fd` (a new, empty file) and closes it, also on failure.
void write_png_to_fd(int fd, const std::string& name, const Image& image) {
    ::fchmod(fd, 0644); // mkstemp makes 0600; an image is for everyone to read
    FileGuard out;
    out.file = ::fdopen(fd, "wb");
    if (!out.file) {
        ::close(fd);
        throw InputError(name, "cannot open a temporary file: " + errno_text());
    }
    encode_png(out.file, name, image);
    const bool write_failed = std::fflush(out.file) != 0 || std::ferror(out.file) != 0;
    std::FILE* file = out.file;
    out.file = nullptr;
    if (std::fclose(file) != 0 || write_failed)
        throw InputError(name, "cannot write: " + errno_text());
}

} // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
    const std::string name = path.string();
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
        throw InputError(name, "cannot write an empty or inconsistent image (" +
                                   std::to_string(image.width) + "x" +
                                   std::to_string(image.height) + ")");
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
    std::string temp_name = ".";
    temp_name += path.filename().string();
    temp_name += ".XXXXXX";
    std::string temp = (dir / temp_name).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0)
        throw InputError(name, "cannot create a file in " + dir.string() + ": " + errno_text());
    try {
        write_png_to_fd(fd, name, image);
        std::error_code ec;
        std::filesystem::rename(temp, path, ec);
        if (ec)
            throw InputError(name, "cannot rename " + temp + " into place: " + ec.message());
    } catch (...) {
        std::remove(temp.c_str());
        throw;
    }
}

Image read_png(const std::filesystem::path& path) {
    const std::string name = path.string();
    FileGuard in;
    in.file = std::fopen(name.c_str(), "rb");
    if (!in.file)
        throw InputError(name, "cannot open: " + errno_text());
    png_byte signature[8];
    if (std::fread(signature, 1, 8, in.file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
        throw InputError(name, "not a PNG file (bad signature)");

    PngReadGuard guard;
    guard.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&name),
                                       on_png_error, on_png_warning);
    if (!guard.png)
        throw InputError(name, "libpng: cannot create a read struct");
    guard.info = png_create_info_struct(guard.png);
    if (!guard.info)
        throw InputError(name, "libpng: cannot create an info struct");
    png_init_io(guard.png, in.file);
    png_set_sig_bytes(guard.png, 8);
    png_read_info(guard.png, guard.info);

    const png_uint_32 width = png_get_image_width(guard.png, guard.info);
    const png_uint_32 height = png_get_image_height(guard.png, guard.info);
    const int bit_depth = png_get_bit_depth(guard.png, guard.info);
    const int color_type = png_get_color_type(guard.png, guard.info);
    if (width > 16384 * 4 || height > 16384 * 4)
        throw InputError(name, "image too large (" + std::to_string(width) + "x" +
                                   std::to_string(height) + ")");

    // Expand everything to RGBA at 8 or 16 bits per channel.
    const bool has_trns = png_get_valid(guard.png, guard.info, PNG_INFO_tRNS) != 0;
    if (color_type == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(guard.png);
    if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8)
        png_set_expand_gray_1_2_4_to_8(guard.png);
    if (has_trns)
        png_set_tRNS_to_alpha(guard.png);
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(guard.png);
    if (!(color_type & PNG_COLOR_MASK_ALPHA) && !has_trns)
        png_set_add_alpha(guard.png, 0xffff, PNG_FILLER_AFTER);
    png_set_interlace_handling(guard.png);
    png_read_update_info(guard.png, guard.info);

    const int out_depth = png_get_bit_depth(guard.png, guard.info);
    const std::size_t channel_bytes = out_depth == 16 ? 2 : 1;
    const std::size_t row_bytes = png_get_rowbytes(guard.png, guard.info);
    if (png_get_channels(guard.png, guard.info) != 4 || row_bytes != width * 4 * channel_bytes)
        throw InputError(name, "libpng did not expand the image to RGBA");

    std::vector<png_byte> data(row_bytes * height);
    std::vector<png_bytep> rows(height);
    for (png_uint_32 y = 0; y < height; ++y)
        rows[y] = data.data() + std::size_t(y) * row_bytes;
    png_read_image(guard.png, rows.data());
    png_read_end(guard.png, nullptr);

    Image image(static_cast<int>(width), static_cast<int>(height));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            const std::size_t at = (i * 4 + std::size_t(c)) * channel_bytes;
            image.pixels[i][c] = channel_bytes == 2
                                     ? float((unsigned(data[at]) << 8) | data[at + 1]) / 65535.0f
                                     : float(data[at]) / 255.0f;
        }
    }
    return image;
}

} // namespace volfuse
