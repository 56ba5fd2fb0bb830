// Fuzz target: the reader of TrackVis streamlines, either byte order, through load_lines() on the
// input written as input.trk.
#include <volfuse/lines.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.trk", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_lines(path); });
    return 0;
}
