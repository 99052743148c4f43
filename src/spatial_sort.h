/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** Key of a point with 21-bit quantised coordinates on the 3D Hilbert curve
 * (Skilling 2004, "Programming the Hilbert curve"). */
std::uint64_t
hilbertKey3(std::uint32_t x, std::uint32_t y, std::uint32_t z);

/** hilbertKey3() with bits 0..29 left zero, in about half the time: the
 * sorts look only at bits 31 and up. */
std::uint64_t
hilbertKey3Top(std::uint32_t x, std::uint32_t y, std::uint32_t z);

/** Key of a point with 16-bit quantised coordinates on the 2D Hilbert curve. */
std::uint32_t
hilbertKey2(std::uint32_t x, std::uint32_t y);

/**
 * An insertion order for incremental Delaunay: a biased randomized insertion
 * order (BRIO, Amenta, Choi & Rote 2003) whose rounds are each sorted along a
 * Hilbert curve, so that consecutive points are close (short walks) while the
 * rounds keep the randomized bound on the work. Deterministic for a seed.
 */
std::vector<std::uint32_t>
brioHilbertOrder(const double* xyz, std::size_t n, std::uint64_t seed = 0x9e3779b97f4a7c15ull);

/** The same order (default seed), with each point's key on the curve in
 * \a curve_keys (its top 32 bits, by insertion rank: ascending within a
 * round) and the first rank of each round in \a round_starts; \a threads
 * (0: all) compute the keys. */
std::vector<std::uint32_t>
brioHilbertOrder(const double* xyz,
                 std::size_t n,
                 std::vector<std::uint32_t>& curve_keys,
                 std::vector<std::size_t>& round_starts,
                 unsigned threads = 1);

/** The points along the 3D Hilbert curve over their bounding box (cells of
 * 2^-10 of it; points in one cell keep their order, so equal points do).
 * Indices into \a xyz; \a threads (0: all) compute the keys. */
std::vector<std::uint32_t>
hilbertOrder(const double* xyz, std::size_t n, unsigned threads = 1);

/** The same for 2D points (x,y pairs), along the 2D Hilbert curve. */
std::vector<std::uint32_t>
brioHilbertOrder2d(const double* xy, std::size_t n, std::uint64_t seed = 0x9e3779b97f4a7c15ull);

} // namespace detail
} // namespace pcl_gamma
