/** @file
 *  @brief CSV and JSON result files. */
#include "io/results_writer.hpp"

#include "core/build_id.hpp"

#include <fmt/format.h>

#include <sys/resource.h>

#include "io/atomic_file.hpp"

namespace fragsph {

std::string census_csv(const std::vector<CensusRow>& history) {
    std::string out = "t,n_fragments,largest_fraction,m2_over_m1\n";
    for (const auto& row : history)
        out += fmt::format("{},{},{},{}\n", row.t, row.census.n_fragments, row.census.largest_fraction,
                           row.census.m2_over_m1);
    return out;
}

std::string fragments_csv(const FragmentCatalog& cat) {
    std::string out = "id,mass,particles,x,y,z,vx,vy,vz\n";
    for (std::size_t k = 0; k < cat.fragments.size(); ++k) {
        const Fragment& f = cat.fragments[k];
        out += fmt::format("{},{},{},{},{},{},{},{},{}\n", k, f.mass, f.particles, f.com.x(), f.com.y(),
                           f.com.z(), f.velocity.x(), f.velocity.y(), f.velocity.z());
    }
    return out;
}

nlohmann::json summary_json(const RunResult& r, const RunConfig& cfg) {
    nlohmann::json j;
    j["N"] = r.n_particles;
    j["build"] = build_id();  // which code produced the run (studies check their stores with it)
    j["m_tot"] = r.total_mass;
    j["steps"] = r.steps;
    j["t_end"] = r.t_end;
    j["stop_reason"] = r.stop_reason;
    j["wall_seconds"] = r.wall_seconds;
    const double ps = static_cast<double>(r.n_particles) * static_cast<double>(r.steps);
    j["particle_steps_per_second"] = r.wall_seconds > 0.0 ? ps / r.wall_seconds : 0.0;
    // Rate evaluations (neighbour pass pairs): one a step, two with the leapfrog, so the two integrators'
    // throughput compares per evaluation; the evaluation at t = 0 is not counted.
    const long evals = r.steps * (cfg.prop.integrator == Integrator::Leapfrog ? 2 : 1);
    j["evaluations"] = evals;
    j["particle_evaluations_per_second"] =
        r.wall_seconds > 0.0
            ? static_cast<double>(r.n_particles) * static_cast<double>(evals) / r.wall_seconds
            : 0.0;
    j["n_fragments"] = r.census.n_fragments;
    j["largest_fraction"] = r.census.largest_fraction;
    j["m2_over_m1"] = r.census.m2_over_m1;
    j["failed_fraction"] = r.failed_fraction;
    j["energy_initial"] = r.energy_initial;
    j["energy_final"] = r.energy_final;
    j["mean_neighbors"] = r.mean_neighbors;
    j["plane_reflections"] = r.plane_reflections;
    j["list_rebuilds"] = r.list_rebuilds;
    if (!r.h_ratio.empty())
        j["h_over_h0"] = {{"min", r.h_ratio[0]}, {"mean", r.h_ratio[1]}, {"max", r.h_ratio[2]}};
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    j["peak_memory_bytes"] = static_cast<double>(ru.ru_maxrss) * 1024.0;  // whole process, Linux reports KiB
    const MemoryUse& m = r.memory;
    j["heap_bytes"] = {{"particles", m.particles},           {"step_start", m.step_start},
                       {"neighbor_lists", m.neighbor_lists}, {"pair_data", m.pair_data},
                       {"pass_records", m.pass_records},     {"cell_grid", m.cell_grid},
                       {"list_guard", m.list_guard},         {"total", m.total()}};
    j["impact_velocity"] = cfg.velocity;
    j["lattice"] = cfg.body.lattice;
    j["particle_mass"] = r.particle_mass;
    nlohmann::json t;
    for (std::size_t p = 0; p < static_cast<std::size_t>(Phase::Count); ++p)
        t[std::string(kPhaseNames[p])] = r.timers.seconds(static_cast<Phase>(p));
    j["phase_seconds"] = t;
    return j;
}

namespace {
/// The values as raw bytes (native byte order: float64, or one byte a flag), written atomically.
template <class T>
void write_raw(const std::string& path, const std::vector<T>& v) {
    write_atomic(path, std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)));
}
}  // namespace

void write_results(const std::string& dir, const RunResult& r, const RunConfig& cfg) {
    write_atomic(dir + "/census.csv", census_csv(r.history));
    write_atomic(dir + "/fragments.csv", fragments_csv(r.catalog));
    if (cfg.final_state) {
        write_raw(dir + "/final_state.bin", r.final_positions);
        // With a variable h, each particle's h beside its position: a clustering tied to the support
        // (link h_i + h_j = 2 h_ij) needs it.
        if (!r.final_h.empty()) write_raw(dir + "/final_h.bin", r.final_h);
        // The spall flags (one byte each): fragment rules that cut the links of failed particles need them.
        write_raw(dir + "/final_failed.bin", r.final_failed);
    }
    // Last: its presence marks a finished run (the study's result store relies on it).
    write_atomic(dir + "/summary.json", summary_json(r, cfg).dump(2) + "\n");
}

}  // namespace fragsph
