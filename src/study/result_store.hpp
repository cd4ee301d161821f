/** @file
 *  @brief The study's result store: one directory per run under <out>/runs/<key>/, keyed by its deck.
 *  A run is finished when summary.json exists (written last and atomically by the run), failed when
 *  error.json exists. Restarting a study skips finished and failed runs, so nothing finished is lost. */
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/ensemble_stats.hpp"

namespace fragsph {

enum class RunStatus { Pending, Done, Failed };

class ResultStore {
public:
    explicit ResultStore(std::string out_dir) : out_(std::move(out_dir)) {}

    std::string run_dir(const std::string& key) const { return out_ + "/runs/" + key; }
    RunStatus status(const std::string& key) const;

    /// The run's result re-clustered with each link length [lattice periods]; nullopt if not finished.
    /// Fragment sizes come from fragments.json (a few kB, against final_state.bin's 24 bytes a particle) for
    /// the links it records; any other link is clustered from final_state.bin, without re-running, and added
    /// to fragments.json. So a store kept without final_state.bin reports the same study.json for the
    /// recorded links, and throws, naming the run and the link, for any other. With build, also the build
    /// that produced the run (summary.json "build"; "unrecorded" for runs of builds before it was recorded).
    std::optional<std::vector<MemberResult>> load(const std::string& key, const std::vector<double>& links,
                                                  std::string* build = nullptr) const;

    /// The run's own final census (its link, the study's first) from summary.json; nullopt if not finished.
    struct FinalCensus {
        double m2_over_m1 = 0.0;        ///< (M2/M1)/m_tot, largest fragment excluded
        double largest_fraction = 1.0;  ///< the largest fragment's mass / m_tot
    };
    std::optional<FinalCensus> final_census(const std::string& key) const;

    /// Records a failure (exit code and the run's last stderr lines) in error.json.
    void record_failure(const std::string& key, int exit_code, const std::string& stderr_tail) const;

    const std::string& out_dir() const { return out_; }

private:
    std::string out_;
};

}  // namespace fragsph
