/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// PLY (Turk's polygon file format), read here rather than through
// pcl::PLYReader so that double properties stay doubles: the x, y and z
// properties of the "vertex" element, of any scalar type; elements before
// it are skipped, elements after it are not read.

#include "point_files.h"
#include "scalars.h"

#include <cctype>
#include <sstream>

namespace pcl_gamma_samples
{
namespace
{

bool
scalarNamed(const std::string& name, Scalar& s)
{
  static const struct
  {
    const char* name;
    Scalar scalar;
  } kNames[] = {{"char", Scalar::Int8},
                {"int8", Scalar::Int8},
                {"uchar", Scalar::UInt8},
                {"uint8", Scalar::UInt8},
                {"short", Scalar::Int16},
                {"int16", Scalar::Int16},
                {"ushort", Scalar::UInt16},
                {"uint16", Scalar::UInt16},
                {"int", Scalar::Int32},
                {"int32", Scalar::Int32},
                {"uint", Scalar::UInt32},
                {"uint32", Scalar::UInt32},
                {"float", Scalar::Float32},
                {"float32", Scalar::Float32},
                {"double", Scalar::Float64},
                {"float64", Scalar::Float64}};
  for (const auto& n : kNames)
    if (name == n.name) {
      s = n.scalar;
      return true;
    }
  return false;
}

struct PlyProperty
{
  std::string name;
  Scalar scalar = Scalar::Float32;
  bool list = false;
  Scalar count = Scalar::UInt8; // of a list
};

struct PlyElement
{
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct PlyHeader
{
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t start = 0; // first byte after "end_header" and its end of line
};

bool
readHeader(const std::string& bytes, PlyHeader& h, std::string& error)
{
  std::size_t pos = 0;
  bool have_format = false, first = true;
  for (;;) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) {
      error = first ? "not a PLY file" : "no end_header";
      return false;
    }
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (first) {
      if (line != "ply") {
        error = "not a PLY file (no 'ply' line)";
        return false;
      }
      first = false;
      continue;
    }
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "end_header")
      break;
    if (key.empty() || key == "comment" || key == "obj_info")
      continue;
    std::vector<std::string> v;
    for (std::string t; in >> t;)
      v.push_back(t);
    if (key == "format") {
      if (v.size() != 2 || v[1] != "1.0") {
        error = "unknown format line '" + line + "'";
        return false;
      }
      if (v[0] == "ascii")
        h.format = PlyFormat::Ascii;
      else if (v[0] == "binary_little_endian")
        h.format = PlyFormat::BinaryLittleEndian;
      else if (v[0] == "binary_big_endian")
        h.format = PlyFormat::BinaryBigEndian;
      else {
        error = "unknown format '" + v[0] + "'";
        return false;
      }
      have_format = true;
    }
    else if (key == "element") {
      double count = 0.0;
      if (v.size() != 2 || !parseScalar(v[1], Scalar::UInt32, count)) {
        error = "bad element line '" + line + "'";
        return false;
      }
      h.elements.push_back(PlyElement{v[0], static_cast<std::size_t>(count), {}});
    }
    else if (key == "property") {
      PlyProperty p;
      const bool ok = h.elements.empty() ? false
                      : v.size() == 2    ? scalarNamed(v[0], p.scalar)
                      : v.size() == 4 && v[0] == "list"
                          ? scalarNamed(v[1], p.count) && scalarNamed(v[2], p.scalar) &&
                                p.count != Scalar::Float32 && p.count != Scalar::Float64
                          : false;
      if (!ok) {
        error = "bad property line '" + line + "'";
        return false;
      }
      p.list = v.size() == 4;
      p.name = v.back();
      h.elements.back().properties.push_back(p);
    }
    else {
      error = "unknown header line '" + line + "'";
      return false;
    }
  }
  if (!have_format) {
    error = "no format line";
    return false;
  }
  h.start = pos;
  return true;
}

/** The values after the header, one at a time, in the file's encoding. */
class PlyValues
{
public:
  PlyValues(const std::string& bytes, const PlyHeader& h)
  : bytes_(bytes)
  , pos_(h.start)
  , format_(h.format)
  {}

  bool
  next(Scalar s, double& value)
  {
    if (format_ == PlyFormat::Ascii) {
      while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_])))
        ++pos_;
      const std::size_t begin = pos_;
      while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
        ++pos_;
      return pos_ > begin && parseScalar(bytes_.substr(begin, pos_ - begin), s, value);
    }
    const std::size_t n = scalarBytes(s);
    if (bytes_.size() - pos_ < n)
      return false;
    value = decodeScalar(reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_,
                         s,
                         format_ == PlyFormat::BinaryBigEndian);
    pos_ += n;
    return true;
  }

private:
  const std::string& bytes_;
  std::size_t pos_;
  PlyFormat format_;
};

} // namespace

bool
parsePly(const std::string& bytes, PointSet& points, std::string& error)
{
  points = PointSet();
  PlyHeader h;
  if (!readHeader(bytes, h, error))
    return false;
  PlyValues values(bytes, h);
  for (const PlyElement& e : h.elements) {
    int xyz[3] = {-1, -1, -1}, vp[3] = {-1, -1, -1};
    const bool vertex = e.name == "vertex";
    if (vertex) {
      for (std::size_t p = 0; p < e.properties.size(); ++p)
        for (int k = 0; k < 3; ++k) {
          const std::string axis(1, char('x' + k));
          if (!e.properties[p].list && e.properties[p].name == axis)
            xyz[k] = static_cast<int>(p);
          if (!e.properties[p].list && e.properties[p].name == "vp_" + axis)
            vp[k] = static_cast<int>(p);
        }
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
        error = "the vertex element has no x, y and z properties";
        return false;
      }
      points.precision = Precision::Float32;
      for (const int k : xyz)
        if (precisionOf(e.properties[k].scalar) == Precision::Float64)
          points.precision = Precision::Float64;
    }
    // An element without properties takes no bytes: nothing to skip.
    if (e.properties.empty())
      continue;
    const bool with_vp = vertex && vp[0] >= 0 && vp[1] >= 0 && vp[2] >= 0;
    for (std::size_t i = 0; i < e.count; ++i) {
      double p[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, 0.0};
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        double value = 0.0, count = 1.0;
        bool ok = !prop.list || (values.next(prop.count, count) && count >= 0.0);
        for (std::size_t j = 0; ok && j < static_cast<std::size_t>(count); ++j)
          ok = values.next(prop.scalar, value);
        if (!ok) {
          error = "element '" + e.name + "' " + std::to_string(i) + ": property '" + prop.name +
                  "' is missing or malformed";
          return false;
        }
        for (int c = 0; c < 3; ++c) {
          if (xyz[c] == static_cast<int>(k))
            p[c] = value;
          if (vp[c] == static_cast<int>(k))
            v[c] = value;
        }
      }
      if (vertex)
        points.xyz.insert(points.xyz.end(), p, p + 3);
      if (with_vp)
        points.viewpoints.insert(points.viewpoints.end(), v, v + 3);
    }
    if (vertex)
      return true;
  }
  error = "no vertex element";
  return false;
}

} // namespace pcl_gamma_samples
