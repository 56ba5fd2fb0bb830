// Fuzz target: the reader of NIfTI-1 and NIfTI-2, either byte order, gzipped or not (detected from
// the bytes), through load_volume() on the input written as input.nii.
#include <volfuse/io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.nii", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_volume(path); });
    return 0;
}
