/** @file
 *  @brief Quantity parser: units to SI and clear errors. */
#include <gtest/gtest.h>

#include <numbers>

#include "io/units.hpp"

using namespace fragsph;

TEST(Units, ConvertsToSI) {
    EXPECT_DOUBLE_EQ(parse_quantity("0.198 mm", Dim::Length), 0.198e-3);
    EXPECT_DOUBLE_EQ(parse_quantity("0.6 km/s", Dim::Velocity), 600.0);
    EXPECT_DOUBLE_EQ(parse_quantity("1.15 GPa", Dim::Stress), 1.15e9);
    EXPECT_DOUBLE_EQ(parse_quantity("60 us", Dim::Time), 60e-6);
    EXPECT_DOUBLE_EQ(parse_quantity("90 deg", Dim::Angle), 0.5 * std::numbers::pi);
    EXPECT_DOUBLE_EQ(parse_quantity("2.71 g/cm^3", Dim::Density), 2710.0);
    EXPECT_DOUBLE_EQ(parse_quantity("1540 C", Dim::Temperature), 1813.15);
    EXPECT_DOUBLE_EQ(parse_quantity("875 J/(kg K)", Dim::SpecificHeat), 875.0);
    EXPECT_DOUBLE_EQ(parse_quantity("1e6 1/s", Dim::Rate), 1e6);
    EXPECT_DOUBLE_EQ(parse_quantity(" 3 ", Dim::Length), 3.0);  // bare number: SI
    EXPECT_DOUBLE_EQ(parse_quantity("1.2", Dim::None), 1.2);
}

TEST(Units, RejectsWrongDimensionAndGarbage) {
    EXPECT_THROW(parse_quantity("3 km/s", Dim::Length), UnitError);
    EXPECT_THROW(parse_quantity("fast", Dim::Velocity), UnitError);
    EXPECT_THROW(parse_quantity("1 mm", Dim::None), UnitError);
    try {
        parse_quantity("3 furlong", Dim::Length);
        FAIL();
    } catch (const UnitError& e) {
        EXPECT_NE(std::string(e.what()).find("mm"), std::string::npos) << "message lists the accepted units";
    }
}
