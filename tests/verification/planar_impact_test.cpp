/** @file
 *  @brief Planar-impact verification in the uniaxial-strain slab of examples/planar-impact.toml.
 *  References: Rankine-Hugoniot jump conditions with the linear Us-up fit (p = rho0 Us up, Us = c0 + s up,
 *  up = V for a symmetric impact), and the longitudinal elastic wave speed c_L = sqrt((K + 4G/3)/rho0) with
 *  K = rho0 c0^2, the EOS bulk modulus at rest. Tolerance 3 %, in both schemes (sph.scheme) and in the
 *  ls-dyna scheme with the density form of the momentum equation (sph.momentum_form), and in both schemes
 *  with single-precision pair factors (sph.pair_precision). */
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "support/slab.hpp"

using namespace fragsph;

namespace {
using test::Slab;
using test::slab_config;

double pressure(const Particles& P, std::size_t i) {
    return P.p[i];
}
}  // namespace

class Hugoniot : public ::testing::TestWithParam<std::tuple<double, std::string>> {};

TEST_P(Hugoniot, ShockPressureAndSpeedMatchTheJumpConditions) {
    const auto& [V, scheme] = GetParam();
    Slab s(slab_config(V, "none", "10 mm", scheme));
    const Material& m = s.cfg.prop.material;
    const double Us_ref = m.mg.c0 + m.mg.s * V, p_ref = m.rho0 * Us_ref * V;

    const double t1 = 0.4e-6, t2 = 1.2e-6;
    s.run_to(t1);
    const double x1 = s.front(s.profile(pressure), 0.5 * p_ref);
    const double t1a = s.prop.time();
    s.run_to(t2);
    const auto prof = s.profile(pressure);
    const double x2 = s.front(prof, 0.5 * p_ref);
    const double Us = (x2 - x1) / (s.prop.time() - t1a);

    // Plateau: away from the wall (wall heating) and from the front.
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < s.layers; ++k) {
        const double Xk = (k + 0.5) * s.cfg.body.lattice;
        if (Xk > 1e-3 && Xk < x2 - 1e-3) sum += prof[k], ++n;
    }
    const double p = sum / n;
    RecordProperty("Us", std::to_string(Us));
    RecordProperty("p", std::to_string(p));
    EXPECT_NEAR(Us / Us_ref, 1.0, 0.03) << "Us = " << Us << " m/s, reference " << Us_ref;
    EXPECT_NEAR(p / p_ref, 1.0, 0.03) << "p = " << p << " Pa, reference " << p_ref;
    std::printf(
        "[hugoniot %s] V = %.0f m/s: Us = %.1f m/s (ref %.1f, %+.2f %%), p = %.4g GPa (ref %.4g, %+.2f %%)\n",
        scheme.c_str(), V, Us, Us_ref, 100 * (Us / Us_ref - 1), p * 1e-9, p_ref * 1e-9,
        100 * (p / p_ref - 1));
}

INSTANTIATE_TEST_SUITE_P(
    PlanarImpact, Hugoniot,
    ::testing::Combine(::testing::Values(300.0, 600.0, 1000.0),
                       ::testing::Values(std::string("corrected"), std::string("ls-dyna"),
                                         std::string("ls-dyna-density"), std::string("ls-dyna-leapfrog"),
                                         std::string("ls-dyna-central"), std::string("corrected-central"),
                                         std::string("corrected-single"), std::string("ls-dyna-single"))),
    [](const auto& info) {
        std::string s = std::get<1>(info.param);
        std::erase(s, '-');
        return std::to_string(static_cast<int>(std::get<0>(info.param))) + "_" + s;
    });

TEST(PlanarImpact, ElasticPrecursorTravelsAtTheLongitudinalSpeed) {
    // 0.1 km/s: the plastic wave (~5.4 km/s) falls ~1 km/s behind the precursor; 16 mm: the precursor's
    // foot (smeared over ~2 mm) stays clear of the rear surface until after t2.
    Slab s(slab_config(100.0, "johnson-cook", "16 mm"));
    const Material& m = s.cfg.prop.material;
    const double K = m.rho0 * m.mg.c0 * m.mg.c0, G = m.G;
    const double cL = std::sqrt((K + 4.0 * G / 3.0) / m.rho0);
    const double nu = (3 * K - 2 * G) / (2 * (3 * K + G));
    const double hel = m.yield.A * (1 - nu) / (1 - 2 * nu);  // Hugoniot elastic limit
    auto sxx = [](const Particles& P, std::size_t i) { return P.p[i] - P.S.c[0][i]; };  // -sigma_xx
    const double t1 = 0.8e-6, t2 = 1.8e-6;
    s.run_to(t1);
    const double x1 = s.front(s.profile(sxx), 0.5 * hel);
    const double t1a = s.prop.time();
    s.run_to(t2);
    const double x2 = s.front(s.profile(sxx), 0.5 * hel);
    const double c = (x2 - x1) / (s.prop.time() - t1a);
    EXPECT_NEAR(c / cL, 1.0, 0.03) << "precursor " << c << " m/s, c_L " << cL;
    std::printf("[precursor] c = %.1f m/s, c_L = %.1f m/s (%+.2f %%), HEL = %.0f MPa\n", c, cL,
                100 * (c / cL - 1), hel * 1e-6);
}
