/** @file
 *  @brief Mie-Grueneisen EOS on its Hugoniot and in tension. Reference: the Rankine-Hugoniot jump
 *  conditions with Us = c0 + s up: rho = rho0 Us/(Us - up), e = up^2/2, p = rho0 Us up. */
#include <gtest/gtest.h>

#include "physics/eos.hpp"

using namespace fragsph;

namespace {
const MieGruneisen al{2710.0, 5328.0, 1.34, 2.0};  // DESIGN 5
}

TEST(MieGruneisen, ReproducesItsHugoniot) {
    for (double up : {100.0, 300.0, 600.0, 1000.0, 2000.0}) {
        const double Us = al.c0 + al.s * up;
        const double rho = al.rho0 * Us / (Us - up);
        const double e = 0.5 * up * up;
        EXPECT_NEAR(al.pressure(rho, e), al.rho0 * Us * up, 1e-9 * al.rho0 * Us * up) << "up = " << up;
    }
}

TEST(MieGruneisen, TensionBranchIsLinear) {
    const double rho = 0.98 * al.rho0, e = 1.0e3;
    EXPECT_NEAR(al.pressure(rho, e), al.rho0 * al.c0 * al.c0 * (-0.02) + al.gamma0 * al.rho0 * e, 1.0);
    EXPECT_DOUBLE_EQ(al.pressure(al.rho0, 0.0), 0.0);
}

TEST(MieGruneisen, SoundSpeedAtReferenceIsC0) {
    EXPECT_NEAR(std::sqrt(al.bulk_c2(al.rho0, 0.0)), al.c0, 1e-9);
    // Stiffens in compression: dp/drho grows with mu.
    EXPECT_GT(al.bulk_c2(1.2 * al.rho0, 0.0), al.c0 * al.c0);
}

TEST(MieGruneisen, SoundSpeedMatchesNumericalDerivative) {
    const double rho = 1.1 * al.rho0, e = 2.0e5, d = 1e-3;
    const double dpdrho = (al.pressure(rho + d, e) - al.pressure(rho - d, e)) / (2 * d);
    const double dpde = (al.pressure(rho, e + 1.0) - al.pressure(rho, e - 1.0)) / 2.0;
    EXPECT_NEAR(al.bulk_c2(rho, e), dpdrho + al.pressure(rho, e) / (rho * rho) * dpde,
                1e-6 * al.bulk_c2(rho, e));
}

TEST(LinearEos, IsBulkModulusTimesVolumetricStrain) {
    const LinearEos lin{7830.0, 4692.6};
    EXPECT_NEAR(lin.pressure(7830.0 * 1.001, 123.0), 7830.0 * 4692.6 * 4692.6 * 0.001, 1e-3);
}
