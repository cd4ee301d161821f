/** @file
 *  @brief Lattice body generators. */
#include "core/body.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace fragsph {

namespace {
// A site exactly on the surface belongs to the body; the tolerance absorbs the rounding of (i a)^2.
constexpr double kRelTol = 1e-9;
}  // namespace

std::size_t sphere_site_count(double diameter, double a) {
    const double R = 0.5 * diameter;
    const long k = static_cast<long>(std::floor(R / a + kRelTol));
    const double lim = (R / a) * (R / a) * (1.0 + kRelTol);
    std::size_t n = 0;
    for (long i = -k; i <= k; ++i)
        for (long j = -k; j <= k; ++j)
            for (long l = -k; l <= k; ++l)
                if (static_cast<double>(i * i + j * j + l * l) <= lim) ++n;
    return n;
}

std::vector<Vec3> make_sphere(double diameter, double a, double angle, const Vec3& axis) {
    const double R = 0.5 * diameter;
    const long k = static_cast<long>(std::floor(R / a + kRelTol));
    const double lim = (R / a) * (R / a) * (1.0 + kRelTol);
    const Mat3 rot = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    std::vector<Vec3> pts;
    pts.reserve(sphere_site_count(diameter, a));
    for (long i = -k; i <= k; ++i)
        for (long j = -k; j <= k; ++j)
            for (long l = -k; l <= k; ++l)
                if (static_cast<double>(i * i + j * j + l * l) <= lim)
                    pts.push_back(
                        rot * Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(l)) *
                        a);
    double xmin = std::numeric_limits<double>::infinity();
    for (const auto& p : pts) xmin = std::min(xmin, p.x());
    const Vec3 shift(0.5 * a - xmin, 0.0, 0.0);
    for (auto& p : pts) p += shift;
    return pts;
}

std::vector<Vec3> make_slab(double lx, double ly, double lz, double a) {
    const long nx = static_cast<long>(std::floor(lx / a + kRelTol));
    const long ny = static_cast<long>(std::floor(ly / a + kRelTol));
    const long nz = static_cast<long>(std::floor(lz / a + kRelTol));
    std::vector<Vec3> pts;
    pts.reserve(static_cast<std::size_t>(std::max(0L, nx * ny * nz)));
    for (long i = 0; i < nx; ++i)
        for (long j = 0; j < ny; ++j)
            for (long l = 0; l < nz; ++l) pts.emplace_back((i + 0.5) * a, (j + 0.5) * a, (l + 0.5) * a);
    return pts;
}

std::vector<Vec3> make_cylinder(double radius, double length, double a) {
    const long nx = static_cast<long>(std::floor(length / a + kRelTol));
    const long k = static_cast<long>(std::floor(radius / a + kRelTol));
    const double lim = (radius / a) * (radius / a) * (1.0 + kRelTol);
    std::vector<Vec3> pts;
    for (long i = 0; i < nx; ++i)
        for (long j = -k; j <= k; ++j)
            for (long l = -k; l <= k; ++l)
                if (static_cast<double>(j * j + l * l) <= lim) pts.emplace_back((i + 0.5) * a, j * a, l * a);
    return pts;
}

std::vector<Vec3> make_ring(double inner_radius, double outer_radius, double lz, double a) {
    const long k = static_cast<long>(std::floor(outer_radius / a + kRelTol));
    const long nz = static_cast<long>(std::floor(lz / a + kRelTol));
    const double hi = (outer_radius / a) * (outer_radius / a) * (1.0 + kRelTol);
    const double lo = (inner_radius / a) * (inner_radius / a) * (1.0 - kRelTol);
    std::vector<Vec3> pts;
    for (long i = -k; i <= k; ++i)
        for (long j = -k; j <= k; ++j) {
            const auto r2 = static_cast<double>(i * i + j * j);
            if (r2 > hi || r2 < lo) continue;
            for (long l = 0; l < nz; ++l)
                pts.emplace_back((static_cast<double>(i + k) + 0.5) * a, static_cast<double>(j) * a,
                                 (l + 0.5) * a);
        }
    return pts;
}

}  // namespace fragsph
