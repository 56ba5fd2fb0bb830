// The structural DICOM check of dicom_structure.hpp (PS3.5 §7: element headers, explicit and
// implicit VR, sequences and items of defined or undefined length, encapsulated pixel data).
// Positions are byte offsets into the file; every read is preceded by a bounds check.
#include "dicom_structure.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmVR.h>
#include <string_view>
#include <vector>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io/inflate_stream.hpp"
#include "io/raw_data.hpp"

namespace volfuse::io {
namespace {

constexpr int kMaxDepth = 32;
constexpr std::size_t kOpen = std::size_t(-1); // "until a delimiter" instead of an end offset
constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;
constexpr std::uint32_t kItem = 0xFFFEE000u;
constexpr std::uint32_t kItemEnd = 0xFFFEE00Du;
constexpr std::uint32_t kSequenceEnd = 0xFFFEE0DDu;
constexpr std::uint32_t kPixelData = 0x7FE00010u;
constexpr std::uint32_t kSeriesUid = 0x0020000Eu;
// Groups whose elements GDCM's image reader reads through gdcm::Attribute<> (Walker::typed_vr):
// identification, acquisition, geometry, image pixel description and RT dose.
constexpr std::array<std::uint16_t, 5> kTypedGroups{0x0008, 0x0018, 0x0020, 0x0028, 0x3004};

constexpr std::string_view kImplicitLittle = "1.2.840.10008.1.2";
constexpr std::string_view kExplicitBig = "1.2.840.10008.1.2.2";
constexpr std::string_view kDeflated = "1.2.840.10008.1.2.1.99";
constexpr std::string_view kRle = "1.2.840.10008.1.2.5";

struct Encoding {
    bool explicit_vr = true;
    bool little = true;
};

bool known_vr(std::string_view vr) {
    static constexpr std::array<std::string_view, 34> kVrs{
        "AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS", "LO", "LT",
        "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ", "SS", "ST",
        "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV"};
    return std::find(kVrs.begin(), kVrs.end(), vr) != kVrs.end();
}

// VRs whose explicit header has two reserved bytes and a 32-bit length.
bool long_vr(std::string_view vr) {
    static constexpr std::array<std::string_view, 13> kLong{
        "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
    return std::find(kLong.begin(), kLong.end(), vr) != kLong.end();
}

std::string tag_text(std::uint32_t tag) {
    char text[16];
    std::snprintf(text, sizeof text, "(%04X,%04X)", unsigned(tag >> 16), unsigned(tag & 0xFFFF));
    return text;
}

std::string tag_text(std::uint16_t group, std::uint16_t element) {
    return tag_text(std::uint32_t(group) << 16 | element);
}

std::string trimmed_text(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t length) {
    std::string_view text(reinterpret_cast<const char*>(bytes.data() + at), length);
    while (!text.empty() && (text.back() == '\0' || text.back() == ' '))
        text.remove_suffix(1);
    return std::string(text);
}

struct Header {
    std::uint32_t tag = 0;
    std::string_view vr; // empty in implicit VR and for item tags
    std::uint32_t length = 0;
    std::size_t value = 0; // offset of the value
};

class Walker {
public:
    Walker(std::span<const std::uint8_t> bytes, const std::string& where, std::string& series_uid)
        : bytes_(bytes), where_(where), series_uid_(series_uid) {}

    [[noreturn]] void fail(std::size_t pos, const std::string& what) const {
        throw InputError(where_, "not a well-formed DICOM file: " + what + " (at byte " +
                                     std::to_string(pos) + ")");
    }
    std::size_t size() const { return bytes_.size(); }

    std::uint16_t u16(std::size_t at, bool little) const {
        return little ? std::uint16_t(bytes_[at] | bytes_[at + 1] << 8)
                      : std::uint16_t(bytes_[at] << 8 | bytes_[at + 1]);
    }
    std::uint32_t u32(std::size_t at, bool little) const {
        return little ? std::uint32_t(u16(at, true)) | std::uint32_t(u16(at + 2, true)) << 16
                      : std::uint32_t(u16(at, false)) << 16 | std::uint32_t(u16(at + 2, false));
    }

    // Whether the two bytes at `at` (which the caller checked exist) spell a VR.
    bool vr_at(std::size_t at) const {
        return known_vr(std::string_view(reinterpret_cast<const char*>(bytes_.data() + at), 2));
    }

    Header header(std::size_t pos, const Encoding& enc) const {
        if (size() - pos < 8)
            fail(pos, "the file ends inside an element header");
        Header h;
        h.tag = std::uint32_t(u16(pos, enc.little)) << 16 | u16(pos + 2, enc.little);
        if (h.tag >> 16 == 0xFFFE || !enc.explicit_vr) {
            h.length = u32(pos + 4, enc.little);
            h.value = pos + 8;
            return h;
        }
        h.vr = std::string_view(reinterpret_cast<const char*>(bytes_.data() + pos + 4), 2);
        if (!known_vr(h.vr))
            fail(pos, "element " + tag_text(h.tag) + " has an unknown VR");
        if (long_vr(h.vr)) {
            if (size() - pos < 12)
                fail(pos, "the file ends inside an element header");
            h.length = u32(pos + 8, enc.little);
            h.value = pos + 12;
        } else {
            h.length = u16(pos + 6, enc.little);
            h.value = pos + 8;
        }
        return h;
    }

    // Checks that a defined-length value fits before `end` (kOpen: the end of the file).
    void fits(std::size_t pos, const Header& h, std::size_t end) const {
        const std::size_t limit = end == kOpen ? size() : end;
        if (h.value > limit || h.length > limit - h.value)
            fail(pos, "element " + tag_text(h.tag) + " announces " + std::to_string(h.length) +
                          " bytes, " + std::to_string(h.value > limit ? 0 : limit - h.value) +
                          " remain");
    }

    // GDCM's image reader takes the image's attributes through its typed gdcm::Attribute<>,
    // which asserts (aborts) when the element's VR does not overlap its dictionary VR (Columns
    // written as OB; found by fuzz_dicom). Top-level explicit-VR elements of the image's groups
    // (kTypedGroups) are checked the same way: UN, or a VR the dictionary allows.
    void typed_vr(std::size_t pos, const Header& h) const {
        const std::uint16_t group = std::uint16_t(h.tag >> 16);
        if (h.vr.empty() ||
            std::find(kTypedGroups.begin(), kTypedGroups.end(), group) == kTypedGroups.end())
            return;
        const gdcm::VR expected = gdcm::Global::GetInstance()
                                      .GetDicts()
                                      .GetDictEntry(gdcm::Tag(group, std::uint16_t(h.tag)))
                                      .GetVR();
        if (expected == gdcm::VR::INVALID || expected == gdcm::VR::VR_END)
            return; // not in the dictionary: GDCM reads it as bytes, if at all
        const gdcm::VR found(gdcm::VR::GetVRType(std::string(h.vr).c_str()));
        if (!expected.Compatible(found))
            fail(pos, "element " + tag_text(h.tag) + " has VR " + std::string(h.vr) +
                          ", the DICOM dictionary gives " +
                          gdcm::VR::GetVRString(gdcm::VR::VRType(expected)));
    }

    // Pixel data is a value, never a sequence, and encapsulated (undefined length) only in
    // explicit VR as OB, OW or UN (PS3.5 A.4): GDCM asserts (aborts) otherwise (pixel data
    // written as SQ; found by fuzz_dicom).
    void pixel_data_header(std::size_t pos, const Header& h, const Encoding& enc) const {
        if (h.vr == "SQ")
            fail(pos, "pixel data (7FE0,0010) with VR SQ");
        if (h.length != kUndefined)
            return;
        if (!enc.explicit_vr)
            fail(pos, "encapsulated pixel data (7FE0,0010) in an implicit VR data set");
        if (h.vr != "OB" && h.vr != "OW" && h.vr != "UN")
            fail(pos, "encapsulated pixel data (7FE0,0010) with VR " + std::string(h.vr) +
                          " (expected OB, OW or UN)");
    }

    // Item and sequence delimiters have length 0 (PS3.5 7.5). GDCM reads the length of the one
    // that ends encapsulated pixel data as a fragment's and allocates it (368 MB for a 3 KB
    // JPEG 2000 file whose last byte was changed; found by fuzz_dicom).
    void delimiter(std::size_t pos, const Header& h) const {
        if (h.length != 0)
            fail(pos, "the delimiter " + tag_text(h.tag) + " has length " +
                          std::to_string(h.length) + " (expected 0)");
    }

    bool zeros_from(std::size_t pos) const {
        return std::all_of(bytes_.begin() + std::ptrdiff_t(pos), bytes_.end(),
                           [](std::uint8_t b) { return b == 0; });
    }

    // Elements from `pos` to `end`, or to an item delimiter when `end` is kOpen (the top level
    // passes the file size, and stops early before trailing zero bytes). Returns the offset
    // after the last element or the delimiter.
    std::size_t dataset(std::size_t pos, std::size_t end, const Encoding& enc, int depth,
                        bool top) const {
        if (depth > kMaxDepth)
            fail(pos, "sequences nested deeper than " + std::to_string(kMaxDepth));
        while (true) {
            if (pos == end)
                return pos;
            if (top && elements_ > 0 && zeros_from(pos))
                return pos;
            if (end == kOpen && pos == size())
                fail(pos, "the file ends inside an item");
            const Header h = header(pos, enc);
            if (h.tag == kItemEnd) {
                if (end != kOpen)
                    fail(pos, "an item delimiter inside an item of defined length");
                delimiter(pos, h);
                return h.value;
            }
            if (h.tag >> 16 == 0xFFFE)
                fail(pos, tag_text(h.tag) + " outside a sequence");
            const bool un_sequence = h.vr == "UN" && h.length == kUndefined;
            const bool sequence =
                h.vr == "SQ" || un_sequence ||
                (!enc.explicit_vr && h.length == kUndefined && h.tag != kPixelData);
            // An undefined-length UN holds a sequence encoded in implicit VR little endian.
            const Encoding inner = un_sequence ? Encoding{false, true} : enc;
            if (h.tag == kPixelData)
                pixel_data_header(pos, h, enc);
            if (h.length == kUndefined) {
                if (h.tag == kPixelData)
                    pos = fragments(h.value, enc, top);
                else if (sequence)
                    pos = items(h.value, kOpen, inner, depth + 1);
                else
                    fail(pos, "element " + tag_text(h.tag) + " has an undefined length");
                if (end != kOpen && pos > end)
                    fail(pos, "a sequence runs past the end of its item");
                continue;
            }
            fits(pos, h, end);
            if (top)
                typed_vr(pos, h);
            if (sequence)
                items(h.value, h.value + h.length, inner, depth + 1);
            if (top && h.tag == kSeriesUid)
                series_uid_ = trimmed_text(bytes_, h.value, h.length);
            if (top && h.tag == kPixelData)
                pixel_data_length_ = h.length;
            pos = h.value + h.length;
            ++elements_;
        }
    }
    std::size_t elements() const { return elements_; }

    // The items of a sequence, from `pos` to `end` or to a sequence delimiter (kOpen).
    std::size_t items(std::size_t pos, std::size_t end, const Encoding& enc, int depth) const {
        while (true) {
            if (pos == end)
                return pos;
            const Header h = header(pos, Encoding{false, enc.little}); // items carry no VR
            if (h.tag == kSequenceEnd) {
                if (end != kOpen)
                    fail(pos, "a sequence delimiter inside a sequence of defined length");
                delimiter(pos, h);
                return h.value;
            }
            if (h.tag != kItem)
                fail(pos, "expected an item (FFFE,E000) in a sequence, found " + tag_text(h.tag));
            if (h.length == kUndefined) {
                pos = dataset(h.value, kOpen, enc, depth, false);
            } else {
                fits(pos, h, end);
                dataset(h.value, h.value + h.length, enc, depth, false);
                pos = h.value + h.length;
            }
            if (end != kOpen && pos > end)
                fail(pos, "an item runs past the end of its sequence");
        }
    }

    // Encapsulated pixel data: an offset table item and fragment items, then a delimiter.
    // `top`: the image's own pixel data, whose fragments are recorded in `fragments_`.
    std::size_t fragments(std::size_t pos, const Encoding& enc, bool top) const {
        for (std::size_t item = 0;; ++item) {
            const Header h = header(pos, Encoding{false, enc.little});
            if (h.tag == kSequenceEnd) {
                delimiter(pos, h);
                return h.value;
            }
            if (h.tag != kItem || h.length == kUndefined)
                fail(pos, "expected a pixel data fragment (FFFE,E000) of defined length");
            fits(pos, h, kOpen);
            if (rle_ && item > 0)
                rle_header(pos, h);
            if (top && item > 0)
                fragments_.push_back({h.value, h.length});
            pos = h.value + h.length;
        }
    }

    // GDCM's RLE decoder trusts the 64-byte header of each frame (PS3.5 G.5): 1 to 15 segments
    // whose offsets start at 64, increase, stay inside the fragment, and are 0 past the count.
    void rle_header(std::size_t pos, const Header& h) const {
        if (h.length < 64)
            fail(pos, "an RLE fragment shorter than its 64-byte header");
        const std::uint32_t segments = u32(h.value, true);
        if (segments < 1 || segments > 15)
            fail(pos, "an RLE header with " + std::to_string(segments) + " segments (1 to 15)");
        std::uint32_t previous = 0;
        for (std::uint32_t i = 0; i < 15; ++i) {
            const std::uint32_t offset = u32(h.value + 4 + 4 * std::size_t(i), true);
            const bool ok = i >= segments
                                ? offset == 0
                                : (i == 0 ? offset == 64 : offset > previous) && offset < h.length;
            if (!ok)
                fail(pos, "an RLE header with a bad offset for segment " + std::to_string(i));
            previous = offset;
        }
    }

    void set_rle(bool rle) { rle_ = rle; }
    std::vector<DicomFragment> take_pixel_fragments() { return std::move(fragments_); }
    std::optional<std::size_t> pixel_data_length() const { return pixel_data_length_; }

private:
    std::span<const std::uint8_t> bytes_;
    const std::string& where_;
    std::string& series_uid_; // set when the top level passes (0020,000E)
    bool rle_ = false;        // the transfer syntax is RLE Lossless: check each frame's RLE header
    mutable std::size_t elements_ = 0; // top-level and nested elements with a defined length seen
    mutable std::vector<DicomFragment> fragments_; // of the top-level pixel data, in file order
    mutable std::optional<std::size_t> pixel_data_length_; // of the top-level native pixel data
};

// The encoding of a data set without file meta information (no "DICM", no group 0002), as
// GDCM 3.0 guesses it from the first element (FileMetaInformation::ReadCompat): the tag read
// little endian, then whether the next two bytes are a VR. GDCM reads the whole data set in
// that encoding, and falls back to mixed readers that abort on files that break it (a data set
// that passed as explicit big endian but whose first tag reads (0008,0005) little endian, found
// by fuzz_dicom), so only that encoding is walked.
Encoding encoding_gdcm_guesses(const Walker& w, std::size_t pos) {
    if (w.size() - pos < 8)
        w.fail(pos, "the file ends inside an element header");
    const std::uint16_t group = w.u16(pos, true), element = w.u16(pos + 2, true);
    const bool vr = w.vr_at(pos + 4);
    if (group == 0x0008)
        return Encoding{vr, true};
    if (group == 0x0800) {
        if (!vr)
            w.fail(pos, "no file meta information, and the data set is implicit VR big endian "
                        "(ACR-NEMA), which is not supported");
        return Encoding{true, false};
    }
    if (element == 0x0010) // GDCM releases disagree here: implicit VR, or by the VR test
        w.fail(pos, "no file meta information, and the first element (" + tag_text(group, element) +
                        ") does not tell explicit from implicit VR");
    if (!vr)
        w.fail(pos, "no file meta information, and the first element (" + tag_text(group, element) +
                        ") has no VR: the encoding cannot be told");
    return Encoding{true, !(group > 0xFF || element > 0xFF)};
}

// The data set of a Deflated Explicit VR Little Endian file (PS3.5 A.5): raw deflate from
// just after the file meta information to the end of the stream, inflated up to
// max_input_bytes(), in pieces as they come out (so a lying stream takes little).
std::vector<std::uint8_t> inflate_data_set(std::span<const std::uint8_t> deflated,
                                           const std::string& where) {
    InflateStream stream(deflated, where, InflateFormat::RawDeflate);
    const std::size_t limit = std::size_t(max_input_bytes());
    std::vector<std::uint8_t> out;
    constexpr std::size_t kPiece = std::size_t(1) << 20;
    while (!stream.finished()) {
        if (stream.truncated())
            throw InputError(where, "not a well-formed DICOM file: the deflated data set ends "
                                    "before its end-of-stream marker (a truncated file?)");
        if (out.size() >= limit)
            throw InputError(where,
                             "the deflated data set inflates to more than " + input_limit_text());
        const std::size_t at = out.size();
        out.resize(at + std::min(kPiece, limit - at));
        out.resize(at + stream.read(std::span(out).subspan(at)));
    }
    return out;
}

} // namespace

DicomStructure inspect_dicom_structure(std::span<const std::uint8_t> bytes,
                                       const std::string& where) {
    DicomStructure structure;
    try {
        std::size_t pos = 0;
        if (bytes.size() >= 132 && std::equal(bytes.begin() + 128, bytes.begin() + 132, "DICM")) {
            structure.has_magic = true;
            pos = 132;
        }
        const Walker meta(bytes, where, structure.series_uid);
        // File meta information: group 0002, always explicit VR little endian.
        std::size_t meta_elements = 0;
        while (bytes.size() - pos >= 4 && meta.u16(pos, true) == 0x0002) {
            const Header h = meta.header(pos, Encoding{});
            if (h.length == kUndefined)
                meta.fail(pos, "a meta element of undefined length");
            // GDCM asserts (aborts) on a sequence in the meta information (found by fuzz_dicom).
            if (h.vr == "SQ")
                meta.fail(pos, "meta element " + tag_text(h.tag) +
                                   " is a sequence (SQ); group 0002 holds none");
            meta.fits(pos, h, kOpen);
            if (h.tag == 0x00020010u)
                structure.transfer_syntax = trimmed_text(bytes, h.value, h.length);
            pos = h.value + h.length;
            ++meta_elements;
        }
        if (structure.has_magic && meta_elements == 0)
            meta.fail(pos, "no file meta information after 'DICM'");
        if (structure.transfer_syntax == kDeflated) {
            // GDCM inflates the data set and then trusts every length in it as it would in any
            // file (a 5 KB deflated file made it allocate 1.9 GB): walk the inflated data set.
            const std::vector<std::uint8_t> inflated = inflate_data_set(bytes.subspan(pos), where);
            std::string uid;
            const std::string inflated_where = where + " (its inflated data set)";
            const Walker walk(inflated, inflated_where, uid);
            walk.dataset(0, inflated.size(), Encoding{}, 0, true);
            if (walk.elements() == 0)
                walk.fail(0, "no data elements");
            structure.series_uid = uid;
            structure.pixel_data_length = walk.pixel_data_length();
            structure.content_end = bytes.size(); // GDCM inflates the whole rest
            return structure;
        }

        // The declared encoding only (a file that breaks its own transfer syntax sends GDCM astray:
        // pydicom's SC_rgb_jpeg.dcm made it allocate 1.3 GB for 4 KB); without a meta header,
        // the one GDCM will guess; with a meta header that names none, each in turn.
        // (A file with the magic has meta information: checked above.)
        const bool guessed = meta_elements == 0;
        const Encoding declared =
            guessed                                        ? encoding_gdcm_guesses(meta, pos)
            : structure.transfer_syntax == kImplicitLittle ? Encoding{false, true}
            : structure.transfer_syntax == kExplicitBig    ? Encoding{true, false}
                                                           : Encoding{true, true};
        const std::array<Encoding, 3> all{Encoding{true, true}, Encoding{false, true},
                                          Encoding{true, false}};
        std::string first_problem;
        for (int attempt = -1; attempt < int(all.size()); ++attempt) {
            const Encoding enc = attempt < 0 ? declared : all[std::size_t(attempt)];
            if (attempt >= 0 &&
                (!structure.transfer_syntax.empty() || guessed ||
                 (enc.explicit_vr == declared.explicit_vr && enc.little == declared.little)))
                continue;
            std::string uid;
            Walker walk(bytes, where, uid);
            walk.set_rle(structure.transfer_syntax == kRle);
            try {
                structure.content_end = walk.dataset(pos, bytes.size(), enc, 0, true);
                if (walk.elements() == 0)
                    walk.fail(pos, "no data elements");
                structure.series_uid = uid;
                structure.fragments = walk.take_pixel_fragments();
                structure.pixel_data_length = walk.pixel_data_length();
                return structure;
            } catch (const InputError& e) {
                if (first_problem.empty()) {
                    first_problem = e.what();
                    structure.series_uid = uid;
                }
            }
        }
        structure.problem = first_problem;
    } catch (const InputError& e) {
        structure.problem = e.what();
    }
    return structure;
}

} // namespace volfuse::io
