/** @file
 *  @brief Study statistics and tables. */
#include "study/study_report.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "analysis/scaling_fit.hpp"

namespace fragsph {

namespace {
std::vector<double> log_grid() {
    std::vector<double> g;
    for (int k = 0; k <= 40; ++k) g.push_back(std::pow(10.0, -6.0 + 6.0 * k / 40.0));
    return g;
}

nlohmann::json fit_to_json(const ScalingFit& f) {
    nlohmann::json j;
    j["ok"] = f.ok;
    if (!f.note.empty()) j["note"] = f.note;
    j["vc_inf"] = f.vc_inf, j["vc_inf_err"] = f.vc_inf_err, j["nu"] = f.nu, j["nu_err"] = f.nu_err;
    j["bootstrap"] = {{"vc_inf_sd", f.boot_vc_inf_err}, {"nu_sd", f.boot_nu_err}};
    for (const auto& r : f.regimes)
        j["regimes"][r.name] = {{"vc_inf", r.vc_inf}, {"nu", r.nu}, {"nu_err", r.nu_err}, {"A", r.A}};
    return j;
}
}  // namespace

nlohmann::json fit_json(const std::vector<double>& N, const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& vc,
                        const std::vector<std::vector<double>>& err) {
    std::vector<RegimeSeries> rs;
    for (std::size_t r = 0; r < names.size(); ++r) rs.push_back({names[r], vc[r], err[r]});
    nlohmann::json j;
    j["methods"]["paper"] = fit_to_json(fit_paper(N, rs));
    j["methods"]["nlls"] = fit_to_json(fit_nlls(N, rs));
    return j;
}

nlohmann::json study_report(const StudyConfig& sc, const std::vector<SeriesData>& data,
                            const std::vector<std::string>& failed) {
    nlohmann::json rep;
    rep["study"] = {{"members", sc.members},      {"seed", sc.seed},
                    {"links", sc.links},          {"eps0", sc.eps0},
                    {"regimes", sc.regime_names}, {"refine_to", sc.refine_to},
                    {"bootstrap", sc.bootstrap}};
    if (sc.max_rotation != StudyConfig{}.max_rotation)
        rep["study"]["max_rotation_deg"] = sc.max_rotation * 180.0 / std::numbers::pi;
    if (sc.rotation_sampling == StudyConfig::RotationSampling::golden)
        rep["study"]["rotation_sampling"] = "golden";
    const Bootstrap bs{sc.bootstrap, sc.seed};
    const auto grid = log_grid();
    for (const auto& sd : data) {
        nlohmann::json js;
        js["label"] = sd.series.label, js["N"] = sd.series.N, js["D"] = sd.series.diameter;
        js["eps0"] = sd.series.eps0, js["regime"] = sc.regime_names[sd.series.regime_index];
        js["size_index"] = sd.series.size_index;
        for (std::size_t l = 0; l < sc.links.size(); ++l) {
            std::vector<std::vector<MemberResult>> ens(sd.velocities.size());
            for (std::size_t k = 0; k < sd.velocities.size(); ++k)
                for (const auto& m : sd.members[k]) ens[k].push_back(m[l]);
            nlohmann::json jl;
            jl["link"] = sc.links[l];
            jl["velocities"] = sd.velocities;
            std::vector<double> mavr;
            for (std::size_t k = 0; k < ens.size(); ++k) {
                const Estimate e = mean_m2_over_m1(ens[k], bs);
                mavr.push_back(e.value);
                jl["mavr"].push_back(e.value), jl["mavr_err"].push_back(e.err);
                jl["mavr_lo"].push_back(e.lo), jl["mavr_hi"].push_back(e.hi);
                jl["members"].push_back(ens[k].size());
                if (static_cast<int>(ens[k].size()) < sc.members)
                    jl["short_of_members"].push_back(sd.velocities[k]);
                double largest = 0.0;  // mean mass fraction of the largest fragment, what refinement tracks
                for (const auto& m : ens[k]) largest += m.largest_fraction;
                jl["largest"].push_back(ens[k].empty() ? 0.0 : largest / static_cast<double>(ens[k].size()));
            }
            if (!ens.empty()) {
                const Estimate vc = critical_velocity(sd.velocities, ens, bs);
                const std::size_t ip = argmax(mavr), ih = hump_index(mavr, ip);
                jl["vc"] = vc.value, jl["vc_err"] = vc.err, jl["vc_lo"] = vc.lo, jl["vc_hi"] = vc.hi;
                // A maximum at an end of the sampled range is a bound on V_c, not a peak.
                const bool at_edge = mavr.size() > 1 && (ip == 0 || ip + 1 == mavr.size());
                jl["vc_at_edge"] = at_edge;
                // Resolved: the bootstrap's 95 % interval stays inside the sampled range. A flat M_avr, or
                // one whose members scatter more than the peak stands out, sends the resampled argmax to
                // the ends, and the value reported is then only the argmax of this ensemble.
                jl["vc_resolved"] = mavr.size() > 2 && !at_edge && vc.lo > sd.velocities.front() &&
                                    vc.hi < sd.velocities.back();
                jl["navr_grid"] = grid;
                jl["navr_at_vc"] = cumulative_distribution(ens[ip], grid);
                if (ih < mavr.size()) {
                    jl["hump"] = sd.velocities[ih];
                    jl["navr_at_hump"] = cumulative_distribution(ens[ih], grid);
                } else {
                    jl["hump"] = nullptr;
                }
            }
            js["links"].push_back(jl);
        }
        rep["series"].push_back(js);
    }
    // The V_c table (primary link), one row per size, one column pair per regime, km/s.
    std::vector<double> Ns;
    std::vector<std::vector<double>> vc(sc.regime_names.size()), err(sc.regime_names.size());
    nlohmann::json rows = nlohmann::json::array();
    bool complete = true;
    for (const auto& js : rep["series"]) {
        const std::size_t s = js["size_index"];
        while (rows.size() <= s) rows.push_back(nlohmann::json::object());
        auto& row = rows[s];
        row["N"] = js["N"], row["D_mm"] = js["D"].get<double>() * 1e3;
        const auto& l0 = js["links"][0];
        const std::string name = js["regime"];
        if (l0.contains("vc")) {
            row["vc_" + name] = l0["vc"].get<double>() * 1e-3;
            row["vc_" + name + "_err"] = l0["vc_err"].get<double>() * 1e-3;
            row["vc_" + name + "_resolved"] = l0["vc_resolved"];
        }
    }
    for (const auto& row : rows) {
        Ns.push_back(row["N"].get<double>());
        for (std::size_t r = 0; r < sc.regime_names.size(); ++r) {
            const std::string c = "vc_" + sc.regime_names[r];
            if (!row.contains(c)) {
                complete = false;
                continue;
            }
            vc[r].push_back(row[c].get<double>()), err[r].push_back(row[c + "_err"].get<double>());
        }
    }
    rep["table2"] = rows;
    std::vector<std::string> names;
    for (const auto& n : sc.regime_names) names.push_back("vc_" + n);
    if (complete && Ns.size() >= 3) {
        rep["fit"] = fit_json(Ns, names, vc, err);
        // The fit takes every V_c at its bootstrap error; one that is only an argmax is named beside it.
        for (const auto& row : rows)
            for (const auto& n : names)
                if (!row.value(n + "_resolved", true))
                    rep["fit"]["unresolved"].push_back(
                        fmt::format("N = {} {}", row["N"].get<std::size_t>(), n));
    }
    rep["failed_runs"] = failed;
    return rep;
}

std::string table2_csv(const nlohmann::json& report) {
    const std::vector<std::string> regimes = report["study"]["regimes"];
    std::string out = "N,D_mm";
    for (const auto& r : regimes) out += fmt::format(",vc_{0},vc_{0}_err,vc_{0}_resolved", r);
    out += "\n";
    for (const auto& row : report["table2"]) {
        out += fmt::format("{},{}", row["N"].get<std::size_t>(), row["D_mm"].get<double>());
        for (const auto& r : regimes) {
            const std::string c = "vc_" + r;
            if (row.contains(c))
                out += fmt::format(",{},{},{}", row[c].get<double>(), row[c + "_err"].get<double>(),
                                   row.value(c + "_resolved", true) ? 1 : 0);
            else
                out += ",,,";
        }
        out += "\n";
    }
    return out;
}

std::string table2_md(const nlohmann::json& report) {
    const std::vector<std::string> regimes = report["study"]["regimes"];
    std::string head = "| N |", sep = "|---|", d = "| D, mm |";
    for (const auto& row : report["table2"]) {
        head += fmt::format(" {} |", row["N"].get<std::size_t>());
        sep += "---|";
        d += fmt::format(" {:.2f} |", row["D_mm"].get<double>());
    }
    std::string out = head + "\n" + sep + "\n" + d + "\n";
    bool unresolved = false;
    for (const auto& r : regimes) {
        out += fmt::format("| V_c {} (km/s) |", r);
        for (const auto& row : report["table2"]) {
            const std::string c = "vc_" + r;
            if (!row.contains(c)) {
                out += " – |";
                continue;
            }
            const bool ok = row.value(c + "_resolved", true);
            unresolved = unresolved || !ok;
            out += fmt::format(" {:.3f}±{:.3f}{} |", row[c].get<double>(), row[c + "_err"].get<double>(),
                               ok ? "" : "*");
        }
        out += "\n";
    }
    if (unresolved)
        out +=
            "\n\\* not resolved: the bootstrap's 95 % interval of V_c reaches an end of the sampled "
            "velocities, so the value is only the argmax of this ensemble\n";
    return out;
}

}  // namespace fragsph
