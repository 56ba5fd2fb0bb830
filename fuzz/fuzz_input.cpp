// The scratch folder and input files of fuzz_input.hpp.
#include "fuzz_input.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace volfuse::fuzz {

namespace {

std::filesystem::path base_dir() {
    const char* tmp = std::getenv("TMPDIR");
    if (tmp && *tmp)
        return tmp;
    return access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
}

std::filesystem::path make_scratch_dir() {
    std::string pattern = (base_dir() / "volfuse-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
        std::perror("volfuse fuzz: mkdtemp");
        std::abort();
    }
    return pattern;
}

void remove_scratch_dir() {
    std::error_code ec;
    std::filesystem::remove_all(scratch_dir(), ec);
}

} // namespace

bool verbose() {
    static const bool on = std::getenv("VOLFUSE_FUZZ_VERBOSE") != nullptr;
    return on;
}

const std::filesystem::path& scratch_dir() {
    // Never destroyed, so that remove_scratch_dir() can still use it at exit.
    static const std::filesystem::path* dir = [] {
        auto* made = new std::filesystem::path(make_scratch_dir());
        std::atexit(remove_scratch_dir);
        return made;
    }();
    return *dir;
}

std::filesystem::path write_input(const std::string& name, std::span<const std::uint8_t> bytes) {
    const std::filesystem::path path = scratch_dir() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    out.close();
    if (!out) {
        std::fprintf(stderr, "volfuse fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
    return path;
}

} // namespace volfuse::fuzz
