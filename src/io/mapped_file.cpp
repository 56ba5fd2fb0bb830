// MappedFile: mmap of a payload (see mapped_file.hpp).
#include "io/mapped_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <volfuse/error.hpp>

namespace volfuse::io {

std::shared_ptr<const MappedFile> MappedFile::map(const std::filesystem::path& path,
                                                  std::uint64_t offset, std::uint64_t length) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
    const std::uint64_t page = std::uint64_t(::sysconf(_SC_PAGESIZE));
    const std::uint64_t start = offset / page * page;
    std::shared_ptr<MappedFile> file(new MappedFile);
    file->mapped_ = std::size_t(offset - start + length);
    file->base_ = file->mapped_
                      ? ::mmap(nullptr, file->mapped_, PROT_READ, MAP_PRIVATE, fd, off_t(start))
                      : nullptr;
    const int error = errno;
    ::close(fd);
    if (file->base_ == MAP_FAILED) {
        file->base_ = nullptr;
        throw InputError(path.string(), "cannot map " + std::to_string(length) +
                                            " bytes from offset " + std::to_string(offset) + ": " +
                                            std::strerror(error));
    }
    file->data_ = static_cast<const std::uint8_t*>(file->base_) + (offset - start);
    file->length_ = length;
    return file;
}

MappedFile::~MappedFile() {
    if (base_)
        ::munmap(base_, mapped_);
}

} // namespace volfuse::io
