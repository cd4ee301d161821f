/** @file
 *  @brief The state the kernel benchmarks share: a propagator 200 steps into the paper's N = 17269 impact
 *  (plastic zone, failed particles and ghosts present), and the per-particle counter. */
#pragma once

#include <benchmark/benchmark.h>

#include <string>

#include "core/isa.hpp"
#include "io/config_builder.hpp"
#include "io/deck.hpp"
#include "io/deck_schema.hpp"
#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"

namespace fragsph::bench {

/// The shared state: a propagator 200 steps into the N = 17269 impact at 0.6 km/s, in the default scheme
/// or in the ls-dyna one (variable h).
struct State {
    RunConfig cfg;
    Propagator prop;
    explicit State(const char* scheme) : cfg(make_cfg(scheme)), prop(cfg.prop, make_initial_state(cfg)) {
        for (int s = 0; s < 200; ++s) prop.step();
    }
    static RunConfig make_cfg(const char* scheme) {
        Deck d = Deck::from_text(default_deck_text(), "bench");
        d.set("body.diameter=6.35 mm");
        d.set(std::string("sph.scheme=") + scheme);
        d.resolve();
        return prepare_run(d).cfg;
    }
};
inline State& state() {
    static State s("corrected");
    return s;
}
inline State& state_ls_dyna() {
    static State s("ls-dyna");
    return s;
}
/// Whether this CPU runs the instruction-set level isa.
inline bool cpu_has(Isa isa) {
    for (Isa s : supported_isas())
        if (s == isa) return true;
    return false;
}
/// The level a ".../level:K" benchmark asks for; false (and the benchmark skipped) if the CPU lacks it.
inline bool level_of(benchmark::State& st, Isa& isa) {
    isa = static_cast<Isa>(st.range(0));
    if (cpu_has(isa)) return true;
    st.SkipWithError("this CPU lacks the instruction-set level");
    return false;
}
inline void per_particle(benchmark::State& st, std::size_t n) {
    st.counters["per_particle"] = benchmark::Counter(
        static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace fragsph::bench
