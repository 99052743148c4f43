/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The tests' own count of lines of sight that cross a mesh (issue 11),
// independent of the library's (src/sight_lines.cpp): brute force over the
// triangles, orientation signs only.

#include "hamilton_validator.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_gamma_test
{

/** The points (every \a every-th, from 0) whose open segment to their
 * viewpoint (\a viewpoints: 3 values for all, or 3 per point) meets a
 * triangle not incident to the point; a segment in a triangle's plane
 * counts as crossing (random data never has one). */
std::vector<std::uint32_t>
countCrossed(const std::vector<double>& xyz,
             const std::vector<double>& viewpoints,
             const std::vector<Triangle>& triangles,
             std::size_t every = 1);

} // namespace pcl_gamma_test
