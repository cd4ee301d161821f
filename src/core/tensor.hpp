/** @file
 *  @brief Small vector/tensor types (Eigen fixed-size) and symmetric-tensor helpers shared by all layers. */
#pragma once

#include <Eigen/Dense>
#include <array>

namespace fragsph {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Symmetric 3x3 tensor stored as its six independent components (xx, yy, zz, xy, xz, yz).
using Sym6 = std::array<double, 6>;
/// Row and column of each Sym6 component.
inline constexpr int kSym6Row[6] = {0, 1, 2, 0, 0, 1}, kSym6Col[6] = {0, 1, 2, 1, 2, 2};

/// Expands a symmetric tensor to a full matrix.
inline Mat3 to_mat(const Sym6& s) {
    Mat3 m;
    m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
    return m;
}

/// Symmetric part of a matrix as six components.
inline Sym6 to_sym(const Mat3& m) {
    return {m(0, 0),
            m(1, 1),
            m(2, 2),
            0.5 * (m(0, 1) + m(1, 0)),
            0.5 * (m(0, 2) + m(2, 0)),
            0.5 * (m(1, 2) + m(2, 1))};
}

/// Double contraction s:s of a symmetric tensor with itself.
inline double ddot_self(const Sym6& s) {
    return s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
}

/// Von Mises equivalent of a deviatoric tensor: sqrt(3/2 S:S).
inline double von_mises(const Sym6& s) {
    return std::sqrt(1.5 * ddot_self(s));
}

}  // namespace fragsph
