/** @file
 *  @brief Body generators: bodies as the sites of a simple cubic lattice of period a that lie inside a
 *  shape. The impact axis is x; the body lies at x > 0 and moves toward the plane x = 0. */
#pragma once

#include <vector>

#include "core/tensor.hpp"

namespace fragsph {

/// Lattice sites of a sphere of diameter D [m], period a [m], with a site at the centre, kept if
/// |r| <= D/2; the lattice is rotated by `angle` [rad] about `axis` through the centre. The body is
/// then shifted so that its lowest particle sits at x = a/2 (the mirror image across x = 0 is then one
/// lattice period away: the spheres just touch) and the centre lies on the x axis.
std::vector<Vec3> make_sphere(double diameter, double a, double angle, const Vec3& axis);

/// Lattice sites of the box [0, lx] x [0, ly] x [0, lz] [m] at ((i + 1/2) a, (j + 1/2) a, (k + 1/2) a), so
/// that mirror planes on the box faces continue the lattice.
std::vector<Vec3> make_slab(double lx, double ly, double lz, double a);

/// Lattice sites of a cylinder of radius R and length L [m] with its axis along x, from x = 0 to x = L,
/// sites at ((i + 1/2) a, j a, k a) kept if y^2 + z^2 <= R^2.
std::vector<Vec3> make_cylinder(double radius, double length, double a);

/// Lattice sites of a ring (annulus) R_in <= r <= R_out in the x-y plane, of thickness lz along z: sites at
/// (i a, j a) about the centre and ((k + 1/2) a) in z, so that mirror planes at z = 0 and z = lz make it a
/// slice of an infinitely long tube; shifted so that its lowest particle sits at x = a/2.
std::vector<Vec3> make_ring(double inner_radius, double outer_radius, double lz, double a);

/// Number of sites of the sphere (cheaper than generating it).
std::size_t sphere_site_count(double diameter, double a);

}  // namespace fragsph
