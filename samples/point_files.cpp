/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Reading a point file by extension; the text formats (.xyz, .obj). PCD and
// PLY are in read_pcd.cpp and read_ply.cpp.

#include "point_files.h"

#include "scalars.h"

#include <pcl_gamma/xyz_io.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace pcl_gamma_samples
{
std::string
lowerExtension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find_first_of("/\\", dot) != std::string::npos)
    return "";
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return e;
}

const char*
precisionName(Precision p)
{
  return p == Precision::Float32 ? "float" : "double";
}

bool
parseXyz(const std::string& text, PointSet& points, std::string& error)
{
  points = PointSet();
  return pcl_gamma::parseXyz(text.data(), text.size(), "line", points.xyz, &error);
}

bool
parseObj(const std::string& text, PointSet& points, std::string& error)
{
  points = PointSet();
  std::istringstream in(text);
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    std::istringstream fields(line);
    std::string key;
    if (!(fields >> key) || key != "v")
      continue;
    std::string token;
    for (int k = 0; k < 3; ++k) {
      double value = 0.0;
      if (!(fields >> token) || !parseScalar(token, Scalar::Float64, value)) {
        error = "line " + std::to_string(line_no) + ": a vertex needs three numbers";
        points.xyz.clear();
        return false;
      }
      points.xyz.push_back(value);
    }
  }
  return true;
}

namespace
{

/** The file in one string, parsed by \a parse. */
bool
readWhole(std::ifstream& in,
          const std::string& path,
          bool (*parse)(const std::string&, PointSet&, std::string&),
          PointSet& points,
          std::string& error)
{
  // Read whole: in one piece when the size is known (no stream copies of
  // what can be a large file), else (a pipe) through the stream buffer.
  std::string bytes;
  const std::streamoff size = in.seekg(0, std::ios::end) ? std::streamoff(in.tellg()) : -1;
  if (size >= 0 && in.seekg(0, std::ios::beg)) {
    bytes.resize(std::size_t(size));
    if (size > 0 && !in.read(&bytes[0], std::streamsize(size))) {
      error = "cannot read '" + path + "'";
      return false;
    }
  }
  else {
    in.clear();
    std::ostringstream stream;
    stream << in.rdbuf();
    if (!in && !in.eof()) {
      error = "cannot read '" + path + "'";
      return false;
    }
    bytes = stream.str();
  }
  std::string why;
  if (!parse(bytes, points, why)) {
    error = "cannot read a point cloud from '" + path + "': " + why;
    return false;
  }
  return true;
}

} // namespace

bool
readPoints(const std::string& path, PointSet& points, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open '" + path + "'";
    return false;
  }
  const std::string e = lowerExtension(path);
  bool (*parse)(const std::string&, PointSet&, std::string&) = nullptr;
  if (e == ".xyz" || e == ".txt")
    parse = parseXyz;
  else if (e == ".pcd")
    parse = parsePcd;
  else if (e == ".ply")
    parse = parsePly;
  else if (e == ".obj")
    parse = parseObj;
  else {
    error = "unknown input extension of '" + path + "' (expected .pcd, .ply, .obj or .xyz)";
    return false;
  }
  std::string why;
  if (parse == parseXyz) {
    // In blocks of lines: a text file is several times the size of its
    // points, and a program that keeps its freed heap would keep it all.
    points = PointSet();
    if (!pcl_gamma::readXyz(in, "line", points.xyz, &why)) {
      error = "cannot read a point cloud from '" + path + "': " + why;
      return false;
    }
  }
  else if (!readWhole(in, path, parse, points, error))
    return false;
  if (points.size() == 0) {
    error = "'" + path + "' has no points";
    return false;
  }
  return true;
}

} // namespace pcl_gamma_samples
