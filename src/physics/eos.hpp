/** @file
 *  @brief Equations of state p(rho, e). Mie-Grueneisen with a linear Us-up Hugoniot in the form LS-DYNA
 *  uses (*EOS_GRUNEISEN with S2 = S3 = a = 0), and a linear (bulk modulus) EOS. */
#pragma once

#include <algorithm>
#include <cmath>

namespace fragsph {

/// Mie-Grueneisen EOS. rho0 [kg/m^3], c0 [m/s], s [-] (Us = c0 + s up), gamma0 [-] (Gamma0 rho0 constant).
struct MieGruneisen {
    double rho0, c0, s, gamma0;
    bool operator==(const MieGruneisen&) const = default;

    /// Pressure [Pa] at density rho [kg/m^3] and specific internal energy e [J/kg], mu = rho/rho0 - 1.
    /// Compression: rho0 c0^2 mu [1 + (1 - Gamma0/2) mu] / [1 - (s-1) mu]^2 + Gamma0 rho0 e;
    /// tension: rho0 c0^2 mu + Gamma0 rho0 e.
    double pressure(double rho, double e) const {
        const double mu = rho / rho0 - 1.0;
        const double K = rho0 * c0 * c0;
        if (mu <= 0.0) return K * mu + gamma0 * rho0 * e;
        const double den = 1.0 - (s - 1.0) * mu;
        return K * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu) / (den * den) + gamma0 * rho0 * e;
    }

    /// Square of the bulk sound speed [m^2/s^2]: (dp/drho)_e + p/rho^2 (dp/de)_rho, floored at (c0/10)^2.
    double bulk_c2(double rho, double e) const { return bulk_c2_at(rho, pressure(rho, e)); }

    /// bulk_c2 with the pressure p = pressure(rho, e) already formed (the constitutive update has it: the
    /// same value, so the same result, without the EOS a second time).
    double bulk_c2_at(double rho, double p) const {
        const double mu = rho / rho0 - 1.0;
        const double K = rho0 * c0 * c0;
        double dpdmu = K;
        if (mu > 0.0) {
            const double b = 1.0 - 0.5 * gamma0, c = s - 1.0, den = 1.0 - c * mu;
            dpdmu = K * ((1.0 + 2.0 * b * mu) * den + 2.0 * c * mu * (1.0 + b * mu)) / (den * den * den);
        }
        const double c2 = dpdmu / rho0 + p / (rho * rho) * gamma0 * rho0;
        return std::max(c2, 0.01 * c0 * c0);
    }
};

/// Linear EOS p = rho0 c0^2 (rho/rho0 - 1) (isothermal, energy-independent).
struct LinearEos {
    double rho0, c0;
    bool operator==(const LinearEos&) const = default;
    double pressure(double rho, double /*e*/) const { return rho0 * c0 * c0 * (rho / rho0 - 1.0); }
    double bulk_c2(double /*rho*/, double /*e*/) const { return c0 * c0; }
    double bulk_c2_at(double /*rho*/, double /*p*/) const { return c0 * c0; }
};

}  // namespace fragsph
