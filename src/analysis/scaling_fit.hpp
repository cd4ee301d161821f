/** @file
 *  @brief Finite-size scaling of the critical velocity (paper eq. 16): V_c^2(N) = V_c^2(inf) + A' N^(-1/(3
 * nu)), for several strain-rate regimes. Two methods:
 *  - "paper": straight lines log(V_c^2 - V_inf^2) = log A' - lambda log N, V_inf chosen to minimise the
 * residual (per regime, and shared: the summed residual of the separate lines); nu = 1/(3 lambda). At the
 * shared V_inf nu is the mean of the regimes' values and nu_err half their spread (on Table 2 this gives the
 * paper's 0.459 +- 0.015 at V_inf = 0.446 km/s).
 *  - "nlls": one nonlinear least-squares fit with shared V_inf and lambda and one A' per regime
 *    (Levenberg-Marquardt), weighted by the V_c errors when given; standard errors from the covariance.
 *  Both are repeated on V_c values drawn from their errors (a parametric bootstrap). Units are the caller's.
 */
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fragsph {

struct RegimeSeries {
    std::string name;         ///< e.g. "vc_high"
    std::vector<double> vc;   ///< critical velocity at each N; NaN where this regime was not measured
    std::vector<double> err;  ///< its uncertainty (empty or zeros: unweighted)
};

struct RegimeFit {
    std::string name;
    double vc_inf = 0.0;  ///< this regime's own best V_inf (paper method) or the shared one (nlls)
    double nu = 0.0, nu_err = 0.0;
    double A = 0.0;  ///< A' (units of V^2)
};

struct ScalingFit {
    double vc_inf = 0.0, vc_inf_err = 0.0;
    double nu = 0.0, nu_err = 0.0;
    std::vector<RegimeFit> regimes;
    double boot_vc_inf_err = 0.0, boot_nu_err = 0.0;  ///< spread over the parametric bootstrap
    bool ok = true;
    std::string note;
};

/// The paper's procedure. Needs at least 3 sizes per regime (a regime's NaN sizes are left out of its line).
ScalingFit fit_paper(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes,
                     int bootstrap = 200, std::uint64_t seed = 7);

/// Joint nonlinear least squares. Needs more data points than the 2 + regimes parameters.
ScalingFit fit_nlls(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes,
                    int bootstrap = 200, std::uint64_t seed = 7);

}  // namespace fragsph
