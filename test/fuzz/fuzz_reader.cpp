/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// libFuzzer target for one point-file parser (PCL_GAMMA_FUZZ_PARSER names
// it): any bytes give either an error with a message or points whose
// precision holds every coordinate. Crashes, hangs and leaks are the
// sanitizers' to find.

#include "point_files.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace pcl_gamma_samples;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  PointSet points;
  std::string error;
  const bool ok = PCL_GAMMA_FUZZ_PARSER(bytes, points, error);
  if (!ok && error.empty())
    std::abort(); // every failure says why
  if (ok && points.xyz.size() % 3 != 0)
    std::abort();
  if (ok && points.precision == Precision::Float32)
    for (const double v : points.xyz)
      if (!std::isnan(v) && static_cast<double>(static_cast<float>(v)) != v)
        std::abort(); // a float file gave a number no float holds
  return 0;
}
