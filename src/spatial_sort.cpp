/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "spatial_sort.h"

#include "parallel.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcl_gamma
{
namespace detail
{

namespace
{

/** The 21 low bits of v moved to every third bit (bit b to bit 3b). */
std::uint64_t
spreadBits3(std::uint32_t v)
{
  std::uint64_t x = v & 0x1fffffu;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

} // namespace

namespace
{

/** The Hilbert key of a point with kBits-bit coordinates. */
template <int kBits>
std::uint64_t
hilbertKeyOfBits(std::uint32_t x, std::uint32_t y, std::uint32_t z)
{
  std::uint32_t X[3] = {x, y, z};
  // Skilling's transform from axes to the "transposed" Hilbert index: undo the
  // excess work of the reflections and exchanges from the top bit down...
  // Without branches: the bits decide at random, so branches mispredict
  // about half the time (this runs twice per point in the pipeline).
  for (int bit = kBits - 1; bit > 0; --bit) {
    const std::uint32_t p = (1u << bit) - 1;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t set = 0u - ((X[i] >> bit) & 1u); // all ones when bit is set
      // set: X[0] ^= p; not set: exchange the low bits of X[0] and X[i].
      const std::uint32_t t = (X[0] ^ X[i]) & p & ~set;
      X[0] ^= (p & set) | t;
      X[i] ^= t;
    }
  }
  // ...then Gray-encode.
  X[1] ^= X[0];
  X[2] ^= X[1];
  std::uint32_t t = 0;
  for (int bit = kBits - 1; bit > 0; --bit)
    t ^= ((1u << bit) - 1) & (0u - ((X[2] >> bit) & 1u));
  for (std::uint32_t& v : X)
    v ^= t;
  // Interleave: bit b of X[0], X[1], X[2] become bits 3b+2, 3b+1, 3b.
  return (spreadBits3(X[0]) << 2) | (spreadBits3(X[1]) << 1) | spreadBits3(X[2]);
}

} // namespace

std::uint64_t
hilbertKey3(std::uint32_t x, std::uint32_t y, std::uint32_t z)
{
  return hilbertKeyOfBits<21>(x, y, z);
}

std::uint64_t
hilbertKey3Top(std::uint32_t x, std::uint32_t y, std::uint32_t z)
{
  // Each step of the transform changes only bits below the one it reads, so
  // the top 11 bits of each coordinate give the top 33 bits of the key.
  return hilbertKeyOfBits<11>(x >> 10, y >> 10, z >> 10) << 30;
}

std::uint32_t
hilbertKey2(std::uint32_t x, std::uint32_t y)
{
  // The classic quadrant recursion, from the top bit down: each quadrant
  // adds its rank along the curve, then the coordinates are turned into the
  // quadrant's own frame.
  constexpr std::uint32_t kMask = 0xffffu;
  x &= kMask;
  y &= kMask;
  std::uint32_t d = 0;
  for (std::uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
    d += s * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x ^= kMask;
        y ^= kMask;
      }
      std::swap(x, y);
    }
  }
  return d;
}

namespace
{

std::uint64_t
splitMix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/** Stable LSD radix sort of (key, index) pairs by the top 32 bits of the
 * 63-bit key, 8 bits per pass. Cells of the curve below 2^-10 of the
 * bounding box are not told apart, which costs nothing for point location
 * and halves the work of a full sort. */
void
radixSortByTopBits(std::pair<std::uint64_t, std::uint32_t>* a,
                   std::pair<std::uint64_t, std::uint32_t>* tmp,
                   std::size_t n)
{
  for (int shift = 31; shift < 63; shift += 8) {
    std::size_t count[257] = {0};
    for (std::size_t i = 0; i < n; ++i)
      ++count[((a[i].first >> shift) & 0xffu) + 1];
    for (int b = 0; b < 256; ++b)
      count[b + 1] += count[b];
    for (std::size_t i = 0; i < n; ++i)
      tmp[count[(a[i].first >> shift) & 0xffu]++] = a[i];
    std::swap(a, tmp);
  }
  // Four passes: the result is back in the original array.
}

/** Random permutation (Fisher-Yates), then rounds of geometrically growing
 * size, from the small first round to the last one holding 7/8 of the
 * points; each round is sorted along the curve. */
std::vector<std::uint32_t>
brioOrder(std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed,
          std::uint64_t seed,
          std::vector<std::uint32_t>* curve_keys = nullptr,
          std::vector<std::size_t>* round_starts = nullptr)
{
  const std::size_t n = keyed.size();
  std::uint64_t state = seed;
  for (std::size_t i = n - 1; i > 0; --i)
    std::swap(keyed[i], keyed[splitMix64(state) % (i + 1)]);
  std::size_t end = n;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> scratch(n);
  while (end > 0) {
    const std::size_t begin = end > 1000 ? end / 8 : 0;
    radixSortByTopBits(&keyed[begin], &scratch[begin], end - begin);
    if (round_starts)
      round_starts->insert(round_starts->begin(), begin);
    end = begin;
  }
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = keyed[i].second;
  if (curve_keys) {
    curve_keys->resize(n);
    for (std::size_t i = 0; i < n; ++i)
      (*curve_keys)[i] = std::uint32_t(keyed[i].first >> 31); // the bits the sort looks at
  }
  return order;
}

} // namespace

namespace
{

/** Each point's key on the 3D Hilbert curve over the bounding box, with its
 * index. */
std::vector<std::pair<std::uint64_t, std::uint32_t>>
hilbertKeyed(const double* xyz, std::size_t n, unsigned threads = 1)
{
  double lo[3], hi[3];
  for (int j = 0; j < 3; ++j)
    lo[j] = hi[j] = xyz[j];
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) {
      lo[j] = std::min(lo[j], xyz[3 * i + j]);
      hi[j] = std::max(hi[j], xyz[3 * i + j]);
    }
  // One scale for all axes keeps the curve's cells cubic.
  double extent = 0.0;
  for (int j = 0; j < 3; ++j)
    extent = std::max(extent, hi[j] - lo[j]);
  const double scale = extent > 0.0 && std::isfinite(extent) ? 2097151.0 / extent : 0.0;

  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  parallelFor(n, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t i = begin; i < end; ++i) {
      std::uint32_t q[3];
      for (int j = 0; j < 3; ++j) {
        const double s = (xyz[3 * i + j] - lo[j]) * scale;
        q[j] = s > 0.0 ? static_cast<std::uint32_t>(std::min(s, 2097151.0)) : 0u;
      }
      keyed[i] = {hilbertKey3Top(q[0], q[1], q[2]), static_cast<std::uint32_t>(i)};
    }
  });
  return keyed;
}

} // namespace

std::vector<std::uint32_t>
brioHilbertOrder(const double* xyz, std::size_t n, std::uint64_t seed)
{
  if (n == 0)
    return {};
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed = hilbertKeyed(xyz, n);
  return brioOrder(keyed, seed);
}

std::vector<std::uint32_t>
brioHilbertOrder(const double* xyz,
                 std::size_t n,
                 std::vector<std::uint32_t>& curve_keys,
                 std::vector<std::size_t>& round_starts,
                 unsigned threads)
{
  curve_keys.clear();
  round_starts.clear();
  if (n == 0)
    return {};
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed =
      hilbertKeyed(xyz, n, threadCount(threads));
  return brioOrder(keyed, 0x9e3779b97f4a7c15ull, &curve_keys, &round_starts);
}

std::vector<std::uint32_t>
hilbertOrder(const double* xyz, std::size_t n, unsigned threads)
{
  if (n == 0)
    return {};
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed =
      hilbertKeyed(xyz, n, threadCount(threads));
  std::vector<std::pair<std::uint64_t, std::uint32_t>> scratch(n);
  radixSortByTopBits(keyed.data(), scratch.data(), n);
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = keyed[i].second;
  return order;
}

std::vector<std::uint32_t>
brioHilbertOrder2d(const double* xy, std::size_t n, std::uint64_t seed)
{
  if (n == 0)
    return {};
  double lo[2] = {xy[0], xy[1]}, hi[2] = {xy[0], xy[1]};
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < 2; ++j) {
      lo[j] = std::min(lo[j], xy[2 * i + j]);
      hi[j] = std::max(hi[j], xy[2 * i + j]);
    }
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  // 16 bits per axis: the sort below looks at 32 bits of the key anyway.
  constexpr double kTop = 65535.0;
  const double scale = extent > 0.0 && std::isfinite(extent) ? kTop / extent : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t q[2];
    for (int j = 0; j < 2; ++j) {
      const double v = (xy[2 * i + j] - lo[j]) * scale;
      q[j] = v > 0.0 ? static_cast<std::uint32_t>(std::min(v, kTop)) : 0u;
    }
    keyed[i] = {std::uint64_t(hilbertKey2(q[0], q[1])) << 31, static_cast<std::uint32_t>(i)};
  }
  return brioOrder(keyed, seed);
}

} // namespace detail
} // namespace pcl_gamma
