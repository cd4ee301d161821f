/** @file
 *  @brief State health check. */
#include "solver/health.hpp"

#include <fmt/format.h>
#include <cmath>

namespace fragsph {

NonFiniteError::NonFiniteError(long step_, double time, const HealthIssue& h)
    : std::runtime_error(
          fmt::format("non-finite state at step {} (t = {:.6g} s): particle {} field '{}' = {}", step_, time,
                      h.particle, h.field, h.value)),
      step(step_),
      issue(h) {}

std::optional<HealthIssue> check_health(const Particles& P) {
    const std::size_t n = P.n_real;
    std::size_t bad = n;
#pragma omp parallel for reduction(min : bad) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        bool ok = std::isfinite(P.r.x[i]) && std::isfinite(P.r.y[i]) && std::isfinite(P.r.z[i]) &&
                  std::isfinite(P.v.x[i]) && std::isfinite(P.v.y[i]) && std::isfinite(P.v.z[i]) &&
                  std::isfinite(P.rho[i]) && P.rho[i] > 0.0 && std::isfinite(P.e[i]) && std::isfinite(P.p[i]);
        for (int c = 0; c < 6; ++c) ok = ok && std::isfinite(P.S.c[c][i]);
        if (!ok && i < bad) bad = i;
    }
    if (bad == n) return std::nullopt;
    const std::size_t i = bad;
    auto issue = [&](const char* f, double v) { return HealthIssue{i, f, v}; };
    if (!std::isfinite(P.r.x[i])) return issue("position.x", P.r.x[i]);
    if (!std::isfinite(P.r.y[i])) return issue("position.y", P.r.y[i]);
    if (!std::isfinite(P.r.z[i])) return issue("position.z", P.r.z[i]);
    if (!std::isfinite(P.v.x[i])) return issue("velocity.x", P.v.x[i]);
    if (!std::isfinite(P.v.y[i])) return issue("velocity.y", P.v.y[i]);
    if (!std::isfinite(P.v.z[i])) return issue("velocity.z", P.v.z[i]);
    if (!(std::isfinite(P.rho[i]) && P.rho[i] > 0.0)) return issue("density", P.rho[i]);
    if (!std::isfinite(P.e[i])) return issue("internal_energy", P.e[i]);
    if (!std::isfinite(P.p[i])) return issue("pressure", P.p[i]);
    static const char* names[6] = {"stress.xx", "stress.yy", "stress.zz",
                                   "stress.xy", "stress.xz", "stress.yz"};
    for (int c = 0; c < 6; ++c)
        if (!std::isfinite(P.S.c[c][i])) return issue(names[c], P.S.c[c][i]);
    return std::nullopt;
}

}  // namespace fragsph
