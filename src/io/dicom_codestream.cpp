// Codestream headers of encapsulated pixel data (dicom_codestream.hpp): ITU-T T.81 B.2 (JPEG
// markers and frame header), T.87 (JPEG-LS SOF55), T.800 A.5.1 (JPEG 2000 SIZ) and I.4 (JP2
// boxes). Every read is bounds-checked.
#include "dicom_codestream.hpp"

#include <algorithm>
#include <array>

#include <volfuse/error.hpp>

namespace volfuse::io {
namespace {

constexpr std::uint64_t kMaxTiles = 65535; // Isot, the tile index, is 16 bits (T.800 A.4.2)

class Cursor {
public:
    Cursor(std::span<const std::uint8_t> bytes, const std::string& where, const char* kind)
        : bytes_(bytes), where_(where), kind_(kind) {}
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(where_, std::string("pixel data: the ") + kind_ + " header " + what);
    }
    void need(std::size_t n) const {
        if (bytes_.size() - at_ < n)
            fail("is cut short (at byte " + std::to_string(at_) + " of its fragment)");
    }
    std::uint8_t u8() {
        need(1);
        return bytes_[at_++];
    }
    std::uint16_t u16() {
        need(2);
        const std::uint16_t v = std::uint16_t(bytes_[at_] << 8 | bytes_[at_ + 1]);
        at_ += 2;
        return v;
    }
    std::uint32_t u32() {
        const std::uint32_t high = u16();
        return high << 16 | u16();
    }
    void skip(std::size_t n) {
        need(n);
        at_ += n;
    }
    std::size_t at() const { return at_; }
    std::size_t left() const { return bytes_.size() - at_; }

private:
    std::span<const std::uint8_t> bytes_;
    const std::string& where_;
    const char* kind_;
    std::size_t at_ = 0;
};

bool starts_with(std::span<const std::uint8_t> bytes, std::initializer_list<std::uint8_t> magic) {
    return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin());
}

// JPEG and JPEG-LS: markers after SOI up to the first frame header (SOF0-SOF15 but DHT, JPG,
// DAC; SOF55 for JPEG-LS); a scan (SOS) before it is an error.
CodestreamImage jpeg_image(std::span<const std::uint8_t> bytes, const std::string& where) {
    Cursor c(bytes, where, "JPEG");
    c.skip(2); // SOI
    while (true) {
        if (c.u8() != 0xFF)
            c.fail("has no marker where one is expected (at byte " + std::to_string(c.at() - 1) +
                   ")");
        std::uint8_t marker = c.u8();
        while (marker == 0xFF) // fill bytes
            marker = c.u8();
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7))
            continue; // TEM, RSTn: no length
        if (marker == 0xDA || marker == 0xD9)
            c.fail("has no frame header (SOF) before its first scan");
        const std::uint16_t length = c.u16();
        if (length < 2)
            c.fail("has a segment shorter than its length field");
        const bool sof = (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
                          marker != 0xCC) ||
                         marker == 0xF7;
        if (!sof) {
            c.skip(length - 2u);
            continue;
        }
        CodestreamImage image;
        image.kind = marker == 0xF7 ? "JPEG-LS" : "JPEG";
        c.u8(); // sample precision
        image.rows = c.u16();
        image.columns = c.u16();
        image.components = c.u8();
        return image;
    }
}

// JPEG 2000 codestream: SOC, then SIZ.
CodestreamImage j2k_image(std::span<const std::uint8_t> bytes, const std::string& where) {
    Cursor c(bytes, where, "JPEG 2000");
    c.skip(2); // SOC
    if (c.u16() != 0xFF51)
        c.fail("does not begin with SIZ after SOC");
    c.u16(); // Lsiz
    c.u16(); // Rsiz
    const std::uint32_t x = c.u32(), y = c.u32(), x0 = c.u32(), y0 = c.u32();
    const std::uint32_t tile_x = c.u32(), tile_y = c.u32(), tile_x0 = c.u32(), tile_y0 = c.u32();
    CodestreamImage image;
    image.kind = "JPEG 2000";
    image.components = c.u16();
    if (x <= x0 || y <= y0 || tile_x == 0 || tile_y == 0 || tile_x0 > x0 || tile_y0 > y0 ||
        std::uint64_t(tile_x0) + tile_x <= x0 || std::uint64_t(tile_y0) + tile_y <= y0)
        c.fail("has an empty image or a tile grid that misses it (SIZ)");
    image.columns = x - x0;
    image.rows = y - y0;
    image.tiles = ((std::uint64_t(x) - tile_x0 + tile_x - 1) / tile_x) *
                  ((std::uint64_t(y) - tile_y0 + tile_y - 1) / tile_y);
    for (std::uint32_t i = 0; i < image.components; ++i) {
        c.u8(); // Ssiz
        if (c.u8() != 1 || c.u8() != 1)
            c.fail("subsamples component " + std::to_string(i) + " (XRsiz, YRsiz not 1)");
    }
    return image;
}

// JP2: the signature box, then boxes up to the contiguous codestream box (jp2c).
CodestreamImage jp2_image(std::span<const std::uint8_t> bytes, const std::string& where) {
    Cursor c(bytes, where, "JP2");
    while (true) {
        const std::size_t start = c.at();
        std::uint64_t length = c.u32();
        const std::uint32_t type = c.u32();
        std::size_t header = 8;
        if (length == 1) {
            length = std::uint64_t(c.u32()) << 32 | c.u32();
            header = 16;
        } else if (length == 0) {
            length = bytes.size() - start; // the last box: to the end
        }
        if (length < header || length - header > c.left())
            c.fail("has a box longer than its fragment (at byte " + std::to_string(start) + ")");
        if (type == 0x6A703263) // 'jp2c'
            return j2k_image(bytes.subspan(c.at(), std::size_t(length - header)), where);
        c.skip(std::size_t(length - header));
    }
}

bool is_jpeg_family(const std::string& syntax) {
    static const std::array<const char*, 8> kSyntaxes{
        "1.2.840.10008.1.2.4.50", "1.2.840.10008.1.2.4.51", "1.2.840.10008.1.2.4.57",
        "1.2.840.10008.1.2.4.70", "1.2.840.10008.1.2.4.80", "1.2.840.10008.1.2.4.81",
        "1.2.840.10008.1.2.4.90", "1.2.840.10008.1.2.4.91"};
    return std::find(kSyntaxes.begin(), kSyntaxes.end(), syntax) != kSyntaxes.end();
}

} // namespace

std::optional<CodestreamImage> codestream_image(std::span<const std::uint8_t> fragment,
                                                const std::string& where) {
    if (starts_with(fragment, {0xFF, 0xD8}))
        return jpeg_image(fragment, where);
    if (starts_with(fragment, {0xFF, 0x4F}))
        return j2k_image(fragment, where);
    if (starts_with(fragment, {0x00, 0x00, 0x00, 0x0C, 'j', 'P', ' ', ' '}))
        return jp2_image(fragment, where);
    return std::nullopt;
}

void check_codestreams(std::span<const std::uint8_t> file,
                       const std::vector<DicomFragment>& fragments, const std::string& syntax,
                       unsigned rows, unsigned columns, const std::string& where) {
    const bool jpeg = is_jpeg_family(syntax);
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        const std::string name = "pixel data fragment " + std::to_string(i + 1);
        const std::optional<CodestreamImage> image =
            codestream_image(file.subspan(fragments[i].offset, fragments[i].length), where);
        if (!image) {
            if (jpeg && i == 0)
                throw InputError(where, name + " does not begin with a JPEG, JPEG-LS or JPEG " +
                                            "2000 header, as transfer syntax " + syntax + " needs");
            continue;
        }
        if (image->columns != columns || image->rows != rows || image->components != 1)
            throw InputError(
                where, name + ": its " + image->kind + " header describes " +
                           std::to_string(image->columns) + " x " + std::to_string(image->rows) +
                           " pixels of " + std::to_string(image->components) +
                           " component(s); the DICOM header says " + std::to_string(columns) +
                           " x " + std::to_string(rows) + " (Columns x Rows) of 1");
        if (image->tiles > kMaxTiles)
            throw InputError(where, name + ": its JPEG 2000 tile grid has " +
                                        std::to_string(image->tiles) + " tiles, more than " +
                                        std::to_string(kMaxTiles));
    }
}

} // namespace volfuse::io
