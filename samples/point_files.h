/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Reading point files for the command-line programs, keeping the file's own
// numbers (DESIGN §4): coordinates come out as doubles that equal what the
// file holds, and the precision says whether those are floats (32-bit fields)
// or doubles. The parsers work on the file's bytes, so the fuzz targets call
// them directly.

#include <string>
#include <vector>

namespace pcl_gamma_samples
{

/** \brief The precision of a file's coordinates. */
enum class Precision
{
  Float32, ///< every coordinate is a float (float fields, or integers a float holds)
  Float64  ///< doubles: text formats, double fields, 32- and 64-bit integers
};

/** The extension of \a path with its dot, in lower case ("" when none). */
std::string
lowerExtension(const std::string& path);

/** "float" or "double". */
const char*
precisionName(Precision p);

/** \brief Points as the file stores them: x,y,z triples, in file order,
 * non-finite ones included (the caller decides what to do with them). */
struct PointSet
{
  std::vector<double> xyz;
  Precision precision = Precision::Float64;
  /** Where each point was seen from (x,y,z triples, one per point), when
   * the file has vp_x, vp_y and vp_z fields (pcl::PointWithViewpoint);
   * empty otherwise. */
  std::vector<double> viewpoints;
  /** A PCD file's VIEWPOINT translation (PCL's sensor_origin_), when the
   * header has a well-formed VIEWPOINT line. */
  bool has_sensor_origin = false;
  double sensor_origin[3] = {0.0, 0.0, 0.0};

  std::size_t
  size() const
  {
    return xyz.size() / 3;
  }
};

/** \brief Reads .pcd, .ply, .obj (its vertices) or .xyz/.txt (x y z per
 * line, # comments) by extension. False with a message on a missing, empty,
 * malformed or unknown file. */
bool
readPoints(const std::string& path, PointSet& points, std::string& error);

/** \brief PCD, versions 0.5 to 0.7: DATA ascii, binary or binary_compressed;
 * x, y and z fields of any PCD type (F 4/8, I and U 1/2/4/8), and vp_x,
 * vp_y, vp_z and the VIEWPOINT line when present. */
bool
parsePcd(const std::string& bytes, PointSet& points, std::string& error);

/** \brief PLY: ascii, binary_little_endian or binary_big_endian; the x, y, z
 * (and, when all three are there, vp_x, vp_y, vp_z) properties of the
 * "vertex" element, of any PLY scalar type. */
bool
parsePly(const std::string& bytes, PointSet& points, std::string& error);

/** \brief Wavefront OBJ: the "v x y z [w]" lines; everything else is ignored. */
bool
parseObj(const std::string& text, PointSet& points, std::string& error);

/** \brief Plain text: the first three numbers of each line (pcl_gamma::readXyz). */
bool
parseXyz(const std::string& text, PointSet& points, std::string& error);

} // namespace pcl_gamma_samples
