/** @file
 *  @brief Johnson-Cook flow stress by hand and the radial return. Reference values computed by hand from
 *  Y = (A + B eps^n)(1 + C ln(rate/eps0))(1 - T*^m) with the DESIGN 5 constants. */
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "physics/strength.hpp"

using namespace fragsph;

namespace {
YieldModel al_jc() {
    YieldModel y;
    y.kind = StrengthKind::JohnsonCook;
    y.A = 337e6, y.B = 343e6, y.n = 0.41, y.C = 0.01, y.m = 1.0, y.Tm = 875.0, y.T0 = 293.0, y.eps0 = 1.0;
    return y;
}
}  // namespace

TEST(JohnsonCook, ValuesByHand) {
    const YieldModel y = al_jc();
    EXPECT_DOUBLE_EQ(y.yield(0.0, 0.0, 293.0), 337e6);
    // eps = 0.1: 343e6 * 0.1^0.41 = 343e6 * 0.389045 = 133.442e6 -> 470.442 MPa.
    EXPECT_NEAR(y.yield(0.1, 0.0, 293.0), 337e6 + 343e6 * std::pow(0.1, 0.41), 1.0);
    EXPECT_NEAR(y.yield(0.1, 0.0, 293.0), 470.44e6, 0.01e6);
    // rate 1e4/s: factor 1 + 0.01 ln 1e4 = 1.0921034.
    EXPECT_NEAR(y.yield(0.0, 1e4, 293.0), 337e6 * 1.0921034, 1e3);
    // T = 584 K: T* = 0.5, factor 0.5.
    EXPECT_NEAR(y.yield(0.0, 0.0, 584.0), 168.5e6, 1.0);
    // Rates below eps0 do not soften (log clamped), melt removes strength, below T0 no hardening.
    EXPECT_DOUBLE_EQ(y.yield(0.0, 0.5, 293.0), 337e6);
    EXPECT_DOUBLE_EQ(y.yield(0.0, 0.0, 900.0), 0.0);
    EXPECT_DOUBLE_EQ(y.yield(0.0, 0.0, 250.0), 337e6);
}

TEST(RadialReturn, ElasticStateIsUnchanged) {
    const Sym6 S{100e6, -50e6, -50e6, 10e6, 0, 0};
    const auto r = radial_return(al_jc(), S, 0.0, 27.3e9, 1e-8, 293.0);
    EXPECT_EQ(r.S, S);
    EXPECT_EQ(r.deps, 0.0);
}

TEST(RadialReturn, LandsOnTheRateDependentYieldSurface) {
    const YieldModel y = al_jc();
    const double G = 27.3e9, dt = 1e-8;
    const Sym6 S{800e6, -400e6, -400e6, 150e6, -60e6, 30e6};
    const double eps_p = 0.05;
    const auto r = radial_return(y, S, eps_p, G, dt, 350.0);
    ASSERT_GT(r.deps, 0.0);
    const double Y = y.yield(eps_p + r.deps, r.deps / dt, 350.0);
    EXPECT_NEAR(von_mises(r.S), Y, 1e-9 * Y);
    // Consistency: J_trial - 3 G deps = Y, and the deviator keeps its direction.
    EXPECT_NEAR(von_mises(S) - 3.0 * G * r.deps, Y, 1e-6 * Y);
    EXPECT_NEAR(r.S[3] / r.S[0], S[3] / S[0], 1e-12);
}

TEST(RadialReturn, PerfectPlasticityReturnsToA) {
    YieldModel y;
    y.kind = StrengthKind::ElasticPlastic;
    y.A = 100e6;
    const Sym6 S{300e6, -150e6, -150e6, 0, 0, 0};
    const auto r = radial_return(y, S, 0.0, 27.3e9, 1e-8, 293.0);
    EXPECT_NEAR(von_mises(r.S), 100e6, 1e-3);
    EXPECT_NEAR(r.deps, (450e6 - 100e6) / (3 * 27.3e9), 1e-15);
}

// A heated particle with m > 1 (theta = 1 - T*^m): states below A (1 - T*) take the early exit, states
// between it and the flow stress A theta are elastic too, and a state above it lands on the yield surface.
// By hand: T = 584 K gives T* = 0.5, theta = 1 - 0.5^1.34 = 0.60498, A theta = 203.88 MPa, A (1 - T*) =
// 168.5.
TEST(RadialReturn, HeatedElasticExitsAgreeWithTheFlowStress) {
    YieldModel y = al_jc();
    y.m = 1.34;
    const double G = 27.3e9, dt = 1e-8, T = 584.0;
    EXPECT_NEAR(y.yield(0.0, 0.0, T), 203.88e6, 0.01e6);
    for (const double J : {150e6, 190e6, 203e6}) {           // below A (1 - T*); two between it and A theta
        const Sym6 S{J / 1.5, -J / 3.0, -J / 3.0, 0, 0, 0};  // uniaxial deviator: von Mises = J
        ASSERT_NEAR(von_mises(S), J, 1e-6 * J);
        const auto r = radial_return(y, S, 0.0, G, dt, T);
        EXPECT_EQ(r.S, S) << J;
        EXPECT_EQ(r.deps, 0.0) << J;
    }
    const Sym6 S{250e6 / 1.5, -250e6 / 3.0, -250e6 / 3.0, 0, 0, 0};
    const auto r = radial_return(y, S, 0.0, G, dt, T);
    ASSERT_GT(r.deps, 0.0);
    EXPECT_NEAR(von_mises(r.S), y.yield(r.deps, r.deps / dt, T), 1e-6 * 203.88e6);
}

// The Newton start from the last step's increment (propagator) must not move the root: any guess, below,
// near or above it (an above-bracket guess is ignored), lands on the same yield surface as the default
// start, to the iteration's tolerance |g| <= 1e-12 J (here J = 1.04e9 Pa, so 1e-3 Pa in stress).
TEST(RadialReturn, NewtonStartDoesNotMoveTheRoot) {
    const YieldModel y = al_jc();
    const double G = 27.3e9, dt = 1e-8, eps_p = 0.05, T = 350.0;
    const Sym6 S{800e6, -400e6, -400e6, 150e6, -60e6, 30e6};
    const double pw0 = y.power(eps_p);
    const auto ref = radial_return(y, S, eps_p, pw0, G, dt, T);
    ASSERT_GT(ref.deps, 0.0);
    const double J = von_mises(S);
    for (const double f : {1e-6, 0.5, 0.999, 1.0, 1.001, 2.0, 1e3}) {
        const auto r = radial_return(y, S, eps_p, pw0, G, dt, T, f * ref.deps);
        EXPECT_NEAR(r.deps, ref.deps, 2e-12 * J / (3.0 * G)) << f;
        EXPECT_NEAR(von_mises(r.S), y.yield(eps_p + r.deps, r.deps / dt, T), 2e-12 * J) << f;
    }
}

// A particle that has flowed (eps_p = 0.5), given the trial stress whose root is d* = 4.5e-3 by
// construction: J = Y(eps_p + d*, d*/dt, T) + 3 G d*, with Y from YieldModel::yield (pow). d*/eps_p = 9e-3
// is inside the series range (1e-2), near its end where the series' terms matter most: an error in its
// coefficients up to x^4 would move the root by more than its tolerance, 2e-12 J / 3G ~ 1e-14 here.
TEST(RadialReturn, SeriesHardeningOfAFlowedParticleMatchesPow) {
    const YieldModel y = al_jc();
    const double G = 27.3e9, dt = 1e-8, eps_p = 0.5, T = 400.0, d_star = 4.5e-3;
    const double J = y.yield(eps_p + d_star, d_star / dt, T) + 3.0 * G * d_star;
    const Sym6 S{J / 1.5, -J / 3.0, -J / 3.0, 0, 0, 0};
    const auto r = radial_return(y, S, eps_p, G, dt, T);
    EXPECT_NEAR(r.deps, d_star, 2e-12 * J / (3.0 * G));
    EXPECT_NEAR(von_mises(r.S), y.yield(eps_p + r.deps, r.deps / dt, T), 2e-12 * J);
}

// The Newton step rule (a step below 1e-5 of the increment ends the iteration) against roots built by
// construction, as above: J = Y(eps_p + d*, d*/dt, T) + 3 G d* with Y from YieldModel::yield (pow), for
// increments inside the series range and beyond it, from the close starts the propagator gives (the last
// step's increment) and from the default start. Quadratic convergence puts the error after a step s at
// ~s^2 / d, so within 1e-10 d* (and the |g| test's 2e-12 J / 3G where that is larger).
TEST(RadialReturn, NewtonStepRuleLandsOnTheRoot) {
    const YieldModel y = al_jc();
    const double G = 27.3e9, dt = 1e-8, eps_p = 0.05, T = 350.0;
    for (const double d_star : {2e-6, 3e-5, 4e-4, 6e-3}) {
        const double J = y.yield(eps_p + d_star, d_star / dt, T) + 3.0 * G * d_star;
        const Sym6 S{J / 1.5, -J / 3.0, -J / 3.0, 0, 0, 0};
        const double tol = std::max(1e-10 * d_star, 2e-12 * J / (3.0 * G));
        for (const double f : {0.0, 0.9, 0.99, 0.999, 1.0001, 1.01}) {
            const auto r = radial_return(y, S, eps_p, y.power(eps_p), G, dt, T, f * d_star);
            EXPECT_NEAR(r.deps, d_star, tol) << d_star << " " << f;
            EXPECT_NEAR(von_mises(r.S), J - 3.0 * G * d_star, 3.0 * G * tol + 1e-15 * J)
                << d_star << " " << f;
        }
    }
}

// A particle starting to flow (eps_p = 0, no Newton start) 0.8 % past A: the rate term takes up the excess
// at d ~ 2 eps0 dt, 3000 times below the rate-free bound (J - A)/3G. The return starts from the rate-term
// bound and must still land on the flow stress; and a molten particle (T >= Tm, theta = 0) loses its whole
// deviator, deps = J / 3G (by hand: no flow stress).
TEST(RadialReturn, JustPastYieldAndMoltenCases) {
    const YieldModel y = al_jc();
    const double G = 27.3e9, dt = 5.5e-9, T = 293.0;
    const double J = 1.008 * y.A;
    const Sym6 S{J / 1.5, -J / 3.0, -J / 3.0, 0, 0, 0};
    const auto r = radial_return(y, S, 0.0, G, dt, T);
    ASSERT_GT(r.deps, y.eps0 * dt);  // the rate term is active
    ASSERT_LT(r.deps, 1e-3 * (J - y.A) / (3.0 * G));
    EXPECT_NEAR(von_mises(r.S), y.yield(r.deps, r.deps / dt, T), 2e-12 * J);
    EXPECT_NEAR(J - 3.0 * G * r.deps, y.yield(r.deps, r.deps / dt, T), 2e-12 * J);

    const auto molten = radial_return(y, S, 0.1, G, dt, 900.0);  // Tm = 875 K
    EXPECT_EQ(molten.S, (Sym6{0, 0, 0, 0, 0, 0}));
    EXPECT_DOUBLE_EQ(molten.deps, J / (3.0 * G));
}

// The effective total strain rate sqrt(2/3 D:D): an isochoric uniaxial stretch at rate r gives r, simple
// shear at rate g gives g / sqrt(3) (the von Mises equivalent rate), a rigid spin gives 0.
TEST(JohnsonCook, EffectiveTotalRateByHand) {
    const double r = 2.5e4;
    const double stretch[9] = {r, 0, 0, 0, -0.5 * r, 0, 0, 0, -0.5 * r};
    EXPECT_NEAR(effective_total_rate(stretch), r, 1e-10 * r);
    const double shear[9] = {0, r, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_NEAR(effective_total_rate(shear), r / std::sqrt(3.0), 1e-10 * r);
    const double spin[9] = {0, r, 0, -r, 0, 0, 0, 0, 0};
    EXPECT_EQ(effective_total_rate(spin), 0.0);
}

// material.rate = "total" (LS-DYNA VP = 0): the yield stress is scaled by the factor of the total rate
// before the return, so the returned state lies on R (A + B eps^n) theta whatever the plastic increment.
TEST(RadialReturn, TotalRateScalesTheYieldSurface) {
    const YieldModel y = al_jc();
    const double R = y.rate_factor(1e4);
    EXPECT_NEAR(R, 1.0921034, 1e-7);  // as in ValuesByHand
    EXPECT_EQ(y.rate_factor(0.5), 1.0);
    const YieldModel s = y.with_rate_factor(R);
    // Any plastic rate: the scaled model has no rate term of its own.
    EXPECT_NEAR(s.yield(0.1, 1e6, 400.0), R * y.yield(0.1, 0.0, 400.0), 1e-9 * y.yield(0.1, 0.0, 400.0));
    const double G = 27.3e9, dt = 1e-8, eps_p = 0.05;
    const Sym6 trial{900e6, -450e6, -450e6, 0, 0, 0};  // J = 1350 MPa, far above yield
    const auto rs = radial_return(s, trial, eps_p, G, dt, 293.0);
    const double J = std::sqrt(1.5 * ddot_self(rs.S));
    EXPECT_NEAR(J, R * y.hardening(eps_p + rs.deps), 1e-6 * J);
    EXPECT_NEAR(1350e6 - 3.0 * G * rs.deps, J, 1e-6 * J);
    // The plastic-rate return of the same trial lands on its own rate factor, 1 + C ln(deps / dt).
    const auto rp = radial_return(y, trial, eps_p, G, dt, 293.0);
    const double Jp = std::sqrt(1.5 * ddot_self(rp.S));
    EXPECT_NEAR(Jp, y.yield(eps_p + rp.deps, rp.deps / dt, 293.0), 1e-6 * Jp);
}
