// Fuzz target: the NRRD reader (attached or detached data; raw, gzip or ascii), through
// load_volume() on the input written as input.nrrd. The same bytes are also written as data.raw, so
// that a header naming that file as its detached data (seeds do) reaches the detached-data code
// with bytes the fuzzer controls.
#include <volfuse/io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    volfuse::fuzz::write_input("data.raw", bytes);
    const auto path = volfuse::fuzz::write_input("input.nrrd", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_volume(path); });
    return 0;
}
