/** @file
 *  @brief Atomic file writes: write a temporary file beside the target, then rename over it, so a killed
 *  run never leaves a half-written result. */
#pragma once

#include <string>
#include <string_view>

namespace fragsph {

/// Writes content to path atomically; throws std::runtime_error naming the path on failure.
void write_atomic(const std::string& path, std::string_view content);

}  // namespace fragsph
