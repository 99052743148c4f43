/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// An independent checker of Hamilton polyhedra (DESIGN §1), for the tests. It
// does not use the engine's bookkeeping, only the triangles, the points and
// the exact orientation predicate.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_gamma_test
{

using Triangle = std::array<std::uint32_t, 3>;

/**
 * True when \a triangles is a Hamilton polyhedron through the points whose
 * indices are in \a vertices (the distinct input points): every such vertex
 * is referenced and no other; 2V - 4 triangles; every edge in exactly two
 * triangles with opposite orientations; every vertex link a single cycle; one
 * connected component; Euler characteristic 2; positive signed volume
 * (outward normals); and no two triangles intersect except in a shared edge
 * or vertex (exact, with a uniform grid to find candidate pairs).
 * On failure \a why says what is wrong.
 */
bool
isHamiltonPolyhedron(const std::vector<double>& xyz,
                     const std::vector<std::uint32_t>& vertices,
                     const std::vector<Triangle>& triangles,
                     std::string* why);

/** The first index of each group of exactly equal points (x y z triples),
 * ascending: the \a vertices of isHamiltonPolyhedron() for a mesh through
 * every distinct point. */
std::vector<std::uint32_t>
distinctPoints(const std::vector<double>& xyz);

/** Only the self-intersection part of isHamiltonPolyhedron(). */
bool
hasNoSelfIntersection(const std::vector<double>& xyz,
                      const std::vector<Triangle>& triangles,
                      std::string* why);

} // namespace pcl_gamma_test
