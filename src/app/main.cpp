/** @file
 *  @brief The fragsph command line (CLI11): run, deck. */
#include <fmt/format.h>
#include <omp.h>
#include <CLI/CLI.hpp>
#include <string>

#include "app/run_command.hpp"
#include "app/study_commands.hpp"
#include "core/build_id.hpp"
#include "io/deck_schema.hpp"
#include "study/executor.hpp"

#ifndef FRAGSPH_VERSION
#define FRAGSPH_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
    CLI::App app{"fragsph: SPH impact fragmentation of elastic-plastic solids"};
    app.set_version_flag("--version",
                         std::string("fragsph ") + FRAGSPH_VERSION + " (build " + fragsph::build_id() + ")");
    app.require_subcommand(1);

    fragsph::RunOptions ro;
    auto* run = app.add_subcommand("run", "run one impact and print its fragment census");
    run->add_option("deck", ro.deck_path, "run deck (TOML); without it the embedded default deck");
    run->add_option("--set", ro.sets, "override a deck key: section.key=value (repeatable)")->take_all();
    run->add_option("--out", ro.out_dir, "output directory (overrides output.dir)");
    run->add_option("--threads", ro.threads, "OpenMP threads (overrides run.threads; 0 = all cores)")
        ->check(CLI::Range(0, 1000000));
    run->add_flag("--quiet,-q", ro.quiet, "no progress lines on stderr");
    run->add_option("--resume", ro.resume_dir,
                    "continue the run in this directory from its checkpoint.bin (bit for bit)");
    run->add_flag(
        "--dry-run", ro.dry_run,
        "resolve the deck and print N, memory, time step, end time, steps and the expected wall time; "
        "run nothing");

    app.add_subcommand("deck", "print the embedded default deck: every key with its unit and range");

    fragsph::StudyCliOptions so;
    auto* study =
        app.add_subcommand("study", "run a study: ensembles x velocities x sizes x regimes (resumable)");
    study->add_option("deck", so.deck, "study deck (TOML)")->required();
    study->add_option("--jobs,-j", so.jobs, "concurrent runs (0 or absent: cores / study.threads)")
        ->check(CLI::Range(0, 4096));
    study->add_option("--shard", so.shard, "i/n: run only every n-th run starting at i (job arrays)");
    study->add_flag("--quiet,-q", so.quiet, "no progress lines");
    study->add_flag("--plan", so.plan,
                    "print the plan and validate every run deck of the first round; run nothing");
    fragsph::StudyCliOptions ao;
    auto* analyze =
        app.add_subcommand("analyze", "statistics, V_c table and fits from a study's stored results");
    analyze->add_option("dir", ao.deck, "the study's output directory")->required();
    analyze->add_flag("--quiet,-q", ao.quiet, "no progress lines");
    fragsph::FitOptions fo;
    auto* fit = app.add_subcommand(
        "fit",
        "fit V_c^2(N) = V_c^2(inf) + A' N^(-1/(3 nu)) to a CSV (N, vc_*, vc_*_err, optional vc_*_resolved) "
        "by two "
        "methods: 'paper', the paper's procedure (for each trial V_c(inf) a straight line of log(V_c^2 - "
        "V_c^2(inf)) against log N per regime, V_c(inf) chosen for the best joint fit), and 'nlls', one "
        "joint "
        "nonlinear least-squares fit weighted by the errors; both report bootstrap spreads");
    fit->add_option("csv", fo.csv, "table, e.g. the paper's Table 2 or a study's table2.csv")->required();
    fit->add_flag(
        "--exclude-unresolved", fo.exclude_unresolved,
        "leave out the rows whose V_c a study judged unresolved (vc_*_resolved = 0); they are warned "
        "about either way");
    fit->add_option("--format", fo.format, "json (default) or text, a table with units")
        ->check(CLI::IsMember({"json", "text"}));

    if (argc > 1 && std::string(argv[1]) == "study") fragsph::mpi_init(&argc, &argv);  // only under mpirun
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        fmt::print(stderr, "fragsph: error: {} (see --help)\n", e.what());
        return 2;
    }
    if (app.got_subcommand("deck")) {
        fmt::print("{}", fragsph::default_deck_text());
        return 0;
    }
    if (app.got_subcommand("study")) return fragsph::study_command(so);
    if (app.got_subcommand("analyze")) return fragsph::analyze_command(ao);
    if (app.got_subcommand("fit")) return fragsph::fit_command(fo);
    if (const int cores = omp_get_num_procs(); ro.threads > cores) {
        fmt::print(stderr, "fragsph: warning: --threads {} is more than the {} cores; using {}\n", ro.threads,
                   cores, cores);
        ro.threads = cores;
    }
    return fragsph::run_command(ro);
}
