// Fuzz target: the reader of PLY meshes: ascii, binary little and big endian, through load_mesh()
// on the input written as input.ply.
#include <volfuse/mesh.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.ply", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_mesh(path); });
    return 0;
}
