/** @file
 *  @brief The fragsph command line (CLI11): run, deck. */
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/run_command.hpp"
#include "io/deck_schema.hpp"

#ifndef FRAGSPH_VERSION
#define FRAGSPH_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
    CLI::App app{"fragsph: SPH impact fragmentation of elastic-plastic solids"};
    app.set_version_flag("--version", std::string("fragsph ") + FRAGSPH_VERSION);
    app.require_subcommand(1);

    fragsph::RunOptions ro;
    auto* run = app.add_subcommand("run", "run one impact and print its fragment census");
    run->add_option("deck", ro.deck_path, "run deck (TOML); without it the embedded default deck");
    run->add_option("--set", ro.sets, "override a deck key: section.key=value (repeatable)")->take_all();
    run->add_option("--out", ro.out_dir, "output directory (overrides output.dir)");
    run->add_option("--threads", ro.threads, "OpenMP threads (overrides run.threads; 0 = all)");
    run->add_flag("--quiet,-q", ro.quiet, "no progress lines on stderr");

    app.add_subcommand("deck", "print the embedded default deck: every key with its unit and range");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (app.got_subcommand("deck")) {
        fmt::print("{}", fragsph::default_deck_text());
        return 0;
    }
    return fragsph::run_command(ro);
}
