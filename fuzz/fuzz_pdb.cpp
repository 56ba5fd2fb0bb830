// Fuzz target: the reader of PDB molecules, through load_molecule() on the input written as
// input.pdb.
#include <volfuse/molecule.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto bytes = volfuse::fuzz::input(data, size);
    const auto path = volfuse::fuzz::write_input("input.pdb", bytes);
    volfuse::fuzz::expect_input_error([&] { volfuse::load_molecule(path); });
    return 0;
}
