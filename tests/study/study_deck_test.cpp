/** @file
 *  @brief Study decks: the axes and [set] overrides as written, the defaults where the deck is silent, and
 *  one DeckError naming the file, line and key for a bad deck. */
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/deck.hpp"
#include "io/study_deck.hpp"

using namespace fragsph;
namespace fs = std::filesystem;

namespace {
std::string write_deck(const std::string& name, const std::string& text) {
    const fs::path p =
        fs::temp_directory_path() / fs::path(name + "-" + std::to_string(::getpid()) + ".toml");
    std::ofstream(p) << text;
    return p.string();
}
std::string error_of(const std::string& path) {
    try {
        read_study_deck(path);
    } catch (const DeckError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(StudyDeck, ReadsTheAxesAndTheOverrides) {
    const std::string path = write_deck("study", R"([study]
out = "out/x"
members = 6
links = [1.5, 2.4]

[sizes]
diameters = ["3 mm", "4 mm"]

[regimes]
eps0 = ["1 1/s", "1e6 1/s"]

[velocities]
from = "0.72 km/s"
to = "0.96 km/s"
step = "0.08 km/s"
refine_to = "10 m/s"

[set]
"sph.scheme" = "ls-dyna"
)");
    const StudyConfig sc = read_study_deck(path);
    fs::remove(path);
    EXPECT_EQ(sc.out_dir, "out/x");
    EXPECT_EQ(sc.members, 6);
    ASSERT_EQ(sc.links.size(), 2u);
    EXPECT_DOUBLE_EQ(sc.links[1], 2.4);
    ASSERT_EQ(sc.diameters.size(), 2u);
    EXPECT_DOUBLE_EQ(sc.diameters[1], 4e-3);
    ASSERT_EQ(sc.eps0.size(), 2u);
    EXPECT_DOUBLE_EQ(sc.eps0[1], 1e6);
    ASSERT_EQ(sc.velocities.size(), 4u);  // 0.72, 0.80, 0.88, 0.96 km/s
    EXPECT_NEAR(sc.velocities.back(), 960.0, 1e-9);
    EXPECT_DOUBLE_EQ(sc.refine_to, 10.0);
    ASSERT_EQ(sc.sets.size(), 1u);
    EXPECT_NE(sc.sets[0].find("sph.scheme="), std::string::npos);
    EXPECT_EQ(sc.seed, 1u);  // the default
}

TEST(StudyDeck, ABadDeckNamesItsLineAndKey) {
    const std::string typo =
        write_deck("typo", "[study]\nmembers = 2\nmembrs = 3\n[sizes]\ndiameters = [\"1 mm\"]\n");
    const std::string e1 = error_of(typo);
    fs::remove(typo);
    EXPECT_NE(e1.find(":3: unknown key 'study.membrs'"), std::string::npos) << e1;
    const std::string bad_set = write_deck(
        "badset",
        "[sizes]\ndiameters = [\"1 mm\"]\n[velocities]\nlist = [500.0]\n[set]\n\"impact.speed\" = 1\n");
    const std::string e2 = error_of(bad_set);
    fs::remove(bad_set);
    EXPECT_NE(e2.find("unknown key"), std::string::npos) << e2;
}

// study.max_rotation narrows the members' rotations to small perturbations of one orientation; outside
// (0, 90] deg, or without an angle unit that parses, the deck is refused naming the key.
TEST(StudyDeck, MaxRotationIsAnAngleUpToAQuarterTurn) {
    const std::string base = "[sizes]\ndiameters = [\"1 mm\"]\n[velocities]\nlist = [500.0]\n";
    const std::string ok = write_deck("rot", "[study]\nmax_rotation = \"5 deg\"\n" + base);
    const StudyConfig sc = read_study_deck(ok);
    fs::remove(ok);
    EXPECT_NEAR(sc.max_rotation, 5.0 * std::numbers::pi / 180.0, 1e-15);
    EXPECT_DOUBLE_EQ(StudyConfig{}.max_rotation, 0.5 * std::numbers::pi);
    for (const char* bad : {"\"0 deg\"", "\"91 deg\"", "\"-5 deg\"", "\"5 m\""}) {
        const std::string p =
            write_deck("badrot", std::string("[study]\nmax_rotation = ") + bad + "\n" + base);
        const std::string e = error_of(p);
        fs::remove(p);
        EXPECT_NE(e.find("study.max_rotation"), std::string::npos) << bad << ": " << e;
    }
}

// study.rotation_sampling: "random" (the default) or "golden"; anything else is refused naming the key.
TEST(StudyDeck, RotationSamplingIsRandomOrGolden) {
    const std::string base = "[sizes]\ndiameters = [\"1 mm\"]\n[velocities]\nlist = [500.0]\n";
    EXPECT_EQ(StudyConfig{}.rotation_sampling, StudyConfig::RotationSampling::random);
    const std::string ok = write_deck("golden", "[study]\nrotation_sampling = \"golden\"\n" + base);
    EXPECT_EQ(read_study_deck(ok).rotation_sampling, StudyConfig::RotationSampling::golden);
    fs::remove(ok);
    for (const char* bad : {"\"sobol\"", "3"}) {
        const std::string p =
            write_deck("badsampling", std::string("[study]\nrotation_sampling = ") + bad + "\n" + base);
        const std::string e = error_of(p);
        fs::remove(p);
        EXPECT_NE(e.find("study.rotation_sampling"), std::string::npos) << bad << ": " << e;
    }
}
