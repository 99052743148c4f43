/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** Is the oriented triangle set a closed 2-manifold sphere: every edge in
 * exactly two triangles with opposite orientations, every vertex link one
 * cycle, connected, Euler characteristic 2? Topology only, for the
 * constriction's step-by-step self-check (DESIGN §1.3). \a threads: for its
 * per-vertex checks (0: one per hardware thread); the answer and the reason
 * do not depend on it. */
bool
isClosedSphere(const std::vector<std::array<std::uint32_t, 3>>& triangles,
               std::string* why,
               unsigned threads = 1);

/** Is the triangle set (orientation ignored) a disc: connected through its
 * edges, no edge in more than two triangles, at each vertex none or two
 * edges in one triangle only, Euler characteristic 1? Linear in its size up
 * to a sort; for local checks of a patch of a surface. */
bool
isDisc(const std::vector<std::array<std::uint32_t, 3>>& triangles);

} // namespace detail
} // namespace pcl_gamma
