/** @file
 *  @brief The centre of the reals of a body set up for a free-body test (the point its initial velocity
 *  field turns or stretches about). */
#pragma once

#include "core/particles.hpp"

namespace fragsph::test {

inline Vec3 centroid(const Particles& P) {
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < P.n_real; ++i) c += P.r.get(i);
    return c / static_cast<double>(P.n_real);
}

}  // namespace fragsph::test
