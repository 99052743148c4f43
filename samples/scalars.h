/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The scalar types of PCD and PLY fields, read from text or bytes into the
// double that holds them exactly (64-bit integers beyond 2^53 excepted).

#include "point_files.h"

#include <cstddef>
#include <string>

namespace pcl_gamma_samples
{

enum class Scalar
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/** Bytes of one value. */
std::size_t
scalarBytes(Scalar s);

/** Float32 when a float holds every value of \a s exactly, else Float64. */
Precision
precisionOf(Scalar s);

/** Parses the whole of \a token as a value of type \a s (floats: strtof or
 * strtod, so "nan" and "inf" are accepted; integers: in the type's range).
 * False on anything else, on a float that overflows, or a non-integer. */
bool
parseScalar(const std::string& token, Scalar s, double& value);

/** The value of type \a s stored at \a p (\a big_endian: byte order). */
double
decodeScalar(const unsigned char* p, Scalar s, bool big_endian);

} // namespace pcl_gamma_samples
