/** @file
 *  @brief Result files: CSV layouts, summary keys, VTU structure, atomic writes. */
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "io/atomic_file.hpp"
#include "io/results_writer.hpp"
#include "io/vtu_writer.hpp"
#include "solver/initial_state.hpp"

using namespace fragsph;

TEST(Output, CensusAndFragmentCsv) {
    std::vector<CensusRow> h{{0.0, Census{1, 1.0, 0.0, 10}}, {1e-6, Census{3, 0.5, 0.125, 5}}};
    EXPECT_EQ(census_csv(h), "t,n_fragments,largest_fraction,m2_over_m1\n0,1,1,0\n1e-06,3,0.5,0.125\n");
    FragmentCatalog cat;
    Fragment f;
    f.mass = 2.0, f.particles = 4, f.com = Vec3(1, 2, 3), f.velocity = Vec3(-1, 0, 0.5);
    cat.fragments.push_back(f);
    EXPECT_EQ(fragments_csv(cat), "id,mass,particles,x,y,z,vx,vy,vz\n0,2,4,1,2,3,-1,0,0.5\n");
}

TEST(Output, VtuHasEveryField) {
    Particles P = make_particles({Vec3(0, 0, 0), Vec3(1, 0, 0)}, 1.0, 2.0, Vec3(1, 0, 0));
    const std::string doc = vtu_document(P, Material{}, {0, 1});
    for (const char* name : {"mass", "velocity", "density", "pressure", "stress", "von_mises",
                             "plastic_strain", "temperature", "internal_energy", "failed", "fragment_id"})
        EXPECT_NE(doc.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
    EXPECT_NE(doc.find("encoding=\"raw\""), std::string::npos);
    EXPECT_NE(doc.find("NumberOfPoints=\"2\""), std::string::npos);
}

TEST(Output, AtomicWriteLeavesNoTemporary) {
    // One directory per process: ctest runs the omp1 and omp2 variants of this test at once.
    const auto dir =
        std::filesystem::temp_directory_path() / ("fragsph_atomic_test_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    write_atomic((dir / "a.txt").string(), "one");
    write_atomic((dir / "a.txt").string(), "two");
    std::ifstream in(dir / "a.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), "two");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}),
              1);
    std::filesystem::remove_all(dir);
}
