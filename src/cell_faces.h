/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl_gamma
{
namespace detail
{

/** For a positively oriented cell, the face opposite vertex k, its three
 * positions ordered so that the face normal points towards vertex k (into
 * the cell); reversed, it points out. */
constexpr int kFaceTowards[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

} // namespace detail
} // namespace pcl_gamma
