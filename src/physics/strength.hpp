/** @file
 *  @brief Yield models and the radial-return (J2) plastic correction of the deviatoric stress. */
#pragma once

#include <cmath>

#include "core/tensor.hpp"

namespace fragsph {

enum class StrengthKind { JohnsonCook, ElasticPlastic, None };  // in the order of material.strength's words

/// The strain rate of the Johnson-Cook rate term, in the order of material.rate's words: the equivalent
/// plastic strain rate of the return itself (Johnson & Cook 1983, the paper's eq. 15), or the effective
/// total strain rate sqrt(2/3 D:D) of the velocity gradient, known before the return (LS-DYNA
/// *MAT_JOHNSON_COOK at its default VP = 0, "scale yield stress").
enum class RateMeasure { Plastic, Total };

/// Johnson-Cook flow stress Y = (A + B eps_p^n)(1 + C ln eps*)(1 - T*^m), eps* = rate/eps0 with the log
/// clamped at eps* >= 1, T* = (T - T0)/(Tm - T0) clamped to [0, 1] (Johnson & Cook 1983).
/// With kind == ElasticPlastic, Y = A (elastic-perfectly-plastic).
struct YieldModel {
    StrengthKind kind = StrengthKind::JohnsonCook;
    double A = 0, B = 0, n = 1, C = 0, m = 1;  // [Pa], [Pa], [-], [-], [-]
    double Tm = 1, T0 = 0;                     // [K]
    double eps0 = 1;                           // reference plastic strain rate [1/s]
    RateMeasure rate_measure = RateMeasure::Plastic;
    bool operator==(const YieldModel&) const = default;

    /// eps_p^n [-], 0 at eps_p <= 0: the one pow of the elastic check.
    double power(double eps_p) const { return eps_p > 0.0 ? std::pow(eps_p, n) : 0.0; }
    /// The strain-hardening factor A + B eps_p^n [Pa].
    double hardening(double eps_p) const { return A + B * power(eps_p); }

    /// The rate factor 1 + C ln(rate / eps0), 1 at rate <= eps0 [-].
    double rate_factor(double rate) const {
        const double x = rate / eps0;
        return x > 1.0 ? 1.0 + C * std::log(x) : 1.0;
    }
    /// The model whose flow stress is this one's at the rate factor R, for any plastic rate: A and B scaled
    /// by R, no rate term of its own. With RateMeasure::Total the factor is known before the return, and
    /// the return runs on this model.
    YieldModel with_rate_factor(double R) const {
        YieldModel y = *this;
        y.A *= R, y.B *= R, y.C = 0.0;
        return y;
    }

    /// Flow stress [Pa] at plastic strain eps_p [-], plastic strain rate rate [1/s], temperature T [K].
    double yield(double eps_p, double rate, double T) const {
        if (kind == StrengthKind::ElasticPlastic) return A;
        const double hard = hardening(eps_p);
        const double rf = rate_factor(rate);
        const double ts = (T - T0) / (Tm - T0);
        const double tf = ts <= 0.0 ? 1.0 : (ts >= 1.0 ? 0.0 : 1.0 - (m == 1.0 ? ts : std::pow(ts, m)));
        return hard * rf * tf;
    }
};

/// The effective total strain rate sqrt(2/3 D:D) [1/s] of a velocity gradient L (dv_a/dx_b, row-major),
/// D = (L + L^T)/2: the rate LS-DYNA's Johnson-Cook scales its yield stress with at VP = 0. For an
/// isochoric uniaxial stretch at rate r it is r.
inline double effective_total_rate(const double (&L)[9]) {
    double dd = 0.0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            const double d = 0.5 * (L[3 * a + b] + L[3 * b + a]);
            dd += d * d;
        }
    return std::sqrt(2.0 / 3.0 * dd);
}

/// Result of a radial return.
struct ReturnResult {
    Sym6 S;             ///< corrected deviatoric stress [Pa]
    double deps = 0.0;  ///< plastic strain increment [-]
};

/// Radial return of a trial deviatoric stress S_trial [Pa] onto the yield surface, solving
/// J_trial - 3 G deps = Y(eps_p + deps, deps/dt, T) for deps (bracketed Newton; rate-dependent yield
/// makes it nonlinear). G shear modulus [Pa], dt step [s], T temperature [K].
ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double G, double dt,
                           double T);

/// The same with pw0 = ym.power(eps_p) given: callers that keep it per particle (it changes only while the
/// particle flows) skip the pow of the elastic check. Results are identical. deps_guess > 0 starts the
/// Newton iteration there instead of at the rate-free estimate: the last step's increment of a flowing
/// particle is close, so the iteration converges in fewer steps (same tolerance; the root differs at
/// round-off only). The iteration ends at |g| <= 1e-12 J or once a Newton step is below 1e-5 of the
/// increment (its error then ~1e-10 of it), which spares most returns their third evaluation.
ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G,
                           double dt, double T, double deps_guess = 0.0);

}  // namespace fragsph
