/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Issue 11's measurement, before the viewpoints are used: synthetic range
// scans of a closed truth mesh (first hit of rays from a few viewpoints, each
// point with the viewpoint it was seen from), and how many of those lines of
// sight a reconstructed mesh crosses.

#include "mesh_distance.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pcl_gamma_bench
{

struct Scan
{
  std::vector<double> xyz;        ///< the points hit, x y z each
  std::vector<double> viewpoints; ///< per point, the viewpoint it was seen from
};

/**
 * \brief Casts \a rays rays from each of \a views viewpoints at the truth and
 * keeps the first hit of each ray that hits (Moeller-Trumbore, every
 * triangle; a bench tool, not fast). Views: 1 (one oblique camera) or 6 (the
 * axis directions), at three bounding-box diagonals from the box's centre;
 * ray directions uniform in the cone that holds the bounding sphere, from
 * std::mt19937_64(seed). Grazing hits (|cos| < \a min_cos between ray and
 * triangle normal) are dropped, as a scanner drops them.
 */
Scan
rayScan(const Mesh& truth, int views, std::size_t rays, std::uint64_t seed, double min_cos = 0.0);

/** \brief The lines of sight of a mesh: how many there were (points on some
 * triangle of the mesh) and how many cross it. */
struct SightLines
{
  std::size_t lines = 0;
  std::size_t crossed = 0;
};

/**
 * \brief For each point that is a vertex of \a triangles, does the open
 * segment from it to its viewpoint meet a triangle that does not hold the
 * point? Exact (pcl_gamma::predicates::orient3d); touching counts as meeting. Every
 * triangle against every segment, after a bounding-box test.
 */
SightLines
linesCrossed(const std::vector<double>& xyz,
             const std::vector<double>& viewpoints,
             const std::vector<std::array<std::uint32_t, 3>>& triangles);

} // namespace pcl_gamma_bench
