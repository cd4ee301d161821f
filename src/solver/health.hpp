/** @file
 *  @brief Health check of the particle state: the first non-finite (or non-positive density) value, with
 *  its particle and field, so a blown-up run stops with a precise message. */
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "core/particles.hpp"

namespace fragsph {

struct HealthIssue {
    std::size_t particle = 0;
    std::string field;
    double value = 0.0;
};

/// Thrown by the propagator when the state goes non-finite (exit code 3 in the CLI).
class NonFiniteError : public std::runtime_error {
public:
    NonFiniteError(long step, double time, const HealthIssue& h);
    long step;
    HealthIssue issue;
};

/// Scans the real particles; returns the lowest-index offender, if any.
std::optional<HealthIssue> check_health(const Particles& P);

}  // namespace fragsph
