// DICOM header attributes through GDCM: gdcm::Reader::ReadUpToTag stops before the pixel data,
// gdcm::StringFilter turns each value (text or binary VR) into text, which is parsed here as
// backslash-separated numbers with every part checked.
#include "dicom_header.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <gdcmDataSet.h>
#include <gdcmReader.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>
#include <string_view>

#include <volfuse/error.hpp>

#include "dicom_structure.hpp"
#include "raw_data.hpp"
#include "span_stream.hpp"

namespace volfuse::io {
namespace {

struct TagInfo {
    gdcm::Tag tag;
    const char* name;
};

const TagInfo kSeriesUid{{0x0020, 0x000E}, "SeriesInstanceUID (0020,000E)"};
const TagInfo kRows{{0x0028, 0x0010}, "Rows (0028,0010)"};
const TagInfo kColumns{{0x0028, 0x0011}, "Columns (0028,0011)"};
const TagInfo kFrames{{0x0028, 0x0008}, "NumberOfFrames (0028,0008)"};
const TagInfo kPosition{{0x0020, 0x0032}, "ImagePositionPatient (0020,0032)"};
const TagInfo kOrientation{{0x0020, 0x0037}, "ImageOrientationPatient (0020,0037)"};
const TagInfo kPixelSpacing{{0x0028, 0x0030}, "PixelSpacing (0028,0030)"};
const TagInfo kSlope{{0x0028, 0x1053}, "RescaleSlope (0028,1053)"};
const TagInfo kIntercept{{0x0028, 0x1052}, "RescaleIntercept (0028,1052)"};
const TagInfo kThickness{{0x0018, 0x0050}, "SliceThickness (0018,0050)"};
const TagInfo kSpacingBetween{{0x0018, 0x0088}, "SpacingBetweenSlices (0018,0088)"};
const TagInfo kFrameOffsets{{0x3004, 0x000C}, "GridFrameOffsetVector (3004,000C)"};
const TagInfo kDoseScaling{{0x3004, 0x000E}, "DoseGridScaling (3004,000E)"};
const TagInfo kFrameIncrement{{0x0028, 0x0009}, "FrameIncrementPointer (0028,0009)"};
const TagInfo kSamples{{0x0028, 0x0002}, "SamplesPerPixel (0028,0002)"};
const TagInfo kPhotometric{{0x0028, 0x0004}, "PhotometricInterpretation (0028,0004)"};
const TagInfo kBitsAllocated{{0x0028, 0x0100}, "BitsAllocated (0028,0100)"};
const TagInfo kBitsStored{{0x0028, 0x0101}, "BitsStored (0028,0101)"};
const TagInfo kHighBit{{0x0028, 0x0102}, "HighBit (0028,0102)"};
const TagInfo kPixelRepresentation{{0x0028, 0x0103}, "PixelRepresentation (0028,0103)"};

std::string_view trimmed(std::string_view s) {
    const auto blank = [](char c) {
        return c == ' ' || c == '\0' || c == '\t' || c == '\r' || c == '\n';
    };
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && blank(s.back()))
        s.remove_suffix(1);
    return s;
}

class Attributes {
public:
    Attributes(const gdcm::File& file, const std::filesystem::path& path)
        : file_(file), where_(path.string()) {
        filter_.SetFile(file);
    }

    // The value as text, nullopt when absent or empty.
    std::optional<std::string> text(const TagInfo& info) const {
        const gdcm::DataSet& ds = file_.GetDataSet();
        if (!ds.FindDataElement(info.tag) || ds.GetDataElement(info.tag).IsEmpty())
            return {};
        const std::string value(trimmed(filter_.ToString(info.tag)));
        if (value.empty())
            return {};
        return value;
    }

    // All backslash-separated numbers; empty when absent. `count` 0 takes any number of them.
    std::vector<double> numbers(const TagInfo& info, std::size_t count) const {
        const std::optional<std::string> value = text(info);
        if (!value)
            return {};
        std::vector<double> out;
        std::string_view rest = *value;
        while (true) {
            const std::size_t cut = rest.find('\\');
            std::string_view part = trimmed(rest.substr(0, cut));
            if (!part.empty() && part.front() == '+')
                part.remove_prefix(1);
            double v = 0.0;
            const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), v);
            if (part.empty() || error != std::errc() || end != part.data() + part.size() ||
                !std::isfinite(v))
                fail(info,
                     "expected numbers separated by '\\', found '" + value->substr(0, 80) + "'");
            out.push_back(v);
            if (cut == std::string_view::npos)
                break;
            rest = rest.substr(cut + 1);
        }
        if (count != 0 && out.size() != count)
            fail(info, "expected " + std::to_string(count) + " numbers, found " +
                           std::to_string(out.size()));
        return out;
    }

    std::optional<double> number(const TagInfo& info) const {
        const std::vector<double> v = numbers(info, 1);
        if (v.empty())
            return {};
        return v[0];
    }

    unsigned count(const TagInfo& info, unsigned absent) const {
        const std::optional<double> v = number(info);
        if (!v)
            return absent;
        if (*v < 1 || *v > 1.0e9 || *v != std::floor(*v))
            fail(info, "expected a positive integer");
        return unsigned(*v);
    }

    template <std::size_t N> std::optional<std::array<double, N>> fixed(const TagInfo& info) const {
        const std::vector<double> v = numbers(info, N);
        if (v.empty())
            return {};
        std::array<double, N> out;
        std::copy(v.begin(), v.end(), out.begin());
        return out;
    }

    [[noreturn]] void fail(const TagInfo& info, const std::string& what) const {
        throw InputError(where_, std::string(info.name) + ": " + what);
    }

private:
    const gdcm::File& file_;
    std::string where_;
    gdcm::StringFilter filter_;
};

// The pixel description, checked before GDCM decodes anything: GDCM 3.0 asserts (aborts) on
// values outside what it supports, e.g. SamplesPerPixel above 4. Returns BitsAllocated.
unsigned check_pixel_description(const Attributes& a) {
    if (const unsigned samples = a.count(kSamples, 1); samples != 1)
        a.fail(kSamples,
               "expected 1 (volfuse reads grey-scale images), found " + std::to_string(samples));
    if (const auto photometric = a.text(kPhotometric);
        photometric && *photometric != "MONOCHROME1" && *photometric != "MONOCHROME2")
        a.fail(kPhotometric, "expected MONOCHROME1 or MONOCHROME2 (grey-scale), found '" +
                                 photometric->substr(0, 32) + "'");
    const std::optional<double> allocated = a.number(kBitsAllocated);
    if (!allocated || (*allocated != 8 && *allocated != 16 && *allocated != 32 && *allocated != 64))
        a.fail(kBitsAllocated, "expected 8, 16, 32 or 64");
    const double stored = a.number(kBitsStored).value_or(*allocated);
    if (stored < 1 || stored > *allocated || stored != std::floor(stored))
        a.fail(kBitsStored, "expected 1 to BitsAllocated");
    const double high = a.number(kHighBit).value_or(stored - 1);
    if (high < stored - 1 || high > *allocated - 1 || high != std::floor(high))
        a.fail(kHighBit, "expected BitsStored - 1 to BitsAllocated - 1");
    const double representation = a.number(kPixelRepresentation).value_or(0);
    if (representation != 0 && representation != 1)
        a.fail(kPixelRepresentation, "expected 0 (unsigned) or 1 (signed)");
    return unsigned(*allocated);
}

// `structure`: the file's, for the length of native pixel data.
void read_image_attributes(const Attributes& a, const DicomStructure& structure, DicomHeader& h) {
    const unsigned bits = check_pixel_description(a);
    h.rows = a.count(kRows, 0);
    h.columns = a.count(kColumns, 0);
    h.frames = a.count(kFrames, 1);
    // Native pixel data must hold every frame before the series' voxels are sized from these
    // counts (a file of a few KB may claim 65535 x 65535 pixels).
    // Each count is at most 1e9: the product (up to 8e27) in double, exact up to 2^53.
    const double need = double(h.rows) * double(h.columns) * double(h.frames) * (bits / 8);
    if (structure.pixel_data_length && double(*structure.pixel_data_length) < need) {
        char need_text[32];
        std::snprintf(need_text, sizeof need_text, "%.0f", need);
        throw InputError(
            h.file.string(),
            "PixelData (7FE0,0010) holds " + std::to_string(*structure.pixel_data_length) +
                " bytes; " + std::to_string(h.columns) + " x " + std::to_string(h.rows) + " x " +
                std::to_string(h.frames) + " pixels of " + std::to_string(bits) +
                " bits (Columns x Rows x NumberOfFrames, BitsAllocated) need " + need_text);
    }
    // GDCM 3.0's ImageReader asserts (aborts) on frame attributes without NumberOfFrames
    // (pydicom's rtdose_1frame.dcm), so such files are refused before it sees them.
    if (!a.text(kFrames) && (a.text(kFrameIncrement) || a.text(kFrameOffsets)))
        throw InputError(h.file.string(), std::string(kFrameIncrement.name) + " or " +
                                              kFrameOffsets.name + " without " + kFrames.name);
    h.position = a.fixed<3>(kPosition);
    h.orientation = a.fixed<6>(kOrientation);
    h.pixel_spacing = a.fixed<2>(kPixelSpacing);
    h.slope = a.number(kSlope).value_or(1.0);
    h.intercept = a.number(kIntercept).value_or(0.0);
    h.dose_scaling = a.number(kDoseScaling).value_or(1.0);
    h.slice_thickness = a.number(kThickness).value_or(0.0);
    h.spacing_between_slices = a.number(kSpacingBetween).value_or(0.0);
    h.frame_offsets = a.numbers(kFrameOffsets, 0);
}

} // namespace

std::optional<DicomHeader> read_dicom_header(const std::filesystem::path& file) {
    // GDCM only sees files whose structure is sound (dicom_structure.hpp). A broken file that says
    // it is DICOM comes back with its problem (and its series, when that could be read).
    const std::vector<std::uint8_t> bytes = read_file(file);
    const DicomStructure structure = inspect_dicom_structure(bytes, file.string());
    if (!structure.problem.empty()) {
        if (!structure.has_magic)
            return std::nullopt;
        DicomHeader broken;
        broken.file = file;
        broken.series_uid = structure.series_uid;
        broken.rows = 1;
        broken.problem = structure.problem;
        return broken;
    }
    const std::span<const std::uint8_t> content =
        std::span<const std::uint8_t>(bytes).first(structure.content_end);
    SpanStream stream(content);
    gdcm::Reader reader;
    reader.SetStream(stream);
    // ReadUpToTag, not ReadSelectedTags: Debian's GDCM 3.0 asserts (aborts) in the latter on
    // deflated files such as pydicom's image_dfl.dcm.
    if (!reader.ReadUpToTag(gdcm::Tag(0x7FE0, 0x0010)))
        return std::nullopt;
    const Attributes a(reader.GetFile(), file);

    DicomHeader h;
    h.file = file;
    h.series_uid = a.text(kSeriesUid).value_or("");
    const bool image = a.text(kRows) && a.text(kColumns);
    if (!image)
        return h; // rows == 0: not an image (a DICOMDIR, an RT structure set ...)
    try {
        read_image_attributes(a, structure, h);
    } catch (const InputError& e) {
        h.problem = e.what();
        h.rows = std::max(h.rows, 1u); // still an image, one that cannot be used
    }
    return h;
}

} // namespace volfuse::io
