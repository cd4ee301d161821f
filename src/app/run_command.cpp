/** @file
 *  @brief `fragsph run`. */
#include "app/run_command.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <signal.h>

#include "app/exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "io/config_builder.hpp"
#include "io/deck.hpp"
#include "io/deck_schema.hpp"
#include "io/results_writer.hpp"
#include "io/units.hpp"
#include "io/vtu_writer.hpp"
#include "solver/checkpoint.hpp"
#include "solver/health.hpp"
#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"

namespace fragsph {

namespace {
/// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none has.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void request_stop(int sig) {
    g_stop_signal = sig;
}

class CliObserver : public RunObserver {
public:
    CliObserver(bool progress, const std::string& dir, std::vector<double> snapshot_times = {})
        : progress_(progress), dir_(dir), vtu_(dir, std::move(snapshot_times)) {}
    void on_checkpoint(const std::string& image) override { write_atomic(dir_ + "/checkpoint.bin", image); }
    void on_snapshot(const Propagator& p, const std::vector<std::uint32_t>& labels) override {
        vtu_.write(p, labels);
    }
    void on_progress(const Propagator& p, std::size_t nfrag, double eta) override {
        if (!progress_) return;
        fmt::print(stderr, "step {:7d}  t = {:9.3f} us  dt = {:7.3f} ns  fragments {:5d}  ETA {}\n",
                   p.steps(), p.time() * 1e6, p.dt() * 1e9, nfrag,
                   eta >= 0 ? fmt::format("{:.0f} s", eta) : "?");
    }

    bool stop_requested() const override { return g_stop_signal != 0; }

private:
    bool progress_;
    std::string dir_;
    VtuSeries vtu_;
};

/// `--set impact.velocity=0.55 km/s` unquoted reaches us as two words: a word without '=' continues the
/// value of the assignment before it.
std::vector<std::string> join_set_words(const std::vector<std::string>& words) {
    std::vector<std::string> out;
    for (const auto& w : words) {
        if (w.find('=') == std::string::npos && !out.empty())
            out.back() += " " + w;
        else
            out.push_back(w);
    }
    return out;
}

void print_census(const RunResult& r, const RunConfig& cfg, const std::string& dir) {
    const double ps = static_cast<double>(r.n_particles) * static_cast<double>(r.steps);
    fmt::print("fragsph run: N = {} particles, a = {:.4g} mm, V = {:.4g} km/s\n", r.n_particles,
               cfg.body.lattice * 1e3, cfg.velocity * 1e-3);
    fmt::print("  stopped at t = {:.3f} us after {} steps ({}), wall {:.2f} s, {:.3g} particle-steps/s\n",
               r.t_end * 1e6, r.steps, r.stop_reason, r.wall_seconds,
               r.wall_seconds > 0 ? ps / r.wall_seconds : 0.0);
    fmt::print("  energy: initial {:.6g} J, final {:.6g} J ({:+.3f} %)\n", r.energy_initial, r.energy_final,
               100.0 * (r.energy_final - r.energy_initial) / r.energy_initial);
    fmt::print("fragment census (link {:.3g} a):\n", cfg.link);
    fmt::print("  fragments            {}\n", r.census.n_fragments);
    fmt::print("  largest fraction     {:.6f}\n", r.census.largest_fraction);
    fmt::print("  M2/M1 / m_tot        {:.6g}   (largest excluded)\n", r.census.m2_over_m1);
    fmt::print("  failed particles     {:.4f}\n", r.failed_fraction);
    fmt::print("  {:>4} {:>10} {:>12} {:>10}\n", "id", "particles", "mass/m_tot", "vx [m/s]");
    const std::size_t show = std::min<std::size_t>(r.catalog.fragments.size(), 10);
    for (std::size_t k = 0; k < show; ++k) {
        const auto& f = r.catalog.fragments[k];
        fmt::print("  {:>4} {:>10} {:>12.6f} {:>10.2f}\n", k, f.particles, f.mass / r.total_mass,
                   f.velocity.x());
    }
    if (r.catalog.fragments.size() > show)
        fmt::print("  ... {} more in {}/fragments.csv\n", r.catalog.fragments.size() - show, dir);
}

/// The files a run writes into its output directory (and a previous run left there): removed at the start,
/// so that the directory never mixes two runs; nothing else in it is touched.
void remove_previous_run(const std::string& dir) {
    namespace fs = std::filesystem;
    for (const char* f : {"summary.json", "census.csv", "fragments.csv", "final_state.bin", "final_h.bin",
                          "final_failed.bin", "resolved.toml", "particles.pvd", "checkpoint.bin"})
        fs::remove(fs::path(dir) / f);
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.starts_with("particles_") && name.ends_with(".vtu"))
            fs::remove(e.path());
    }
}

/// `--dry-run`: what the run would be, from the resolved deck and the rates at t = 0; nothing is written.
void print_dry_run(const RunConfig& cfg, const Particles& initial) {
    const std::size_t n = initial.n_real;
    const Propagator prop(cfg.prop, initial);
    const double dt = prop.dt();
    const int threads = cfg.threads > 0 ? cfg.threads : omp_get_max_threads();
    // Whole-run throughput per thread on this project's machine (docs/performance.md, N = 17269: 5e5-9e5
    // with a fixed h, ~0.7 of that with a variable one); an estimate only.
    // The leapfrog evaluates twice a step: half the particle-steps per second. The central step's one
    // evaluation, second constitutive update and pass on the last pairs cost ~1.3 evaluations (its whole
    // run at 0.63-0.73 of the leapfrog's, docs/performance.md, "The central step").
    const double evals = cfg.prop.integrator == Integrator::Leapfrog  ? 2.0
                         : cfg.prop.integrator == Integrator::Central ? 1.35
                                                                      : 1.0;
    const double rate = (cfg.prop.sph.variable_h ? 4.5e5 : 6.5e5) * threads / evals;
    const double t_lo = cfg.stop.automatic ? cfg.stop.t_min + cfg.stop.t_window : cfg.stop.t_end;
    const double t_hi = cfg.stop.automatic ? cfg.stop.t_max : cfg.stop.t_end;
    fmt::print("fragsph run --dry-run: nothing is run\n");
    fmt::print("  particles       {}\n", n);
    const double bpp = bytes_per_particle(cfg.prop.sph.variable_h);
    fmt::print("  memory          about {:.3g} MiB ({:.0f} B a particle)\n", n * bpp / 1048576.0, bpp);
    fmt::print("  time step       {} at t = 0\n", format_quantity(dt, Dim::Time));
    if (cfg.stop.automatic)
        fmt::print("  end             automatic: census settled, earliest {}, at most {}\n",
                   format_quantity(t_lo, Dim::Time), format_quantity(t_hi, Dim::Time));
    else
        fmt::print("  end             t_end = {}\n", format_quantity(t_hi, Dim::Time));
    const double s_lo = t_lo / dt, s_hi = t_hi / dt;
    fmt::print("  steps           about {:.3g}{}\n", s_lo,
               t_hi > t_lo ? fmt::format(" .. {:.3g}", s_hi) : "");
    fmt::print("  wall time       about {:.3g} s{} on {} threads (at {:.2g} particle-steps/s)\n",
               n * s_lo / rate, t_hi > t_lo ? fmt::format(" .. {:.3g} s", n * s_hi / rate) : "", threads,
               rate);
    fmt::print("  output          {}\n", cfg.out_dir);
}
}  // namespace

int run_command(const RunOptions& opt) {
    return with_exit_codes([&] {
        const bool resume = !opt.resume_dir.empty();
        if (resume && (!opt.deck_path.empty() || !opt.sets.empty() || !opt.out_dir.empty() || opt.dry_run))
            throw DeckError(
                "--resume DIR continues the run in DIR as its resolved.toml says: give no deck, "
                "--set, --out or --dry-run with it");
        if (resume && !std::filesystem::exists(opt.resume_dir + "/checkpoint.bin"))
            throw DeckError(
                fmt::format("--resume {}: no checkpoint.bin there (run.checkpoint_every writes one, and "
                            "so does an interrupted run)",
                            opt.resume_dir));
        Deck deck = resume                  ? Deck::from_file(opt.resume_dir + "/resolved.toml")
                    : opt.deck_path.empty() ? Deck::from_text(default_deck_text(), "<default deck>")
                                            : Deck::from_file(opt.deck_path);
        if (resume) deck.set("output.dir=" + opt.resume_dir);
        for (const auto& s : join_set_words(opt.sets)) deck.set(s);
        if (!opt.out_dir.empty()) {
            if (std::filesystem::exists(opt.out_dir) && !std::filesystem::is_directory(opt.out_dir))
                throw DeckError(fmt::format("--out {}: exists and is not a directory", opt.out_dir));
            deck.set("output.dir=" + opt.out_dir);
        }
        if (opt.threads >= 0) deck.set(fmt::format("run.threads={}", opt.threads));
        if (opt.quiet) deck.set("output.progress=false");
        deck.resolve();
        PreparedRun run = prepare_run(deck);
        RunConfig& cfg = run.cfg;
        Particles& initial = run.initial;
        deck = std::move(run.deck);
        if (cfg.threads > 0) omp_set_num_threads(cfg.threads);
        // What ran: the thread count that 0 (all cores) stood for.
        deck.put("run.threads",
                 static_cast<std::int64_t>(cfg.threads > 0 ? cfg.threads : omp_get_max_threads()));
        if (opt.dry_run) {
            print_dry_run(cfg, initial);
            return 0;
        }

        const std::string dir = cfg.out_dir;
        if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
            deck.fail("output.dir", fmt::format("{} exists and is not a directory", dir));
        std::filesystem::create_directories(dir);
        std::optional<Checkpoint> cp;
        if (resume) {
            try {
                cp = read_checkpoint(dir + "/checkpoint.bin");
            } catch (const CheckpointError& e) {
                throw DeckError(e.what());
            }
            if (cp->reals.n_real != initial.n_real)
                throw DeckError(fmt::format("{}/checkpoint.bin holds {} particles, the deck's body {}", dir,
                                            cp->reals.n_real, initial.n_real));
        } else {
            remove_previous_run(dir);
            write_atomic(dir + "/resolved.toml", deck.resolved_text());
        }
        if (cfg.progress)
            fmt::print(stderr, "fragsph: {} particles, {} threads, output in {}\n", initial.n_real,
                       cfg.threads > 0 ? cfg.threads : omp_get_max_threads(), dir);
        CliObserver obs(cfg.progress, dir, cp ? cp->loop.snapshot_times : std::vector<double>{});
        // SIGINT and SIGTERM end the run after the step in progress, with its results written.
        struct sigaction sa {};
        sa.sa_handler = request_stop;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, nullptr);
        sigaction(SIGTERM, &sa, nullptr);
        if (resume && cfg.progress)
            fmt::print(stderr, "fragsph: resuming at t = {} (step {})\n",
                       format_quantity(cp->clock.t, Dim::Time), cp->clock.steps);
        const RunResult res =
            resume ? resume_impact(cfg, std::move(*cp), obs) : run_impact(cfg, std::move(initial), obs);
        write_results(dir, res, cfg);
        print_census(res, cfg, dir);
        // A finished run needs no checkpoint (a study's store would keep one per run); a stopped one keeps
        // it.
        if (g_stop_signal == 0) std::filesystem::remove(dir + "/checkpoint.bin");
        if (g_stop_signal != 0) {
            fmt::print(stderr, "fragsph: interrupted by signal {} at t = {}; results so far in {}\n",
                       static_cast<int>(g_stop_signal), format_quantity(res.t_end, Dim::Time), dir);
            return 128 + static_cast<int>(g_stop_signal);
        }
        return 0;
    });
}

}  // namespace fragsph
