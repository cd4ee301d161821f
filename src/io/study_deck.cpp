/** @file
 *  @brief Study deck parser (toml++). */
#include "io/study_deck.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "io/deck.hpp"
#include "io/deck_schema.hpp"
#include "io/units.hpp"

namespace fragsph {

namespace {
struct Reader {
    std::string path;
    const toml::table& t;

    [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& what) const {
        const int line = n && n->source().begin ? static_cast<int>(n->source().begin.line) : 0;
        throw DeckError(fmt::format("{}:{}: key '{}': {}", path, line, key, what));
    }
    double quantity(const toml::node& n, const std::string& key, Dim d) const {
        if (auto v = n.value<double>(); v && !n.is_string()) return *v;
        if (auto s = n.value<std::string>()) {
            try {
                return parse_quantity(*s, d);
            } catch (const UnitError& e) {
                fail(&n, key, e.what());
            }
        }
        fail(&n, key, fmt::format("expected a number or a string with a unit ({})", accepted_units(d)));
    }
    std::vector<double> quantities(const std::string& key, Dim d) const {
        std::vector<double> out;
        const toml::node* n = t.at_path(key).node();
        if (!n) return out;
        const toml::array* a = n->as_array();
        if (!a) fail(n, key, "expected a list");
        for (const auto& e : *a) out.push_back(quantity(e, key, d));
        return out;
    }
    template <class T>
    T get(const std::string& key, T def) const {
        const toml::node* n = t.at_path(key).node();
        if (!n) return def;
        auto v = n->value<T>();
        if (!v) fail(n, key, "has the wrong type");
        return *v;
    }
};

void check_keys(const toml::table& t, const std::string& path) {
    static const std::map<std::string, std::set<std::string>> allowed = {
        {"study",
         {"base", "out", "members", "seed", "max_rotation", "rotation_sampling", "threads", "links",
          "bootstrap"}},
        {"sizes", {"diameters", "N"}},
        {"regimes", {"eps0", "names"}},
        {"velocities", {"list", "K", "from", "to", "step", "refine_to"}},
        {"set", {}}};
    for (auto&& [sec, node] : t) {
        const std::string s(sec.str());
        const auto it = allowed.find(s);
        const int line = static_cast<int>(node.source().begin.line);
        if (it == allowed.end() || !node.is_table())
            throw DeckError(fmt::format("{}:{}: unknown section '[{}]'", path, line, s));
        if (s == "set") continue;
        for (auto&& [k, v] : *node.as_table())
            if (!it->second.count(std::string(k.str())))
                throw DeckError(fmt::format("{}:{}: unknown key '{}.{}'", path,
                                            static_cast<int>(v.source().begin.line), s,
                                            std::string(k.str())));
    }
}

std::string regime_name(double eps0) {
    if (eps0 == 1.0) return "high";
    if (eps0 == 1e6) return "low";
    return fmt::format("eps{:g}", eps0);
}
}  // namespace

StudyConfig read_study_deck(const std::string& path, const std::string* base_text) {
    std::ifstream in(path);
    if (!in) throw DeckError(fmt::format("{}: cannot read the study deck", path));
    std::stringstream ss;
    ss << in.rdbuf();
    toml::table t;
    try {
        t = toml::parse(ss.str(), path);
    } catch (const toml::parse_error& e) {
        throw DeckError(
            fmt::format("{}:{}: not valid TOML: {}", path, e.source().begin.line, e.description()));
    }
    check_keys(t, path);
    const Reader r{path, t};
    StudyConfig sc;
    sc.source = path;
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    if (base_text) {
        sc.base_deck_text = *base_text, sc.base_origin = (dir / "base.toml").string();
    } else if (auto base = t.at_path("study.base").value<std::string>()) {
        const std::string bp = (dir / *base).string();
        std::ifstream bin(bp);
        if (!bin)
            r.fail(t.at_path("study.base").node(), "study.base",
                   fmt::format("cannot read the run deck {}", bp));
        std::stringstream bs;
        bs << bin.rdbuf();
        sc.base_deck_text = bs.str(), sc.base_origin = bp;
    } else {
        sc.base_deck_text = default_deck_text(), sc.base_origin = "<default deck>", sc.base_is_default = true;
    }
    sc.out_dir = r.get<std::string>("study.out", "out/" + std::filesystem::path(path).stem().string());
    sc.members = static_cast<int>(r.get<std::int64_t>("study.members", 12));
    sc.seed = static_cast<std::uint64_t>(r.get<std::int64_t>("study.seed", 1));
    sc.threads = static_cast<int>(r.get<std::int64_t>("study.threads", 1));
    sc.bootstrap = static_cast<int>(r.get<std::int64_t>("study.bootstrap", 1000));
    if (sc.members < 1) r.fail(t.at_path("study.members").node(), "study.members", "must be >= 1");
    if (const toml::node* mr = t.at_path("study.max_rotation").node()) {
        sc.max_rotation = r.quantity(*mr, "study.max_rotation", Dim::Angle);
        if (!(sc.max_rotation > 0.0 && sc.max_rotation <= 0.5 * std::numbers::pi * (1 + 1e-12)))
            r.fail(mr, "study.max_rotation", "must be in (0, 90] deg");
    }
    if (const toml::node* rs = t.at_path("study.rotation_sampling").node()) {
        const auto s = r.get<std::string>("study.rotation_sampling", "random");
        if (s == "golden")
            sc.rotation_sampling = StudyConfig::RotationSampling::golden;
        else if (s != "random")
            r.fail(rs, "study.rotation_sampling", "must be \"random\" or \"golden\"");
    }
    if (auto links = r.quantities("study.links", Dim::None); !links.empty()) sc.links = links;
    for (double l : sc.links)
        if (!(l >= 0.5 && l <= 10))
            r.fail(t.at_path("study.links").node(), "study.links",
                   "each must be in [0.5, 10] lattice periods");
    sc.diameters = r.quantities("sizes.diameters", Dim::Length);
    sc.target_N = r.quantities("sizes.N", Dim::None);
    if (sc.diameters.empty() && sc.target_N.empty())
        throw DeckError(fmt::format("{}: [sizes] needs diameters or N", path));
    sc.eps0 = r.quantities("regimes.eps0", Dim::Rate);
    if (sc.eps0.empty()) sc.eps0 = {1.0, 1e6};
    if (const toml::array* names = t.at_path("regimes.names").as_array()) {
        for (const auto& n : *names) sc.regime_names.push_back(n.value_or(std::string("?")));
        if (sc.regime_names.size() != sc.eps0.size())
            r.fail(t.at_path("regimes.names").node(), "regimes.names", "needs one name per eps0");
    } else {
        for (double e : sc.eps0) sc.regime_names.push_back(regime_name(e));
    }
    if (const toml::table* set = t.at_path("set").as_table())
        for (auto&& [k, v] : *set) {
            std::ostringstream os;
            v.visit([&](auto&& x) { os << x; });  // TOML text of the value (strings quoted)
            sc.sets.push_back(std::string(k.str()) + "=" + os.str());
        }
    sc.velocities = r.quantities("velocities.list", Dim::Velocity);
    // Dimensionless K = rho0 V^2 / Y0 (paper section 2.1) with rho0 and Y0 = A of the base deck.
    const std::vector<double> K = r.quantities("velocities.K", Dim::None);
    if (!K.empty()) {
        Deck b = Deck::from_text(sc.base_deck_text, sc.base_origin);
        for (const auto& s : sc.sets) b.set(s);
        b.resolve();
        const double rho0 = b.number("material.rho0"), Y0 = b.number("material.A");
        for (double k : K) {
            if (!(k > 0)) r.fail(t.at_path("velocities.K").node(), "velocities.K", "each K must be > 0");
            sc.velocities.push_back(std::round(std::sqrt(k * Y0 / rho0) * 1e6) * 1e-6);
        }
    }
    if (sc.velocities.empty()) {
        const toml::node* f = t.at_path("velocities.from").node();
        const toml::node* to = t.at_path("velocities.to").node();
        const toml::node* st = t.at_path("velocities.step").node();
        if (!f || !to || !st)
            throw DeckError(fmt::format("{}: [velocities] needs list, or from, to and step", path));
        const double a = r.quantity(*f, "velocities.from", Dim::Velocity),
                     b = r.quantity(*to, "velocities.to", Dim::Velocity);
        const double h = r.quantity(*st, "velocities.step", Dim::Velocity);
        if (!(h > 0) || !(b >= a)) r.fail(st, "velocities.step", "needs step > 0 and to >= from");
        for (int k = 0; a + k * h <= b * (1 + 1e-12); ++k)
            sc.velocities.push_back(std::round((a + k * h) * 1e6) * 1e-6);
    }
    if (const toml::node* rt = t.at_path("velocities.refine_to").node())
        sc.refine_to = r.quantity(*rt, "velocities.refine_to", Dim::Velocity);
    std::sort(sc.velocities.begin(), sc.velocities.end());
    // Validate the base deck with the overrides once, so a bad key fails before any run starts.
    try {
        Deck d = Deck::from_text(sc.base_deck_text, sc.base_origin);
        for (const auto& s : sc.sets) d.set(s);
        d.resolve();
    } catch (const DeckError& e) {
        throw DeckError(fmt::format("{}: [set] or base deck: {}", path, e.what()));
    }
    return sc;
}

}  // namespace fragsph
