// A read-only memory mapping of part of a file, for voxel payloads that are used as stored
// (uncompressed, in the machine's byte order): the kernel pages them in on first use and
// may drop them again, so they count as page cache, not as the process's own memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>

namespace volfuse::io {

class MappedFile {
public:
    // Maps bytes [offset, offset + length) of `path`; throws InputError naming the file
    // when it cannot be opened or mapped. The caller has checked that the file is long
    // enough. Changing or truncating the file while it is mapped is not supported.
    static std::shared_ptr<const MappedFile> map(const std::filesystem::path& path,
                                                 std::uint64_t offset, std::uint64_t length);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const void* data() const { return data_; } // the byte at `offset`
    std::uint64_t size() const { return length_; }

private:
    MappedFile() = default;
    void* base_ = nullptr;   // the mapping, from offset rounded down to a page
    std::size_t mapped_ = 0; // its length
    const void* data_ = nullptr;
    std::uint64_t length_ = 0;
};

} // namespace volfuse::io
