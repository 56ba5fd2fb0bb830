// The "potential" procedural volume (docs/scene-format.md, "Procedural volumes"): the residue
// charge rule, and the Coulomb sum q_i / max(r, 1 Å) at known grid points of a two-atom
// molecule that the test writes, both directly and through a scene file.
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>

#include <volfuse/error.hpp>
#include <volfuse/molecule.hpp>
#include <volfuse/scene_loader.hpp>

#include "procedural.hpp"
#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::scene::ProceduralKind;
using volfuse::scene::ProceduralSpec;

namespace {

// One PDB ATOM/HETATM record in fixed columns (x, y, z in Å).
std::string pdb_atom(bool hetero, int serial, const std::string& name, const std::string& residue,
                     char chain, int residue_number, double x, double y, double z,
                     const std::string& element) {
    char line[96];
    std::snprintf(line, sizeof line,
                  "%-6s%5d %-4s %3s %c%4d    %8.3f%8.3f%8.3f%6.2f%6.2f          %2s\n",
                  hetero ? "HETATM" : "ATOM", serial, name.c_str(), residue.c_str(), chain,
                  residue_number, x, y, z, 1.0, 0.0, element.c_str());
    return line;
}

// A lysine NZ (+1) at the origin and an aspartate OD1 (-0.5) at (4, 0, 0).
fs::path write_two_atoms(const fs::path& dir) {
    fs::create_directories(dir);
    const fs::path file = dir / "two.pdb";
    std::ofstream(file) << pdb_atom(false, 1, "NZ", "LYS", 'A', 5, 0, 0, 0, "N")
                        << pdb_atom(false, 2, "OD1", "ASP", 'A', 7, 4, 0, 0, "O") << "END\n";
    return file;
}

// The expected potential at p of the two atoms.
double two_atom_potential(const glm::dvec3& p) {
    return 1.0 / std::max(glm::length(p), 1.0) -
           0.5 / std::max(glm::length(p - glm::dvec3(4, 0, 0)), 1.0);
}

} // namespace

TEST(Potential, ResidueRuleGivesCharges) {
    volfuse::Molecule m;
    auto atom = [](std::string name, std::string residue, std::string element, int number,
                   bool hetero = false) {
        volfuse::Atom a;
        a.name = std::move(name);
        a.residue = std::move(residue);
        a.element = std::move(element);
        a.chain = 'A';
        a.chain_id = "A";
        a.residue_number = number;
        a.hetero = hetero;
        return a;
    };
    m.atoms = {atom("N", "MET", "N", 1),          atom("CA", "MET", "C", 1),
               atom("N", "ASP", "N", 2),          atom("OD1", "ASP", "O", 2),
               atom("OD2", "ASP", "O", 2),        atom("OE1", "GLU", "O", 3),
               atom("NZ", "LYS", "N", 4),         atom("NH1", "ARG", "N", 5),
               atom("NE2", "HIS", "N", 6),        atom("OXT", "HIS", "O", 6),
               atom("ZN", "ZN", "Zn", 101, true), atom("CA", "CA", "Ca", 102, true),
               atom("O", "HOH", "O", 103, true)};
    const std::vector<double> q = volfuse::scene::atom_charges(m);
    const std::vector<double> expected = {1.0, 0.0, 0.0,  -0.5, -0.5, -0.5, 1.0,
                                          0.5, 0.0, -1.0, 2.0,  2.0,  0.0};
    EXPECT_EQ(q, expected); // N-terminus only on residue 1; the Cα carbon is not calcium
}

TEST(Potential, TwoAtomsHaveTheCoulombSum) {
    const fs::path file = write_two_atoms(fs::path(testing::TempDir()) / "potential_direct");
    ProceduralSpec spec;
    spec.kind = ProceduralKind::Potential;
    spec.size = glm::ivec3(5, 3, 3); // atoms span x in [0, 4]; margin 2 -> [-2, 6], spacing 2
    spec.margin = 2.0;
    spec.value = 3.0;
    const volfuse::Volume v = volfuse::scene::make_potential(spec, volfuse::load_molecule(file));
    ASSERT_EQ(v.dims, glm::ivec3(5, 3, 3));
    const glm::dvec4 origin = v.world_from_index * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(origin.x, -2.0, 1e-9);
    EXPECT_NEAR(origin.y, -2.0, 1e-9);
    const glm::dvec4 far = v.world_from_index * glm::dvec4(4, 2, 2, 1);
    EXPECT_NEAR(far.x, 6.0, 1e-9);
    EXPECT_NEAR(far.z, 2.0, 1e-9);
    // On the lysine: 1 / 1 (clamped) - 0.5 / 4 = 0.875; on the aspartate: 1/4 - 0.5 = -0.25.
    EXPECT_NEAR(v.at(1, 1, 1), 3.0 * 0.875, 1e-5);
    EXPECT_NEAR(v.at(3, 1, 1), 3.0 * -0.25, 1e-5);
    EXPECT_NEAR(v.at(0, 0, 0), 3.0 * two_atom_potential({-2, -2, -2}), 1e-5);
    EXPECT_NEAR(v.at(4, 2, 0), 3.0 * two_atom_potential({6, 2, -2}), 1e-5);
    EXPECT_NEAR(v.max_value, 3.0 * 0.875, 1e-5);
}

TEST(Potential, SceneFileMakesThePotential) {
    const fs::path dir = fs::path(testing::TempDir()) / "potential_scene";
    write_two_atoms(dir / "mol");
    fs::create_directories(dir / "scenes");
    std::ofstream(dir / "scenes" / "s.json")
        << R"({"volumes": [{"file": "procedural", "procedural": {"kind": "potential",
              "molecule": "../mol/two.pdb", "size": [9, 5, 5], "margin": 2.0}}]})";
    const volfuse::Scene s = volfuse::load_scene(dir / "scenes" / "s.json");
    ASSERT_EQ(s.volumes.size(), 1u);
    const volfuse::Volume& v = *s.volumes[0].volume;
    ASSERT_EQ(v.dims, glm::ivec3(9, 5, 5));                          // spacing 1 on every axis
    EXPECT_NEAR(v.at(2, 2, 2), 0.875, 1e-5);                         // the lysine at (0, 0, 0)
    EXPECT_NEAR(v.at(4, 2, 2), two_atom_potential({2, 0, 0}), 1e-5); // midway: 1/2 - 1/4
    EXPECT_EQ(s.volumes[0].name, "potential");

    auto error_of = [&](const std::string& json) {
        try {
            volfuse::parse_scene(json, dir / "scenes", "t.json");
        } catch (const volfuse::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(
        error_of(R"({"volumes": [{"file": "procedural", "procedural": {"kind": "potential"}}]})")
            .find("volumes[0].procedural: missing required key \"molecule\""),
        std::string::npos);
    EXPECT_NE(error_of(R"({"volumes": [{"file": "procedural", "procedural": {"kind": "potential",
                 "molecule": "nope.pdb"}}]})")
                  .find("no such file"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"volumes": [{"file": "procedural", "procedural": {"kind": "sphere",
                 "margin": 1.0}}]})")
                  .find("only allowed with"),
              std::string::npos);
}
