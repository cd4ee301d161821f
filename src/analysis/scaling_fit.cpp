/** @file
 *  @brief Finite-size-scaling fits. */
#include "analysis/scaling_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

namespace fragsph {

namespace {

struct Line {
    double slope = 0, intercept = 0, ssr = 0, slope_se = 0;
    bool ok = false;
};

/// Least-squares line y = intercept + slope x, with the slope's standard error.
Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    Line L;
    const std::size_t n = x.size();
    if (n < 2) return L;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
    mx /= static_cast<double>(n), my /= static_cast<double>(n);
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
    if (sxx <= 0) return L;
    L.slope = sxy / sxx;
    L.intercept = my - L.slope * mx;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = y[i] - L.intercept - L.slope * x[i];
        L.ssr += r * r;
    }
    L.slope_se = n > 2 ? std::sqrt(L.ssr / static_cast<double>(n - 2) / sxx) : 0.0;
    L.ok = true;
    return L;
}

/// The log-log line of one regime at a trial V_inf (infinite residual when V_inf >= some V_c). A NaN V_c
/// is a size this regime was not measured at.
Line regime_line(const std::vector<double>& N, const std::vector<double>& vc, double vinf) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < N.size(); ++i) {
        if (std::isnan(vc[i])) continue;
        const double d = vc[i] * vc[i] - vinf * vinf;
        if (d <= 0) return Line{0, 0, INFINITY, 0, false};
        x.push_back(std::log(N[i])), y.push_back(std::log(d));
    }
    return fit_line(x, y);
}

/// Minimises f on (0, hi): the lowest interior local minimum of a 2000-point grid, refined by golden
/// section. V_inf -> 0 is the trivial pure power law; on the paper's Table 2 the log-space residual of its
/// low-rate regime is nearly as small there as at its interior minimum 0.4437 km/s, which is the one the
/// paper reports. Without an interior minimum the grid's global minimum is used.
template <class F>
double minimise(F&& f, double hi) {
    const int n = 2000;
    std::vector<double> fv(n);
    for (int k = 0; k < n; ++k) fv[static_cast<std::size_t>(k)] = f(hi * k / n);
    int best = -1;
    for (int k = 1; k + 1 < n; ++k) {
        const auto u = static_cast<std::size_t>(k);
        if (fv[u] < fv[u - 1] && fv[u] <= fv[u + 1] &&
            (best < 0 || fv[u] < fv[static_cast<std::size_t>(best)]))
            best = k;
    }
    if (best < 0) best = static_cast<int>(std::min_element(fv.begin(), fv.end()) - fv.begin());
    double a = hi * std::max(best - 1, 0) / n, b = std::min(hi * (1 - 1e-12), hi * (best + 1) / n);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 80; ++it) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (f(c) < f(d))
            b = d;
        else
            a = c;
    }
    return 0.5 * (a + b);
}

double min_vc(const std::vector<RegimeSeries>& regimes) {
    double m = INFINITY;
    for (const auto& r : regimes)
        for (double v : r.vc)
            if (!std::isnan(v)) m = std::min(m, v);
    return m;
}

double nu_of(double lambda) {
    return 1.0 / (3.0 * lambda);
}

ScalingFit paper_once(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes) {
    ScalingFit out;
    const double hi = min_vc(regimes);
    auto total = [&](double v) {
        double s = 0;
        for (const auto& r : regimes) s += regime_line(N, r.vc, v).ssr;
        return s;
    };
    out.vc_inf = minimise(total, hi);
    double nu_sum = 0, nu_min = INFINITY, nu_max = -INFINITY;
    for (const auto& r : regimes) {
        RegimeFit rf;
        rf.name = r.name;
        rf.vc_inf = minimise([&](double v) { return regime_line(N, r.vc, v).ssr; }, hi);
        const Line own = regime_line(N, r.vc, rf.vc_inf);
        const Line shared = regime_line(N, r.vc, out.vc_inf);
        rf.nu = nu_of(-own.slope);
        rf.nu_err = own.slope_se / (3.0 * own.slope * own.slope);
        rf.A = std::exp(shared.intercept);
        const double nu_shared = nu_of(-shared.slope);
        nu_sum += nu_shared, nu_min = std::min(nu_min, nu_shared), nu_max = std::max(nu_max, nu_shared);
        out.regimes.push_back(rf);
    }
    out.nu = nu_sum / static_cast<double>(regimes.size());
    out.nu_err = regimes.size() > 1
                     ? 0.5 * (nu_max - nu_min)
                     : regime_line(N, regimes[0].vc, out.vc_inf).slope_se /
                           (3.0 * std::pow(regime_line(N, regimes[0].vc, out.vc_inf).slope, 2));
    // V_inf uncertainty: the spread of the regimes' own optima.
    double lo = INFINITY, up = -INFINITY;
    for (const auto& r : out.regimes) lo = std::min(lo, r.vc_inf), up = std::max(up, r.vc_inf);
    out.vc_inf_err = 0.5 * (up - lo);
    return out;
}

ScalingFit nlls_once(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes,
                     const ScalingFit& start) {
    ScalingFit out;
    const std::size_t R = regimes.size(), P = 2 + R;
    std::vector<double> n_, y, w;
    std::vector<std::size_t> reg;
    for (std::size_t r = 0; r < R; ++r)
        for (std::size_t i = 0; i < N.size(); ++i) {
            if (std::isnan(regimes[r].vc[i])) continue;  // not measured at this size
            n_.push_back(N[i]);
            y.push_back(regimes[r].vc[i] * regimes[r].vc[i]);
            const double e = i < regimes[r].err.size() ? regimes[r].err[i] : 0.0;
            w.push_back(e > 0 ? 1.0 / (2.0 * regimes[r].vc[i] * e) : 1.0);  // 1/sigma(V_c^2)
            reg.push_back(r);
        }
    const std::size_t M = y.size();
    if (M <= P) {
        out.ok = false;
        out.note = "fewer data points than parameters";
        return out;
    }
    // theta = (V_inf^2, lambda, log A'_1..R)
    Eigen::VectorXd th(static_cast<Eigen::Index>(P));
    th(0) = start.vc_inf * start.vc_inf;
    th(1) = 1.0 / (3.0 * start.nu);
    for (std::size_t r = 0; r < R; ++r)
        th(static_cast<Eigen::Index>(2 + r)) = std::log(std::max(start.regimes[r].A, 1e-30));
    auto residuals = [&](const Eigen::VectorXd& t, Eigen::VectorXd& res, Eigen::MatrixXd* J) {
        res.resize(static_cast<Eigen::Index>(M));
        if (J) J->setZero(static_cast<Eigen::Index>(M), static_cast<Eigen::Index>(P));
        for (std::size_t k = 0; k < M; ++k) {
            const double a = std::exp(t(static_cast<Eigen::Index>(2 + reg[k]))), p = std::pow(n_[k], -t(1));
            const double model = t(0) + a * p;
            const auto kk = static_cast<Eigen::Index>(k);
            res(kk) = w[k] * (y[k] - model);
            if (J) {
                (*J)(kk, 0) = -w[k];
                (*J)(kk, 1) = w[k] * a * p * std::log(n_[k]);
                (*J)(kk, static_cast<Eigen::Index>(2 + reg[k])) = -w[k] * a * p;
            }
        }
    };
    Eigen::VectorXd res;
    Eigen::MatrixXd J;
    residuals(th, res, &J);
    double lambda = 1e-3, cost = res.squaredNorm();
    for (int it = 0; it < 200; ++it) {
        const Eigen::MatrixXd JtJ = J.transpose() * J;
        Eigen::MatrixXd A = JtJ;
        A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
        const Eigen::VectorXd step = A.ldlt().solve(-J.transpose() * res);
        Eigen::VectorXd trial = th + step, r2;
        residuals(trial, r2, nullptr);
        if (r2.allFinite() && r2.squaredNorm() < cost) {
            th = trial, cost = r2.squaredNorm(), lambda = std::max(lambda / 3, 1e-12);
            residuals(th, res, &J);
            if (step.norm() <= 1e-12 * (th.norm() + 1e-12)) break;
        } else {
            lambda *= 4;
            if (lambda > 1e12) break;
        }
    }
    const double s2 = cost / static_cast<double>(M - P);
    const Eigen::MatrixXd cov = (J.transpose() * J).inverse() * s2;
    const double v2 = th(0);
    out.ok = v2 > 0 && th(1) > 0;
    out.vc_inf = std::sqrt(std::max(v2, 0.0));
    out.vc_inf_err = out.vc_inf > 0 ? std::sqrt(std::max(cov(0, 0), 0.0)) / (2 * out.vc_inf) : 0.0;
    out.nu = nu_of(th(1));
    out.nu_err = std::sqrt(std::max(cov(1, 1), 0.0)) / (3 * th(1) * th(1));
    for (std::size_t r = 0; r < R; ++r)
        out.regimes.push_back({regimes[r].name, out.vc_inf, out.nu, out.nu_err,
                               std::exp(th(static_cast<Eigen::Index>(2 + r)))});
    if (!out.ok) out.note = "V_inf^2 or lambda came out non-positive";
    return out;
}

/// Repeats a fit on V_c values drawn from N(vc, err) and returns the spread of V_inf and nu.
template <class Fit>
void parametric_bootstrap(ScalingFit& f, const std::vector<RegimeSeries>& regimes, int B, std::uint64_t seed,
                          Fit&& fit) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<double> vs, nus;
    bool any_err = false;
    for (const auto& r : regimes)
        for (double e : r.err) any_err = any_err || e > 0;
    if (!any_err || B <= 1) return;
    for (int b = 0; b < B; ++b) {
        std::vector<RegimeSeries> pert = regimes;
        for (auto& r : pert)
            for (std::size_t i = 0; i < r.vc.size(); ++i)
                if (i < r.err.size()) r.vc[i] += r.err[i] * gauss(rng);
        const ScalingFit g = fit(pert);
        if (g.ok && std::isfinite(g.vc_inf) && std::isfinite(g.nu))
            vs.push_back(g.vc_inf), nus.push_back(g.nu);
    }
    auto sd = [](const std::vector<double>& x) {
        if (x.size() < 2) return 0.0;
        double m = 0, s = 0;
        for (double v : x) m += v;
        m /= static_cast<double>(x.size());
        for (double v : x) s += (v - m) * (v - m);
        return std::sqrt(s / static_cast<double>(x.size() - 1));
    };
    f.boot_vc_inf_err = sd(vs), f.boot_nu_err = sd(nus);
}

bool enough(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes, ScalingFit& f) {
    if (regimes.empty() || N.size() < 3) {
        f.ok = false, f.note = "need at least 3 sizes and one regime";
        return false;
    }
    for (const auto& r : regimes) {
        if (r.vc.size() != N.size()) {
            f.ok = false, f.note = "regime " + r.name + " does not have one V_c per N";
            return false;
        }
        if (std::count_if(r.vc.begin(), r.vc.end(), [](double v) { return !std::isnan(v); }) < 3) {
            f.ok = false, f.note = "regime " + r.name + " has fewer than 3 sizes";
            return false;
        }
    }
    return true;
}

}  // namespace

ScalingFit fit_paper(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes, int bootstrap,
                     std::uint64_t seed) {
    ScalingFit f;
    if (!enough(N, regimes, f)) return f;
    f = paper_once(N, regimes);
    parametric_bootstrap(f, regimes, bootstrap, seed,
                         [&](const std::vector<RegimeSeries>& r) { return paper_once(N, r); });
    return f;
}

ScalingFit fit_nlls(const std::vector<double>& N, const std::vector<RegimeSeries>& regimes, int bootstrap,
                    std::uint64_t seed) {
    ScalingFit f;
    if (!enough(N, regimes, f)) return f;
    const ScalingFit start = paper_once(N, regimes);
    f = nlls_once(N, regimes, start);
    parametric_bootstrap(f, regimes, bootstrap, seed,
                         [&](const std::vector<RegimeSeries>& r) { return nlls_once(N, r, start); });
    return f;
}

}  // namespace fragsph
