/** @file
 *  @brief Result store implementation. */
#include "study/result_store.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/fragments.hpp"
#include "io/atomic_file.hpp"

namespace fragsph {

namespace fs = std::filesystem;

RunStatus ResultStore::status(const std::string& key) const {
    const std::string d = run_dir(key);
    if (fs::exists(d + "/summary.json")) return RunStatus::Done;
    if (fs::exists(d + "/error.json")) return RunStatus::Failed;
    return RunStatus::Pending;
}

std::optional<std::vector<MemberResult>> ResultStore::load(const std::string& key,
                                                           const std::vector<double>& links,
                                                           std::string* build) const {
    const std::string d = run_dir(key);
    std::ifstream sj(d + "/summary.json");
    if (!sj) return std::nullopt;
    const nlohmann::json s = nlohmann::json::parse(sj);
    if (build) *build = s.contains("build") ? s["build"].get<std::string>() : std::string("unrecorded");
    std::ifstream fb(d + "/final_state.bin", std::ios::binary);
    std::stringstream ss;
    ss << fb.rdbuf();
    const std::string bytes = ss.str();
    const std::size_t n = s.at("N").get<std::size_t>();
    if (bytes.size() != 3 * n * sizeof(double)) return std::nullopt;
    Particles P;
    P.n_real = n;
    P.r.resize(n), P.v.resize(n), P.mass.assign(n, s.at("particle_mass").get<double>());
    const auto* xyz = reinterpret_cast<const double*>(bytes.data());
    for (std::size_t i = 0; i < n; ++i)
        P.r.x[i] = xyz[3 * i], P.r.y[i] = xyz[3 * i + 1], P.r.z[i] = xyz[3 * i + 2];
    const double a = s.at("lattice").get<double>();
    std::vector<MemberResult> out;
    for (double link : links) {
        const FragmentCatalog cat = find_fragments(P, link * a);
        MemberResult m;
        const auto census = census_of(cat);
        m.m2_over_m1 = census.m2_over_m1, m.largest_fraction = census.largest_fraction;
        for (const auto& f : cat.fragments) m.mass_fractions.push_back(f.mass / cat.total_mass);
        out.push_back(std::move(m));
    }
    return out;
}

std::optional<ResultStore::FinalCensus> ResultStore::final_census(const std::string& key) const {
    std::ifstream sj(run_dir(key) + "/summary.json");
    if (!sj) return std::nullopt;
    const auto j = nlohmann::json::parse(sj);
    return FinalCensus{j.at("m2_over_m1").get<double>(), j.at("largest_fraction").get<double>()};
}

void ResultStore::record_failure(const std::string& key, int exit_code,
                                 const std::string& stderr_tail) const {
    nlohmann::json j;
    j["exit_code"] = exit_code;
    j["stderr"] = stderr_tail;
    write_atomic(run_dir(key) + "/error.json", j.dump(2) + "\n");
}

}  // namespace fragsph
