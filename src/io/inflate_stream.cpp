// InflateStream over zlib's inflate(): windowBits 15 + 32 lets zlib detect gzip or zlib headers;
// -15 reads raw deflate.
#include "io/inflate_stream.hpp"

#include <algorithm>
#include <climits>
#include <vector>
#include <zlib.h>

#include <volfuse/error.hpp>

namespace volfuse::io {

struct InflateStream::State {
    z_stream z{};
};

namespace {

// zlib counts in uInt; hand it the input in pieces it can count.
constexpr std::size_t kMaxPiece = std::size_t(1) << 30;

bool gzip_magic_at(std::span<const std::uint8_t> bytes, std::size_t offset) {
    return bytes.size() >= offset + 2 && bytes[offset] == 0x1f && bytes[offset + 1] == 0x8b;
}

} // namespace

InflateStream::InflateStream(std::span<const std::uint8_t> compressed, std::string where,
                             InflateFormat format)
    : state_(std::make_unique<State>()), input_(compressed), where_(std::move(where)),
      format_(format) {
    // windowBits -15: raw deflate.
    if (inflateInit2(&state_->z, format == InflateFormat::RawDeflate ? -15 : 15 + 32) != Z_OK)
        throw InputError(where_, "cannot initialise zlib");
}

InflateStream::~InflateStream() {
    inflateEnd(&state_->z);
}

std::size_t InflateStream::read(std::span<std::uint8_t> out) {
    z_stream& z = state_->z;
    std::size_t written = 0;
    while (written < out.size() && !finished_ && !truncated_) {
        if (z.avail_in == 0) {
            if (input_used_ == input_.size()) {
                truncated_ = true;
                break;
            }
            std::size_t piece = std::min(kMaxPiece, input_.size() - input_used_);
            z.next_in = const_cast<Bytef*>(input_.data() + input_used_);
            z.avail_in = uInt(piece);
            input_used_ += piece;
        }
        std::size_t want = std::min(kMaxPiece, out.size() - written);
        z.next_out = out.data() + written;
        z.avail_out = uInt(want);
        int status = ::inflate(&z, Z_NO_FLUSH);
        std::size_t got = want - z.avail_out;
        written += got;
        produced_ += got;
        if (status == Z_STREAM_END) {
            // Another gzip member may follow (gzip(1) concatenates them); anything else after
            // the end-of-stream marker is trailing padding and is ignored, as gzip does.
            std::size_t next = input_used_ - z.avail_in;
            if (format_ == InflateFormat::Detect && gzip_magic_at(input_, next)) {
                inflateReset(&z);
            } else {
                finished_ = true;
            }
        } else if (status == Z_BUF_ERROR) {
            // No progress possible: either more input is needed (handled above) or the output
            // piece is full (the loop continues).
            if (z.avail_in == 0 && input_used_ == input_.size())
                truncated_ = true;
        } else if (status != Z_OK) {
            throw InputError(where_, std::string("corrupt compressed data (zlib: ") +
                                         (z.msg ? z.msg : "error " + std::to_string(status)) + ")");
        }
    }
    return written;
}

std::uint64_t InflateStream::skip(std::uint64_t n) {
    std::vector<std::uint8_t> scratch(std::size_t(std::min<std::uint64_t>(n, 1 << 16)));
    std::uint64_t skipped = 0;
    while (skipped < n) {
        std::size_t want = std::size_t(std::min<std::uint64_t>(n - skipped, scratch.size()));
        std::size_t got = read(std::span(scratch.data(), want));
        skipped += got;
        if (got < want)
            break;
    }
    return skipped;
}

std::uint64_t max_inflated_size(std::uint64_t compressed_bytes) {
    // 1032:1 is deflate's limit (258-byte matches coded in 2 bits); the slack covers headers.
    constexpr std::uint64_t kRatio = 1032;
    if (compressed_bytes > UINT64_MAX / kRatio - 1024)
        return UINT64_MAX;
    return compressed_bytes * kRatio + 1024;
}

} // namespace volfuse::io
