// Fuzz target: the reader of mmCIF molecules, through load_molecule() on the input written as
// input.cif.
#include <volfuse/molecule.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.cif", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_molecule(path); });
    return 0;
}
