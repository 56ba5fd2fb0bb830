// Fuzz target: the reader of Wavefront OBJ meshes, through load_mesh() on the input written as
// input.obj.
#include <volfuse/mesh.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.obj", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_mesh(path); });
    return 0;
}
