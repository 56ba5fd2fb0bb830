// A read-only std::istream over bytes already in memory (C++20 has no std::ispanstream), so GDCM
// reads exactly the bytes the DICOM reader checked, without opening the file again.
#pragma once

#include <cstdint>
#include <istream>
#include <span>
#include <streambuf>

namespace volfuse::io {

class SpanStreamBuf : public std::streambuf {
public:
    // `bytes` must outlive the buffer.
    explicit SpanStreamBuf(std::span<const std::uint8_t> bytes) {
        char* begin = const_cast<char*>(reinterpret_cast<const char*>(bytes.data()));
        setg(begin, begin, begin + bytes.size());
    }

protected:
    pos_type seekoff(off_type offset, std::ios_base::seekdir dir,
                     std::ios_base::openmode which) override {
        if (!(which & std::ios_base::in))
            return pos_type(off_type(-1));
        const off_type base = dir == std::ios_base::beg   ? 0
                              : dir == std::ios_base::cur ? off_type(gptr() - eback())
                                                          : off_type(egptr() - eback());
        const off_type target = base + offset;
        if (target < 0 || target > off_type(egptr() - eback()))
            return pos_type(off_type(-1));
        setg(eback(), eback() + target, egptr());
        return pos_type(target);
    }
    pos_type seekpos(pos_type position, std::ios_base::openmode which) override {
        return seekoff(off_type(position), std::ios_base::beg, which);
    }
};

// The istream over a SpanStreamBuf.
class SpanStream : public std::istream {
public:
    explicit SpanStream(std::span<const std::uint8_t> bytes)
        : std::istream(nullptr), buffer_(bytes) {
        rdbuf(&buffer_);
    }

private:
    SpanStreamBuf buffer_;
};

} // namespace volfuse::io
