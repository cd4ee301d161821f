/** @file
 *  @brief Named wall-clock timers for the phases of a step. */
#pragma once

#include <array>
#include <chrono>
#include <string_view>

namespace fragsph {

enum class Phase {
    Ghosts,
    Neighbors,
    GradientPass,
    Constitutive,
    ForcePass,
    Integrate,
    Fracture,
    Health,
    Count
};

inline constexpr std::array<std::string_view, static_cast<std::size_t>(Phase::Count)> kPhaseNames = {
    "ghosts", "neighbors", "gradient_pass", "constitutive", "force_pass", "integrate", "fracture", "health"};

class Timers {
public:
    /// Times a scope into phase p.
    class Scope {
    public:
        Scope(Timers& t, Phase p) : t_(t), p_(p), start_(std::chrono::steady_clock::now()) {}
        ~Scope() {
            t_.seconds_[static_cast<std::size_t>(p_)] +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        }

    private:
        Timers& t_;
        Phase p_;
        std::chrono::steady_clock::time_point start_;
    };
    Scope scope(Phase p) { return Scope(*this, p); }
    double seconds(Phase p) const { return seconds_[static_cast<std::size_t>(p)]; }

private:
    std::array<double, static_cast<std::size_t>(Phase::Count)> seconds_{};
};

}  // namespace fragsph
