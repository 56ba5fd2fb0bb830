// Streaming inflation of gzip or zlib data held in memory, so that readers can take only the
// bytes they need (a NIfTI header, the first volume of a 4-D file) and report progress while
// large payloads come out. The format is detected from the first bytes (gzip magic 1f 8b, else
// zlib); concatenated gzip members are read one after another, as gzip(1) does. Raw deflate
// streams (no header) are read when asked for.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace volfuse::io {

// What the compressed bytes start with.
enum class InflateFormat {
    Detect,     // a gzip or zlib header, told apart by the gzip magic
    RawDeflate, // no header (RFC 1951), as in DICOM's Deflated Explicit VR Little Endian
};

class InflateStream {
public:
    // `compressed` must outlive the stream. `where` names the file in error messages.
    InflateStream(std::span<const std::uint8_t> compressed, std::string where,
                  InflateFormat format = InflateFormat::Detect);
    ~InflateStream();
    InflateStream(const InflateStream&) = delete;
    InflateStream& operator=(const InflateStream&) = delete;

    // Fills `out` with the next decompressed bytes; returns how many were written, which is
    // fewer than out.size() only when the data ended (see finished() and truncated()).
    // Throws InputError(where, ...) when the compressed data is corrupt.
    std::size_t read(std::span<std::uint8_t> out);
    // Discards the next `n` decompressed bytes; returns how many were discarded.
    std::uint64_t skip(std::uint64_t n);

    // The end-of-stream marker was reached.
    bool finished() const { return finished_; }
    // The input ran out before the end-of-stream marker (a cut-off file).
    bool truncated() const { return truncated_; }
    // Decompressed bytes produced so far.
    std::uint64_t produced() const { return produced_; }
    const std::string& where() const { return where_; }

private:
    struct State;
    std::unique_ptr<State> state_;
    std::span<const std::uint8_t> input_;
    std::size_t input_used_ = 0; // bytes of `input_` handed to zlib so far
    std::string where_;
    std::uint64_t produced_ = 0;
    bool finished_ = false;
    bool truncated_ = false;
    InflateFormat format_;
};

// The largest output deflate can produce from `compressed_bytes` of input (its best ratio is
// about 1032:1), used to refuse before allocating when a header claims more than a compressed
// payload could possibly hold.
std::uint64_t max_inflated_size(std::uint64_t compressed_bytes);

} // namespace volfuse::io
