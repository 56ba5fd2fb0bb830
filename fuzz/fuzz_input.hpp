// What every fuzz target shares: the input as a file, and the rule that a reader may refuse
// an input only with InputError.
//
// The readers take paths, not bytes: the volume readers map uncompressed payloads from the
// file (MappedFile) and look beside it for detached data, JSON sidecars and the other slices
// of a DICOM series, so an in-memory entry point would have to duplicate all of that. Each
// input is therefore written to a file of the reader's extension in a folder of the process's
// own (under $TMPDIR, else /dev/shm when it is writable, else /tmp; made on first use,
// removed at exit; left behind when the process crashes: scripts/fuzz points TMPDIR at a
// folder it removes), and read back through the same
// entry point the CLI calls (load_volume(), load_mesh(), ...), so the dispatch and the
// contract asserts behind it are fuzzed too. Writing a few KiB to tmpfs costs microseconds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

#include <volfuse/error.hpp>

namespace volfuse::fuzz {

// The process's scratch folder (created on first call, removed with its files at exit).
const std::filesystem::path& scratch_dir();

// Writes `bytes` to scratch_dir() / name, replacing what was there; returns that path.
// Aborts (a harness failure, not a finding) when the file cannot be written.
std::filesystem::path write_input(const std::string& name, std::span<const std::uint8_t> bytes);

inline std::span<const std::uint8_t> input(const std::uint8_t* data, std::size_t size) {
    return {data, size};
}

// True when VOLFUSE_FUZZ_VERBOSE is set: expect_input_error() then prints each refusal (to see
// how far a seed gets: `VOLFUSE_FUZZ_VERBOSE=1 build-fuzz/fuzz/fuzz_nrrd fuzz/corpus/nrrd/*`).
bool verbose();

// Runs `read`; an InputError is the reader refusing the input, which is what it must do with
// bad bytes. Anything else that escapes (another exception type, an abort, a sanitizer
// report) is a finding: libFuzzer stops and saves the input.
template <class Read> void expect_input_error(Read&& read) {
    try {
        read();
        if (verbose())
            std::fprintf(stderr, "volfuse fuzz: read\n");
    } catch (const InputError& e) {
        if (verbose())
            std::fprintf(stderr, "volfuse fuzz: refused: %s\n", e.what());
    }
}

} // namespace volfuse::fuzz
