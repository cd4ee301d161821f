/** @file
 *  @brief Study commands. */
#include "app/study_commands.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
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

/// The fit as a table for people: V_c(inf) and nu with their errors per method, A' per regime.
std::string fit_text(const nlohmann::json& fit, std::size_t rows, std::size_t dropped) {
    std::string out =
        fmt::format("finite-size scaling V_c^2(N) = V_c^2(inf) + A' N^(-1/(3 nu)), {} sizes{}\n", rows,
                    dropped ? fmt::format(" ({} unresolved rows excluded)", dropped) : "");
    out += fmt::format("{:<7} {:<9} {:>22} {:>16} {:>16}\n", "method", "regime", "V_c(inf) [km/s]", "nu",
                       "A' [km^2/s^2]");
    for (const char* m : {"paper", "nlls"}) {
        const nlohmann::json& f = fit["methods"][m];
        if (!f.value("ok", false)) {
            out += fmt::format("{:<7} failed: {}\n", m, f.value("note", std::string("no fit")));
            continue;
        }
        for (const auto& [name, r] : f["regimes"].items())
            out += fmt::format("{:<7} {:<9} {:>12.4f} +- {:<7.4f} {:>7.3f} +- {:<6.3f} {:>16.4g}\n", m,
                               name.substr(3), r["vc_inf"].get<double>(), f["vc_inf_err"].get<double>(),
                               r["nu"].get<double>(), r["nu_err"].get<double>(), r["A"].get<double>());
    }
    return out;
}
}  // namespace

int fit_command(const FitOptions& o) {
    return with_exit_codes([&] {
        const std::string& csv_path = o.csv;
        if (o.format != "json" && o.format != "text")
            throw DeckError(fmt::format("--format {}: must be json or text", o.format));
        std::istringstream in(read_all(csv_path));
        std::string line;
        std::getline(in, line);
        const std::vector<std::string> cols = csv_cells(line);
        std::vector<double> N;
        std::vector<std::string> names;
        std::vector<int> vcol, ecol, rcol;
        int ncol = -1;
        for (int k = 0; k < static_cast<int>(cols.size()); ++k) {
            const std::string& c = cols[static_cast<std::size_t>(k)];
            if (c == "N")
                ncol = k;
            else if (c.rfind("vc_", 0) == 0 && !c.ends_with("_err") && !c.ends_with("_resolved"))
                names.push_back(c), vcol.push_back(k);
        }
        if (ncol < 0 || names.empty())
            throw DeckError(
                fmt::format("{}:1: the header needs a column N and at least one vc_* column", csv_path));
        auto column = [&](const std::string& name) {
            const auto it = std::find(cols.begin(), cols.end(), name);
            return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
        };
        for (const auto& n : names)
            ecol.push_back(column(n + "_err")), rcol.push_back(column(n + "_resolved"));
        std::vector<std::vector<double>> vc(names.size()), err(names.size());
        int lineno = 1;
        std::size_t dropped = 0;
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
            // An empty V_c cell: this regime was not measured at this size (its error and flag empty too).
            auto measured = [&](std::size_t r) {
                const std::size_t k = static_cast<std::size_t>(vcol[r]);
                return k < f.size() && !f[k].empty();
            };
            const double n = num(ncol);
            bool unresolved = false, any = false;
            for (std::size_t r = 0; r < names.size(); ++r) any = any || measured(r);
            if (!any) throw DeckError(fmt::format("{}:{}: no V_c in this row", csv_path, lineno));
            for (std::size_t r = 0; r < names.size(); ++r)
                if (measured(r) && rcol[r] >= 0 && num(rcol[r]) == 0.0) {
                    unresolved = true;
                    fmt::print(stderr, "fragsph fit: warning: {} at N = {:.0f} is not resolved ({}:{}){}\n",
                               names[r], n, csv_path, lineno,
                               o.exclude_unresolved ? "; its row is excluded" : "");
                }
            if (unresolved && o.exclude_unresolved) {
                ++dropped;
                continue;
            }
            N.push_back(n);
            for (std::size_t r = 0; r < names.size(); ++r) {
                const bool m = measured(r);
                vc[r].push_back(m ? num(vcol[r]) : std::numeric_limits<double>::quiet_NaN());
                err[r].push_back(m && ecol[r] >= 0 ? num(ecol[r]) : 0.0);
            }
        }
        const nlohmann::json fit = fit_json(N, names, vc, err);
        if (o.format == "text")
            fmt::print("{}", fit_text(fit, N.size(), dropped));
        else
            fmt::print("{}\n", fit.dump(2));
        return 0;
    });
}

}  // namespace fragsph
