// Fuzz target: the reader of one DICOM file through GDCM (alone in its folder, so a series of one),
// through load_volume() on the input written as input.dcm.
#include <volfuse/io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.dcm", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_volume(path); });
    return 0;
}
