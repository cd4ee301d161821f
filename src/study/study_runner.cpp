/** @file
 *  @brief Study rounds, refinement and report. */
#include "study/study_runner.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "io/atomic_file.hpp"
#include "io/config_builder.hpp"
#include "io/deck.hpp"
#include "study/executor.hpp"
#include "study/plan.hpp"
#include "study/result_store.hpp"
#include "study/study_report.hpp"

namespace fragsph {

namespace {

/// The resolved run deck of a planned run: base deck, the study's [set], the run's own keys.
std::string resolved_run_deck(const StudyConfig& sc, const RunSpec& r, const std::string& dir) {
    Deck d = Deck::from_text(sc.base_deck_text, sc.base_origin);
    for (const auto& o : r.overrides) d.set(o);
    d.set("output.dir=\"" + dir + "\"");
    d.resolve();
    return prepare_run(d).deck.resolved_text();  // validated, with the "auto" values filled in
}

double base_lattice(const StudyConfig& sc) {
    Deck d = Deck::from_text(sc.base_deck_text, sc.base_origin);
    for (const auto& s : sc.sets) d.set(s);
    d.resolve();
    return d.number("body.lattice");
}

/// The refinement's bounds: the coarse velocities widened by two of their end spacings on each side.
RefineLimits refine_limits(const StudyConfig& sc) {
    RefineLimits lim;
    lim.refine_to = sc.refine_to;
    std::vector<double> v(sc.velocities);
    std::sort(v.begin(), v.end());
    if (v.empty()) return lim;
    const std::size_t n = v.size();
    lim.v_min = n > 1 ? v[0] - 2.0 * (v[1] - v[0]) : v[0];
    lim.v_max = n > 1 ? v[n - 1] + 2.0 * (v[n - 1] - v[n - 2]) : v[0];
    return lim;
}

/// Finished runs in the store that the plan no longer visits (another refinement, more members before,
/// another deck): they stay in the store, and are listed so that a reader knows the report is not all of it.
std::vector<std::string> off_plan_runs(const ResultStore& store, const std::set<std::string>& planned) {
    namespace fs = std::filesystem;
    std::vector<std::string> off_plan;
    const std::string runs = store.out_dir() + "/runs";
    if (fs::is_directory(runs))
        for (const auto& e : fs::directory_iterator(runs)) {
            const std::string key = e.path().filename().string();
            if (!planned.count(key) && store.status(key) == RunStatus::Done) off_plan.push_back(key);
        }
    std::sort(off_plan.begin(), off_plan.end());
    return off_plan;
}

/// One line on stderr for each thing in the report a reader must not miss: stored runs outside the plan, an
/// unresolved V_c in the fit, mixed builds, a V_c that is not bracketed or not resolved, velocities short of
/// the ensemble size (primary link).
void warn_about(const char* tool, const StudyConfig& sc, const nlohmann::json& rep,
                const std::map<std::string, int>& builds) {
    if (!rep["off_plan_runs"].empty())
        fmt::print(stderr,
                   "{}: note: {} finished runs in {}/runs are not in this study's plan and are not "
                   "reported (study.json \"off_plan_runs\")\n",
                   tool, rep["off_plan_runs"].size(), sc.out_dir);
    if (rep.contains("fit") && rep["fit"].contains("unresolved"))
        fmt::print(stderr, "{}: warning: the scaling fit includes unresolved V_c: {}\n", tool,
                   fmt::join(rep["fit"]["unresolved"].get<std::vector<std::string>>(), ", "));
    if (builds.size() > 1) {
        std::string list;
        for (const auto& [b, n] : builds)
            list += fmt::format("{}{} ({} runs)", list.empty() ? "" : ", ", b, n);
        fmt::print(stderr, "{}: warning: the runs in {} come from {} builds: {}\n", tool, sc.out_dir,
                   builds.size(), list);
    }
    for (const auto& js : rep["series"]) {
        const auto& l0 = js["links"][0];
        if (l0.value("vc_at_edge", false))
            fmt::print(stderr,
                       "{}: warning: series {}: the M_avr maximum is at an end of the velocities "
                       "({:g} km/s), so V_c is not bracketed; widen the range\n",
                       tool, js["label"].get<std::string>(), l0["vc"].get<double>() * 1e-3);
        else if (l0.contains("vc_resolved") && !l0["vc_resolved"].get<bool>())
            fmt::print(stderr,
                       "{}: warning: series {}: V_c = {:g} km/s is not resolved: its bootstrap "
                       "interval [{:g}, {:g}] km/s reaches an end of the velocities; add members\n",
                       tool, js["label"].get<std::string>(), l0["vc"].get<double>() * 1e-3,
                       l0["vc_lo"].get<double>() * 1e-3, l0["vc_hi"].get<double>() * 1e-3);
        if (l0.contains("short_of_members")) {
            std::string list;
            for (std::size_t k = 0; k < l0["velocities"].size(); ++k)
                if (l0["members"][k].get<int>() < sc.members)
                    list += fmt::format(" {:g} ({})", l0["velocities"][k].get<double>() * 1e-3,
                                        l0["members"][k].get<int>());
            fmt::print(stderr, "{}: warning: series {}: velocities with fewer than {} members [km/s]:{}\n",
                       tool, js["label"].get<std::string>(), sc.members, list);
        }
    }
}

}  // namespace

void print_study_plan(const StudyConfig& sc) {
    const ResultStore store(sc.out_dir);
    const auto series = plan_series(sc, base_lattice(sc));
    std::size_t runs = 0, stored = 0;
    for (std::size_t s = 0; s < series.size(); ++s) {
        const Series& se = series[s];
        fmt::print("series {}: D = {:.4g} mm, N = {}, eps0 = {:g} 1/s\n", se.label, se.diameter * 1e3, se.N,
                   se.eps0);
        for (double v : sc.velocities)
            for (const RunSpec& r : plan_runs(sc, se, s, v)) {
                resolved_run_deck(sc, r, store.run_dir(r.key));  // throws DeckError on an invalid run
                ++runs, stored += store.status(r.key) != RunStatus::Pending;
            }
    }
    fmt::print("velocities [km/s]:");
    for (double v : sc.velocities) fmt::print(" {:g}", v / 1e3);
    fmt::print(
        "\nmembers {} (lattice rotated about z by [0, {:g}) deg); round 1: {} runs, {} of them already in "
        "{}\n",
        sc.members, sc.max_rotation * 180.0 / std::numbers::pi, runs, stored, sc.out_dir);
    if (sc.refine_to > 0.0)
        fmt::print(
            "then refinement rounds down to {:g} m/s around each M_avr peak and where the largest fragment "
            "falls below half the mass (up to 4 velocities per series per round; a peak at an end of the "
            "range moves it by one step, at most two steps beyond)\n",
            sc.refine_to);
}

int run_study(const StudyConfig& sc, const StudyOptions& opt) {
    const char* tool = opt.execute ? "fragsph study" : "fragsph analyze";  // the prefix of its messages
    namespace fs = std::filesystem;
    const ResultStore store(sc.out_dir);
    const auto series = plan_series(sc, base_lattice(sc));
    std::vector<std::set<double>> vel(series.size());
    for (auto& v : vel) v.insert(sc.velocities.begin(), sc.velocities.end());
    const RefineLimits limits = refine_limits(sc);
    const bool use_mpi = mpi_active();
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t total_failed = 0;
    bool waiting_for_shards = false;

    for (int round = 0; round < 30; ++round) {
        // Plan the round: every (series, velocity, member) not yet in the store, member by member, so that
        // a study stopped part-way has some members at every velocity of every series.
        std::vector<RunSpec> planned;
        for (std::size_t s = 0; s < series.size(); ++s)
            for (double v : vel[s])
                for (const RunSpec& r : plan_runs(sc, series[s], s, v)) planned.push_back(r);
        std::stable_sort(planned.begin(), planned.end(),
                         [](const RunSpec& a, const RunSpec& b) { return a.member < b.member; });
        std::vector<PendingRun> pending;
        std::size_t index = 0;
        for (const RunSpec& r : planned) {
            if (store.status(r.key) != RunStatus::Pending) continue;
            const bool mine = static_cast<int>(index++ % static_cast<std::size_t>(opt.shards)) == opt.shard;
            if (!opt.execute || !mine) {
                waiting_for_shards = waiting_for_shards || opt.execute;
                continue;
            }
            const std::string dir = store.run_dir(r.key);
            fs::create_directories(dir);
            write_atomic(dir + "/deck.toml", resolved_run_deck(sc, r, dir));
            pending.push_back({r.key});
        }
        if (!pending.empty()) {
            if (opt.progress) fmt::print(stderr, "{}: round {}: {} runs\n", tool, round + 1, pending.size());
            const auto round_start = std::chrono::steady_clock::now();
            auto done = [&](std::size_t k, std::size_t n, const std::string& key, int code) {
                // Record the run's fragment sizes at the study's links (fragments.json) at once, so
                // that each finished run can be kept without its final_state.bin.
                if (code == 0) store.load(key, sc.links);
                if (!opt.progress) return;
                // The ETA is the round's: earlier rounds' runs are no guide to this one's pace.
                const auto now = std::chrono::steady_clock::now();
                const double el = std::chrono::duration<double>(now - t0).count();
                const double el_round = std::chrono::duration<double>(now - round_start).count();
                fmt::print(stderr, "  [{}/{}] {} {}  elapsed {:.0f} s  ETA {:.0f} s\n", k, n, key,
                           code == 0 ? "done" : fmt::format("FAILED (exit {})", code), el,
                           el_round / static_cast<double>(k) * static_cast<double>(n - k));
            };
            total_failed +=
                use_mpi ? run_mpi(store, pending, done) : run_local(store, pending, opt.jobs, done);
        }
        if (waiting_for_shards) break;  // refinement needs the other shards' results: rerun after them
        // Refine each series around its M_avr peak (primary link) from the finished members; the runs' own
        // summary.json holds M2/M1 for the primary link, so nothing is re-clustered here.
        bool added = false;
        for (std::size_t s = 0; s < series.size() && sc.refine_to > 0.0; ++s) {
            std::vector<SeriesPoint> pts;
            for (double vv : vel[s]) {
                SeriesPoint p{vv, 0.0, 0.0};
                int n = 0;
                for (const RunSpec& r : plan_runs(sc, series[s], s, vv))
                    if (auto c = store.final_census(r.key))
                        p.mavr += c->m2_over_m1, p.largest += c->largest_fraction, ++n;
                if (n == 0) continue;
                p.mavr /= n, p.largest /= n;
                pts.push_back(p);
            }
            for (double nv : refinement(pts, limits))
                if (vel[s].insert(nv).second) added = true;
        }
        if (!added) break;
    }

    // Report from the store.
    std::vector<SeriesData> data;
    std::vector<std::string> failed;
    std::map<std::string, int> builds;  // runs per build that produced them
    std::set<std::string> planned;      // every run key of the plan, to find the stored runs outside it
    for (std::size_t s = 0; s < series.size(); ++s) {
        SeriesData sd;
        sd.series = series[s];
        for (double v : vel[s]) {
            std::vector<std::vector<MemberResult>> members;
            for (const RunSpec& r : plan_runs(sc, series[s], s, v)) {
                planned.insert(r.key);
                if (store.status(r.key) == RunStatus::Failed) failed.push_back(r.key);
                std::string build;
                if (auto m = store.load(r.key, sc.links, &build)) {
                    members.push_back(std::move(*m));
                    ++builds[build];
                }
            }
            if (members.empty()) continue;
            sd.velocities.push_back(v);
            sd.members.push_back(std::move(members));
        }
        data.push_back(std::move(sd));
    }
    std::sort(failed.begin(), failed.end());
    nlohmann::json rep = study_report(sc, data, failed);
    rep["builds"] = builds;
    rep["off_plan_runs"] = off_plan_runs(store, planned);
    warn_about(tool, sc, rep, builds);
    write_atomic(sc.out_dir + "/study.json", rep.dump(1) + "\n");
    write_atomic(sc.out_dir + "/table2.csv", table2_csv(rep));
    write_atomic(sc.out_dir + "/table2.md", table2_md(rep));
    if (opt.progress) {
        fmt::print(stderr, "{}: {} series, {} failed runs; results in {}/study.json\n", tool, series.size(),
                   failed.size(), sc.out_dir);
        if (waiting_for_shards) fmt::print(stderr, "{}: runs of other shards are pending\n", tool);
    }
    fmt::print("{}", table2_md(rep));
    return failed.empty() && total_failed == 0 ? 0 : 1;
}

}  // namespace fragsph
