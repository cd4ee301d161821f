/** @file
 *  @brief The build that produced a result: "<version>+<git describe --dirty>" of the source tree it was
 *  compiled from (generated at every build by cmake/build_id.cmake). Runs record it in summary.json, and a
 *  study lists the builds of the runs in its store, so results of different code are not mixed unnoticed. */
#pragma once

namespace fragsph {

const char* build_id();

}  // namespace fragsph
