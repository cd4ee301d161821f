/** @file
 *  @brief The CLI's error contract in one place: a bad deck or input exits 2, a non-finite simulation 3,
 *  anything else 1, each with one line on stderr. */
#pragma once

#include <fmt/format.h>

#include "io/deck.hpp"
#include "solver/health.hpp"

namespace fragsph {

/// Runs f() and maps its exceptions to exit codes.
template <class F>
int with_exit_codes(F&& f) {
    try {
        return f();
    } catch (const DeckError& e) {
        fmt::print(stderr, "fragsph: error: {}\n", e.what());
        return 2;
    } catch (const NonFiniteError& e) {
        fmt::print(stderr, "fragsph: error: {}\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        fmt::print(stderr, "fragsph: error: {}\n", e.what());
        return 1;
    }
}

}  // namespace fragsph
