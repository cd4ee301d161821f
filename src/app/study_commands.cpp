/** @file
 *  @brief Study commands. */
#include "app/study_commands.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "io/deck.hpp"
#include "io/study_deck.hpp"
#include "study/executor.hpp"
#include "study/study_report.hpp"
#include "study/study_runner.hpp"

namespace fragsph {

namespace {
std::string read_all(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw DeckError(fmt::format("{}: cannot read", path));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
/// A study on the embedded default deck that already has a store goes on from the default deck the store
/// was started with (its base.toml), not from this build's. The run keys hash the base text, and a newer
/// build's default deck lists any key added since: without this, resuming would orphan every finished run.
/// The stored text names every key with its value, so the resumed runs keep the physics of the finished
/// ones even where a default has changed since.
void keep_stored_default_base(StudyConfig& sc) {
    if (!sc.base_is_default) return;
    const std::string stored = sc.out_dir + "/base.toml";
    if (!std::filesystem::exists(stored)) return;
    sc.base_deck_text = read_all(stored), sc.base_origin = stored;
}
}  // namespace

int study_command(const StudyCliOptions& o) {
    if (mpi_active() && mpi_rank() > 0) {
        mpi_worker();
        mpi_shutdown();
        return 0;
    }
    const int code = with_exit_codes([&] {
        StudyConfig sc = read_study_deck(o.deck);
        keep_stored_default_base(sc);
        if (o.plan) {
            print_study_plan(sc);
            return 0;
        }
        StudyOptions opt;
        // Default: fill the cores with single-threaded runs (docs/performance.md: more impacts per hour).
        const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        opt.jobs = o.jobs > 0 ? o.jobs : std::max(1, cores / std::max(1, sc.threads));
        opt.progress = !o.quiet;
        if (!o.shard.empty()) {
            if (std::sscanf(o.shard.c_str(), "%d/%d", &opt.shard, &opt.shards) != 2 || opt.shards < 1 ||
                opt.shard < 0 || opt.shard >= opt.shards)
                throw DeckError(fmt::format("--shard {}: expected i/n with 0 <= i < n", o.shard));
        }
        std::filesystem::create_directories(sc.out_dir);
        // The study deck travels with its results, so `fragsph analyze DIR` needs nothing else.
        write_atomic(sc.out_dir + "/study.toml", read_all(o.deck));
        write_atomic(sc.out_dir + "/base.toml", sc.base_deck_text);
        return run_study(sc, opt);
    });
    mpi_shutdown();
    return code;
}

int analyze_command(const StudyCliOptions& o) {
    return with_exit_codes([&] {
        if (!std::filesystem::exists(o.deck + "/study.toml"))
            throw DeckError(
                fmt::format("{}: not a study's output directory (it has no study.toml; `fragsph "
                            "study DECK` writes one into the deck's study.out)",
                            o.deck));
        const std::string base = read_all(o.deck + "/base.toml");
        StudyConfig sc = read_study_deck(o.deck + "/study.toml", &base);
        sc.out_dir = o.deck;
        StudyOptions opt;
        opt.execute = false, opt.progress = !o.quiet;
        return run_study(sc, opt);
    });
}

namespace {
/// The comma-separated cells of one CSV line, each without surrounding blanks; a CR of CRLF line ends
/// is dropped, so tables saved on any system read alike.
std::vector<std::string> csv_cells(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) {
        const auto b = c.find_first_not_of(" \t"), e = c.find_last_not_of(" \t");
        cells.push_back(b == std::string::npos ? std::string() : c.substr(b, e - b + 1));
    }
    return cells;
}
}  // namespace

int fit_command(const std::string& csv_path) {
    return with_exit_codes([&] {
        std::istringstream in(read_all(csv_path));
        std::string line;
        std::getline(in, line);
        const std::vector<std::string> cols = csv_cells(line);
        std::vector<double> N;
        std::vector<std::string> names;
        std::vector<int> vcol, ecol;
        int ncol = -1;
        for (int k = 0; k < static_cast<int>(cols.size()); ++k) {
            if (cols[static_cast<std::size_t>(k)] == "N")
                ncol = k;
            else if (cols[static_cast<std::size_t>(k)].rfind("vc_", 0) == 0 &&
                     !cols[static_cast<std::size_t>(k)].ends_with("_err"))
                names.push_back(cols[static_cast<std::size_t>(k)]), vcol.push_back(k);
        }
        if (ncol < 0 || names.empty())
            throw DeckError(
                fmt::format("{}:1: the header needs a column N and at least one vc_* column", csv_path));
        for (const auto& n : names) {
            const auto it = std::find(cols.begin(), cols.end(), n + "_err");
            ecol.push_back(it == cols.end() ? -1 : static_cast<int>(it - cols.begin()));
        }
        std::vector<std::vector<double>> vc(names.size()), err(names.size());
        int lineno = 1;
        while (std::getline(in, line)) {
            ++lineno;
            const std::vector<std::string> f = csv_cells(line);
            if (f.empty() || (f.size() == 1 && f[0].empty())) continue;
            auto num = [&](int k) {
                const std::size_t kk = static_cast<std::size_t>(k);
                double v = 0.0;
                const std::string& c = kk < f.size() ? f[kk] : std::string();
                const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
                if (c.empty() || ec != std::errc() || end != c.data() + c.size())
                    throw DeckError(fmt::format("{}:{}: column '{}' is not a number: '{}'", csv_path, lineno,
                                                cols[kk], c));
                return v;
            };
            N.push_back(num(ncol));
            for (std::size_t r = 0; r < names.size(); ++r) {
                vc[r].push_back(num(vcol[r]));
                err[r].push_back(ecol[r] >= 0 ? num(ecol[r]) : 0.0);
            }
        }
        fmt::print("{}\n", fit_json(N, names, vc, err).dump(2));
        return 0;
    });
}

}  // namespace fragsph
