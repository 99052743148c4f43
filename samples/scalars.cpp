/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "scalars.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

namespace pcl_gamma_samples
{
namespace
{

template <typename T>
T
load(const unsigned char* p, bool big_endian)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (big_endian)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(b[i], b[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, b, sizeof(T));
  return value;
}

template <typename T>
bool
parseInteger(const char* s, double& value)
{
  char* end = nullptr;
  errno = 0;
  if (std::numeric_limits<T>::is_signed) {
    const long long v = std::strtoll(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE || v < std::numeric_limits<T>::min() ||
        v > std::numeric_limits<T>::max())
      return false;
    value = static_cast<double>(v);
  }
  else {
    // strtoull wraps "-1" around: unsigned fields take no sign.
    if (*s == '-')
      return false;
    const unsigned long long v = std::strtoull(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE || v > std::numeric_limits<T>::max())
      return false;
    value = static_cast<double>(v);
  }
  return true;
}

} // namespace

std::size_t
scalarBytes(Scalar s)
{
  switch (s) {
  case Scalar::Int8:
  case Scalar::UInt8:
    return 1;
  case Scalar::Int16:
  case Scalar::UInt16:
    return 2;
  case Scalar::Int32:
  case Scalar::UInt32:
  case Scalar::Float32:
    return 4;
  case Scalar::Int64:
  case Scalar::UInt64:
  case Scalar::Float64:
    return 8;
  }
  return 0;
}

Precision
precisionOf(Scalar s)
{
  // A float has a 24-bit significand: 8- and 16-bit integers fit, 32-bit ones not.
  switch (s) {
  case Scalar::Int8:
  case Scalar::UInt8:
  case Scalar::Int16:
  case Scalar::UInt16:
  case Scalar::Float32:
    return Precision::Float32;
  default:
    return Precision::Float64;
  }
}

bool
parseScalar(const std::string& token, Scalar s, double& value)
{
  const char* c = token.c_str();
  char* end = nullptr;
  switch (s) {
  case Scalar::Float32: {
    errno = 0;
    const float v = std::strtof(c, &end);
    // ERANGE on underflow still yields the nearest float: keep it.
    if (end == c || *end != '\0' || (errno == ERANGE && std::isinf(v)))
      return false;
    value = v;
    return true;
  }
  case Scalar::Float64: {
    errno = 0;
    const double v = std::strtod(c, &end);
    if (end == c || *end != '\0' || (errno == ERANGE && std::isinf(v)))
      return false;
    value = v;
    return true;
  }
  case Scalar::Int8:
    return parseInteger<std::int8_t>(c, value);
  case Scalar::UInt8:
    return parseInteger<std::uint8_t>(c, value);
  case Scalar::Int16:
    return parseInteger<std::int16_t>(c, value);
  case Scalar::UInt16:
    return parseInteger<std::uint16_t>(c, value);
  case Scalar::Int32:
    return parseInteger<std::int32_t>(c, value);
  case Scalar::UInt32:
    return parseInteger<std::uint32_t>(c, value);
  case Scalar::Int64:
    return parseInteger<std::int64_t>(c, value);
  case Scalar::UInt64:
    return parseInteger<std::uint64_t>(c, value);
  }
  return false;
}

double
decodeScalar(const unsigned char* p, Scalar s, bool big_endian)
{
  switch (s) {
  case Scalar::Int8:
    return load<std::int8_t>(p, big_endian);
  case Scalar::UInt8:
    return load<std::uint8_t>(p, big_endian);
  case Scalar::Int16:
    return load<std::int16_t>(p, big_endian);
  case Scalar::UInt16:
    return load<std::uint16_t>(p, big_endian);
  case Scalar::Int32:
    return load<std::int32_t>(p, big_endian);
  case Scalar::UInt32:
    return load<std::uint32_t>(p, big_endian);
  case Scalar::Int64:
    return static_cast<double>(load<std::int64_t>(p, big_endian));
  case Scalar::UInt64:
    return static_cast<double>(load<std::uint64_t>(p, big_endian));
  case Scalar::Float32:
    return load<float>(p, big_endian);
  case Scalar::Float64:
    return load<double>(p, big_endian);
  }
  return 0.0;
}

} // namespace pcl_gamma_samples
