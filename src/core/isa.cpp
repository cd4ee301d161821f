/** @file
 *  @brief Run-time detection of the instruction-set level. */
#include "core/isa.hpp"

namespace fragsph {

std::vector<Isa> supported_isas() {
    std::vector<Isa> out{Isa::Baseline};
#if FRAGSPH_ISA_LEVELS
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v3")) out.push_back(Isa::V3);
    if (__builtin_cpu_supports("x86-64-v4")) out.push_back(Isa::V4);
#endif
    return out;
}

Isa best_isa() {
    static const Isa best = supported_isas().back();
    return best;
}

const char* isa_name(Isa isa) {
    switch (isa) {
        case Isa::V3:
            return "x86-64-v3";
        case Isa::V4:
            return "x86-64-v4";
        default:
            return "baseline";
    }
}

}  // namespace fragsph
