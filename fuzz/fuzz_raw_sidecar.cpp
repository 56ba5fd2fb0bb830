// Fuzz target: raw voxels with a JSON sidecar, through load_volume() on input.raw. The input is
// split at its first NUL byte: what comes before is the sidecar (input.raw.json), what comes
// after the voxels (input.raw); without a NUL the whole input is the sidecar and input.raw is
// empty.
#include <algorithm>

#include <volfuse/io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto nul = std::find(bytes.begin(), bytes.end(), std::uint8_t(0));
    const std::size_t json_size = std::size_t(nul - bytes.begin());
    volfuse::fuzz::write_input("input.raw.json", bytes.first(json_size));
    const auto path = volfuse::fuzz::write_input(
        "input.raw", json_size < size ? bytes.subspan(json_size + 1) : bytes.last(0));
    volfuse::fuzz::expect_input_error([&] { volfuse::load_volume(path); });
    return 0;
}
