/** @file
 *  @brief The key table, material presets and the generated default deck. */
#include "io/deck_schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "io/deck.hpp"
#include "solver/run_config.hpp"

namespace fragsph {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
using K = KeyKind;

/// The position of a Choice key's resolved word among its words (Deck::resolve admits no other word).
int choice_index(const Deck& d, const KeySpec& k) {
    return choice_index(k, d.text(k.full()));
}

// One overload per field type: a key's resolved value into its RunConfig field.
void assign(const Deck& d, const KeySpec& k, double& f) {
    f = d.number(k.full());
}
void assign(const Deck& d, const KeySpec& k, bool& f) {
    f = k.kind == K::Choice ? choice_index(d, k) != 0 : d.boolean(k.full());
}
void assign(const Deck& d, const KeySpec& k, int& f) {
    f = k.kind == K::Choice ? choice_index(d, k) : static_cast<int>(d.integer(k.full()));
}
void assign(const Deck& d, const KeySpec& k, std::int64_t& f) {
    f = d.integer(k.full());
}
void assign(const Deck& d, const KeySpec& k, std::uint64_t& f) {
    f = static_cast<std::uint64_t>(d.integer(k.full()));
}
void assign(const Deck& d, const KeySpec& k, std::string& f) {
    f = d.text(k.full());
}
template <class E>
requires std::is_enum_v<E>
void assign(const Deck& d, const KeySpec& k, E& f) {
    f = static_cast<E>(choice_index(d, k));  // the enum lists its values in the order of the key's words
}

// The binding of a key to the RunConfig field `field` (a member path such as prop.sph.av_alpha).
#define TO(field) +[](const Deck& d, const KeySpec& k, RunConfig& c) { assign(d, k, c.field); }

const std::vector<KeySpec> kSchema = {
    // [material]
    {"material", "preset", K::Choice, Dim::None, "\"al-myagkov\"", -inf, inf, false, false,
     "al-myagkov|steel-42crmo4", "material data set; any constant below overrides it (DESIGN 5)"},
    {"material", "eos", K::Choice, Dim::None, "", -inf, inf, false, false, "mie-gruneisen|linear",
     "equation of state", TO(prop.material.eos_kind)},
    {"material", "strength", K::Choice, Dim::None, "", -inf, inf, false, false,
     "johnson-cook|elastic-plastic|none", "deviatoric response (elastic-plastic: Y = A)",
     TO(prop.material.yield.kind)},
    {"material", "rho0", K::Quantity, Dim::Density, "", 0, 1e5, true, false, "", "reference density",
     TO(prop.material.rho0)},
    {"material", "c0", K::Quantity, Dim::Velocity, "", 0, 1e5, true, false, "",
     "bulk sound speed (Hugoniot intercept)", TO(prop.material.mg.c0)},
    {"material", "s", K::Quantity, Dim::None, "", 0, 10, false, false, "", "Hugoniot slope, Us = c0 + s up",
     TO(prop.material.mg.s)},
    {"material", "gamma0", K::Quantity, Dim::None, "", 0, 10, false, false, "", "Grueneisen coefficient",
     TO(prop.material.mg.gamma0)},
    {"material", "G", K::Quantity, Dim::Stress, "", 0, 1e13, false, false, "", "shear modulus",
     TO(prop.material.G)},
    {"material", "poisson", K::Quantity, Dim::None, "", -1, 0.5, true, true, "",
     "Poisson ratio: optional instead of G, G = 3K(1-2nu)/(2(1+nu)) with K = rho0 c0^2"},
    {"material", "A", K::Quantity, Dim::Stress, "", 0, 1e12, false, false, "", "Johnson-Cook yield stress Y0",
     TO(prop.material.yield.A)},
    {"material", "B", K::Quantity, Dim::Stress, "", 0, 1e12, false, false, "",
     "Johnson-Cook hardening modulus", TO(prop.material.yield.B)},
    {"material", "n", K::Quantity, Dim::None, "", 0, 2, false, false, "", "Johnson-Cook hardening exponent",
     TO(prop.material.yield.n)},
    {"material", "C", K::Quantity, Dim::None, "", 0, 1, false, false, "",
     "Johnson-Cook strain-rate coefficient", TO(prop.material.yield.C)},
    {"material", "m", K::Quantity, Dim::None, "", 0, 10, true, false, "",
     "Johnson-Cook thermal-softening exponent", TO(prop.material.yield.m)},
    {"material", "Tm", K::Quantity, Dim::Temperature, "", 0, 1e5, true, false, "", "melting temperature",
     TO(prop.material.yield.Tm)},
    {"material", "T0", K::Quantity, Dim::Temperature, "", 0, 1e5, true, false, "",
     "initial (room) temperature", TO(prop.material.yield.T0)},
    {"material", "Cv", K::Quantity, Dim::SpecificHeat, "", 0, 1e6, true, false, "",
     "specific heat, T = T0 + e/Cv", TO(prop.material.Cv)},
    {"material", "eps0", K::Quantity, Dim::Rate, "", 0, 1e15, true, false, "",
     "Johnson-Cook reference strain rate (1/s: high-rate regime, 1e6/s: low-rate regime)",
     TO(prop.material.yield.eps0)},
    {"material", "rate", K::Choice, Dim::None, "\"plastic\"", -inf, inf, false, false, "plastic|total",
     "strain rate of the Johnson-Cook rate term: the equivalent plastic strain rate of the return (the "
     "paper's eq. 15), or the effective total strain rate sqrt(2/3 D:D), which scales the yield stress "
     "before the return (LS-DYNA *MAT_JOHNSON_COOK VP = 0)",
     TO(prop.material.yield.rate_measure)},
    {"material", "sigma_p", K::Quantity, Dim::Stress, "", 0, 1e12, true, false, "",
     "spall strength (maximum principal stress); may also be set as fracture.sigma_p",
     TO(prop.material.sigma_p)},
    // [body]
    {"body", "shape", K::Choice, Dim::None, "\"sphere\"", -inf, inf, false, false,
     "sphere|slab|cylinder|ring",
     "sphere (diameter), slab (length x width x height), cylinder along x (radius, length), ring in the x-y "
     "plane (radius, inner_radius, height along z)",
     TO(body.shape)},
    {"body", "diameter", K::Quantity, Dim::Length, "\"3 mm\"", 0, 10, true, false, "", "sphere diameter D",
     TO(body.diameter)},
    {"body", "lattice", K::Quantity, Dim::Length, "\"0.198 mm\"", 0, 1, true, false, "",
     "simple cubic lattice period a", TO(body.lattice)},
    {"body", "rotation", K::Quantity, Dim::Angle, "\"0 deg\"", -1e3, 1e3, false, false, "random",
     "lattice rotation about rotation_axis; \"random\": drawn from run.seed in [0, 90) deg",
     TO(body.rotation)},
    {"body", "rotation_axis", K::Choice, Dim::None, "\"x\"", -inf, inf, false, false, "x|y|z",
     "axis of the lattice rotation (x is the impact axis)", TO(body.rotation_axis)},
    {"body", "length", K::Quantity, Dim::Length, "\"10 mm\"", 0, 10, true, false, "",
     "slab/cylinder extent along the impact axis x", TO(body.length)},
    {"body", "width", K::Quantity, Dim::Length, "\"1.188 mm\"", 0, 10, true, false, "", "slab extent along y",
     TO(body.width)},
    {"body", "height", K::Quantity, Dim::Length, "\"1.188 mm\"", 0, 10, true, false, "",
     "slab extent along z; ring thickness along z", TO(body.height)},
    {"body", "radius", K::Quantity, Dim::Length, "\"3.2 mm\"", 0, 10, true, false, "",
     "cylinder radius; outer radius of a ring", TO(body.radius)},
    {"body", "inner_radius", K::Quantity, Dim::Length, "\"3 cm\"", 0, 10, false, false, "",
     "inner radius of a ring", TO(body.inner_radius)},
    // [boundary]
    {"boundary", "planes", K::TextList, Dim::Length, "[\"x = 0\"]", -inf, inf, false, false, "",
     "mirror symmetry planes \"<axis> = <position>\", each with the whole body on one side; x = 0 is the "
     "impact plane"},
    {"boundary", "contact", K::TextList, Dim::Length, "[]", -inf, inf, false, false, "",
     "planes of boundary.planes that push but never pull (frictionless contact of a body with its image, "
     "which opens under tension); the others weld the body to its image"},
    // [impact]
    {"impact", "velocity", K::Quantity, Dim::Velocity, "\"0.6 km/s\"", 0, 2e4, false, false, "",
     "impact speed V toward the plane x = 0 (the body moves along -x)", TO(velocity)},
    // [sph]
    {"sph", "scheme", K::Choice, Dim::None, "\"corrected\"", -inf, inf, false, false, "corrected|ls-dyna",
     "numerical scheme: corrected (corrected gradients, fixed h, alpha 1, beta 2) or ls-dyna (LS-DYNA's SPH "
     "defaults: plain gradients, variable h, alpha 0.06, beta 1.5; docs/parity.md); a key below overrides "
     "it"},
    {"sph", "kernel", K::Choice, Dim::None, "\"cubic-spline\"", -inf, inf, false, false,
     "cubic-spline|wendland-c2", "smoothing kernel (support 2h)"},
    {"sph", "h_factor", K::Quantity, Dim::None, "1.2", 0.8, 3.0, false, false, "", "smoothing length h / a"},
    {"sph", "cfl", K::Quantity, Dim::None, "0.3", 0, 1, true, false, "", "Courant number", TO(prop.cfl)},
    {"sph", "integrator", K::Choice, Dim::None, "\"predictor-corrector\"", -inf, inf, false, false,
     "predictor-corrector|leapfrog|central",
     "time integration: the predictor-corrector (one evaluation a step), central differences for the "
     "motion in kick-drift-kick form (LS-DYNA's explicit scheme) with the same trapezoidal update of rho, e, "
     "h and S (two evaluations a step), or central differences in LS-DYNA's order: the stress advanced by "
     "the mid-step velocity gradient between the two passes, the forces of the new stress (one evaluation "
     "and a lighter pass on the last step's pairs a step)",
     TO(prop.integrator)},
    {"sph", "skin", K::Quantity, Dim::None, "0.1", 0, 1, false, false, "",
     "neighbour-list skin as a fraction of the support 2h (lists rebuilt when particles may cross it)",
     TO(prop.sph.skin)},
    {"sph", "av_alpha", K::Quantity, Dim::None, "1.0", 0, 10, false, false, "", "artificial viscosity alpha",
     TO(prop.sph.av_alpha)},
    {"sph", "av_beta", K::Quantity, Dim::None, "2.0", 0, 20, false, false, "", "artificial viscosity beta",
     TO(prop.sph.av_beta)},
    {"sph", "av_eta", K::Quantity, Dim::None, "0.1", 0, 1, true, false, "",
     "viscosity singularity guard eta/h", TO(prop.sph.av_eta)},
    {"sph", "artificial_stress", K::Quantity, Dim::None, "0", 0, 1, false, false, "",
     "Monaghan's artificial stress epsilon against the tensile instability (0: off; 0.3 in Gray et al. "
     "2001)",
     TO(prop.sph.art_stress)},
    {"sph", "artificial_stress_n", K::Integer, Dim::None, "4", 1, 8, false, false, "",
     "exponent n of the artificial-stress weight (W(r)/W(a))^n", TO(prop.sph.art_stress_n)},
    {"sph", "hourglass", K::Quantity, Dim::None, "0", 0, 100, false, false, "",
     "hourglass penalty factor xi (Zhang, Wu, Lourenco & Hu 2024; 0: off)", TO(prop.sph.hourglass)},
    {"sph", "gradient_correction", K::Boolean, Dim::None, "true", -inf, inf, false, false, "",
     "corrected kernel gradients (exact linear fields, exact angular momentum)", TO(prop.sph.corrected)},
    {"sph", "momentum_form", K::Choice, Dim::None, "\"volume\"", -inf, inf, false, false, "volume|density",
     "stress term of the momentum equation: volume, V_i V_j (T_i + T_j) (Bonet-Lok), or density, m_i m_j "
     "(sigma_i/rho_i^2 + sigma_j/rho_j^2) with L_i from m_j/rho_i (the usual SPH form; needs "
     "gradient_correction = false)",
     TO(prop.sph.density_form)},
    {"sph", "smoothing", K::Choice, Dim::None, "\"fixed\"", -inf, inf, false, false, "fixed|variable",
     "smoothing length: fixed at h_factor a, or variable per particle (dh/dt = h div v / 3, pair-mean h)",
     TO(prop.sph.variable_h)},
    {"sph", "h_min", K::Quantity, Dim::None, "0.2", 0, 1, true, false, "",
     "variable smoothing: lower bound of h / initial h (LS-DYNA HMIN)", TO(prop.sph.h_min)},
    {"sph", "h_max", K::Quantity, Dim::None, "2.0", 1, 10, false, false, "",
     "variable smoothing: upper bound of h / initial h (LS-DYNA HMAX)", TO(prop.sph.h_max)},
    {"sph", "pair_precision", K::Choice, Dim::None, "\"double\"", -inf, inf, false, false, "double|single",
     "precision of the kernel factors pass 1 stores for pass 2 (single: 4 bytes a pair fewer; the sums stay "
     "in double)",
     TO(prop.sph.single_pairs)},
    // [fracture]
    {"fracture", "model", K::Choice, Dim::None, "\"max-principal-stress\"", -inf, inf, false, false,
     "max-principal-stress|none", "spall model"},
    {"fracture", "sigma_p", K::Quantity, Dim::Stress, "", 0, 1e12, true, false, "",
     "spall strength (default: material value)"},
    // [fragments]
    {"fragments", "link", K::Quantity, Dim::None, "1.5", 0.5, 10, false, false, "",
     "friends-of-friends link length in lattice periods", TO(link)},
    // [run]
    {"run", "t_end", K::Quantity, Dim::Time, "\"auto\"", 0, 1, true, false, "auto",
     "end time; \"auto\": when the census is unchanged over t_window after t_min"},
    {"run", "t_min", K::Quantity, Dim::Time, "\"auto\"", 0, 1, true, false, "auto",
     "earliest automatic stop; \"auto\" = 10 L/c0 (L: body size along x)"},
    {"run", "t_window", K::Quantity, Dim::Time, "\"auto\"", 0, 1, true, false, "auto",
     "census must be unchanged this long; \"auto\" = 5 L/c0"},
    {"run", "settle_tol", K::Quantity, Dim::None, "1e-4", 0, 0.5, false, false, "",
     "automatic stop: the largest fraction and (M2/M1)/m_tot may move by this fraction of their values at "
     "the window's start (0: the fragment count and the largest fragment must not change over t_window; "
     "1e-4 keeps V_c and M_avr, docs/performance.md)",
     TO(stop.settle_tol)},
    {"run", "t_window_long", K::Quantity, Dim::Time, "\"auto\"", 0, 1, true, false, "auto",
     "the second automatic-stop rule's window; \"auto\" = 12 L/c0"},
    {"run", "settle_tol_long", K::Quantity, Dim::None, "1e-3", 0, 0.5, false, false, "",
     "the second automatic-stop rule: the run also ends once the largest fraction and (M2/M1)/m_tot have "
     "stayed within this fraction of their values over t_window_long (0: no second rule)",
     TO(stop.settle_tol_long)},
    {"run", "census_every", K::Quantity, Dim::Time, "\"auto\"", 0, 1, true, false, "auto",
     "census interval; \"auto\" = L/(4 c0)"},
    {"run", "t_max", K::Quantity, Dim::Time, "\"auto\"", 0, 1, true, false, "auto",
     "hard stop for t_end = auto; \"auto\" = 6 t_min"},
    {"run", "threads", K::Integer, Dim::None, "0", 0, 4096, false, false, "", "OpenMP threads (0: all cores)",
     TO(threads)},
    {"run", "seed", K::Integer, Dim::None, "1", 0, 9.0e15, false, false, "",
     "seed of random choices (rotation)", TO(seed)},
    {"run", "checkpoint_every", K::Quantity, Dim::Time, "0", 0, 1, false, false, "",
     "simulated time between checkpoints (checkpoint.bin, written atomically; fragsph run --resume DIR "
     "continues from it bit for bit; 0: none, but an interrupted run still writes one)",
     TO(checkpoint_every)},
    {"run", "max_particles", K::Integer, Dim::None, "5000000", 1, 9.0e15, false, false, "",
     "refuse a body with more particles than this (about 4 KiB of memory each; the default fits 24 GiB)"},
    {"run", "max_steps", K::Integer, Dim::None, "0", 0, 9.0e15, false, false, "", "step limit (0: none)",
     TO(stop.max_steps)},
    // [output]
    {"output", "dir", K::Text, Dim::None, "\"out/run\"", -inf, inf, false, false, "", "output directory",
     TO(out_dir)},
    {"output", "vtu_every", K::Quantity, Dim::Time, "0", 0, 1, false, false, "",
     "ParaView snapshot interval (0: none)", TO(vtu_every)},
    {"output", "final_state", K::Boolean, Dim::None, "false", -inf, inf, false, false, "",
     "write final_state.bin (x, y, z of every particle, float64) for re-clustering with other link lengths, "
     "final_failed.bin (each particle's spall flag, one byte), and with a variable h final_h.bin (each "
     "particle's h, float64)",
     TO(final_state)},
    {"output", "progress", K::Boolean, Dim::None, "true", -inf, inf, false, false, "",
     "progress lines on stderr", TO(progress)},
};
#undef TO

}  // namespace

std::span<const KeySpec> deck_schema() {
    return kSchema;
}

const KeySpec* find_key(std::string_view section, std::string_view key) {
    for (const auto& k : kSchema)
        if (k.section == section && k.key == key) return &k;
    return nullptr;
}

bool known_section(std::string_view section) {
    for (const auto& k : kSchema)
        if (k.section == section) return true;
    return false;
}

std::vector<std::string_view> choice_words(const KeySpec& k) {
    std::vector<std::string_view> out;
    for (std::string_view w = k.words; !w.empty();) {
        const auto bar = w.find('|');
        out.push_back(w.substr(0, bar));
        w = bar == std::string_view::npos ? std::string_view{} : w.substr(bar + 1);
    }
    return out;
}

int choice_index(const KeySpec& k, std::string_view word) {
    const auto words = choice_words(k);
    const auto it = std::find(words.begin(), words.end(), word);
    return it == words.end() ? -1 : static_cast<int>(it - words.begin());
}

std::string allowed_range(const KeySpec& k) {
    switch (k.kind) {
        case KeyKind::Choice:
            return fmt::format("one of {}", fmt::join(choice_words(k), ", "));
        case KeyKind::Boolean:
            return "true or false";
        case KeyKind::Text:
            return "a string";
        case KeyKind::TextList:
            return "a list of strings";
        default:
            break;
    }
    const std::string unit(si_unit(k.dim));
    std::string r;
    const bool has_lo = k.lo > -inf, has_hi = k.hi < inf;
    if (has_lo && has_hi)
        r = fmt::format("{} {} x {} {}", k.lo, k.lo_open ? "<" : "<=", k.hi_open ? "<" : "<=", k.hi);
    else if (has_lo)
        r = fmt::format("{} {}", k.lo_open ? ">" : ">=", k.lo);
    else if (has_hi)
        r = fmt::format("{} {}", k.hi_open ? "<" : "<=", k.hi);
    if (!unit.empty()) r += " " + unit;
    if (k.kind == KeyKind::Integer) r += " (integer)";
    if (!k.words.empty()) r += ", or \"" + std::string(k.words) + "\"";
    return r;
}

std::string default_deck_text() {
    std::string out =
        "# fragsph run deck. Quantities are SI numbers or strings with a unit (\"0.198 mm\", \"0.6 km/s\",\n"
        "# \"1.15 GPa\", \"60 us\", \"90 deg\"). Commented keys take the value shown (the material "
        "preset's).\n"
        "# Override any key on the command line: fragsph run deck.toml --set impact.velocity=0.55 km/s\n";
    std::string_view section;
    for (const auto& k : kSchema) {
        if (k.section != section) {
            section = k.section;
            out += fmt::format("\n[{}]\n", section);
        }
        std::string_view value = k.def;
        // A key that a scheme sets stays commented, or the deck would pin it against sph.scheme.
        bool commented = !scheme_value("ls-dyna", k.full()).empty();
        if (value.empty()) {
            value = k.section == "material" ? preset_value("al-myagkov", k.key) : std::string_view{};
            commented = true;
        }
        const std::string unit = k.dim == Dim::None ? std::string() : fmt::format(" [{}]", si_unit(k.dim));
        const std::string line = value.empty()
                                     ? fmt::format("# {} =", k.key)
                                     : fmt::format("{}{} = {}", commented ? "# " : "", k.key, value);
        out += fmt::format("{:<36} # {}{}; {}\n", line, k.doc, unit, allowed_range(k));
    }
    return out;
}

}  // namespace fragsph
