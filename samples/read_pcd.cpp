/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// PCD (PCL's Point Cloud Data format, versions 0.5-0.7), read here rather
// than through pcl::PCDReader: PCL converts fields by type into a point type,
// so a double field read into pcl::PointXYZ comes out as zeros, and its
// reader can crash on a header it has rejected. Only x, y, z, the
// viewpoint fields vp_x, vp_y, vp_z and the VIEWPOINT line are kept.

#include "point_files.h"
#include "scalars.h"

#include <pcl/io/lzf.h>

#include <cstdint>
#include <cstring>
#include <sstream>

namespace pcl_gamma_samples
{
namespace
{

struct PcdField
{
  std::string name;
  std::size_t size = 0;  // bytes of one value
  char type = '\0';      // F, I or U
  std::size_t count = 1; // values per point
  Scalar scalar = Scalar::Float32;
  std::size_t offset = 0; // bytes from the start of a point (ascii: values)
};

bool
scalarOf(char type, std::size_t size, Scalar& s)
{
  if (type == 'F' && size == 4)
    s = Scalar::Float32;
  else if (type == 'F' && size == 8)
    s = Scalar::Float64;
  else if (type == 'I' || type == 'U') {
    const bool u = type == 'U';
    switch (size) {
    case 1:
      s = u ? Scalar::UInt8 : Scalar::Int8;
      break;
    case 2:
      s = u ? Scalar::UInt16 : Scalar::Int16;
      break;
    case 4:
      s = u ? Scalar::UInt32 : Scalar::Int32;
      break;
    case 8:
      s = u ? Scalar::UInt64 : Scalar::Int64;
      break;
    default:
      return false;
    }
  }
  else
    return false;
  return true;
}

/** The next line of \a bytes from \a pos (without its end of line). */
bool
nextLine(const std::string& bytes, std::size_t& pos, std::string& line)
{
  if (pos >= bytes.size())
    return false;
  std::size_t end = bytes.find('\n', pos);
  if (end == std::string::npos)
    end = bytes.size();
  line.assign(bytes, pos, end - pos);
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  pos = end < bytes.size() ? end + 1 : end; // never past the end: data sizes count from pos
  return true;
}

bool
parseCount(const std::string& token, std::size_t& value)
{
  double v = 0.0;
  if (!parseScalar(token, Scalar::UInt32, v))
    return false;
  value = static_cast<std::size_t>(v);
  return true;
}

struct PcdHeader
{
  std::vector<PcdField> fields;
  std::size_t width = 0, height = 1, points = 0;
  bool have_width = false, have_points = false;
  std::string data;      // ascii, binary or binary_compressed
  std::size_t start = 0; // first byte after the DATA line
  bool have_viewpoint = false;
  double viewpoint[3] = {0.0, 0.0, 0.0}; // the VIEWPOINT translation
};

bool
readHeader(const std::string& bytes, PcdHeader& h, std::string& error)
{
  std::vector<std::string> sizes, types, counts;
  std::string line;
  std::size_t pos = 0;
  while (nextLine(bytes, pos, line)) {
    std::istringstream in(line);
    std::string key;
    if (!(in >> key) || key[0] == '#')
      continue;
    std::vector<std::string> values;
    for (std::string v; in >> v;)
      values.push_back(v);
    if (key == "VERSION")
      continue;
    if (key == "VIEWPOINT") {
      // tx ty tz qw qx qy qz; a malformed line is ignored, as PCL does.
      double v[7];
      bool ok = values.size() == 7;
      for (std::size_t k = 0; ok && k < 7; ++k)
        ok = parseScalar(values[k], Scalar::Float64, v[k]);
      h.have_viewpoint = ok;
      for (int k = 0; ok && k < 3; ++k)
        h.viewpoint[k] = v[k];
      continue;
    }
    if (key == "FIELDS" || key == "COLUMNS") {
      h.fields.resize(values.size());
      for (std::size_t i = 0; i < values.size(); ++i)
        h.fields[i].name = values[i];
    }
    else if (key == "SIZE")
      sizes = values;
    else if (key == "TYPE")
      types = values;
    else if (key == "COUNT")
      counts = values;
    else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      std::size_t v = 0;
      if (values.size() != 1 || !parseCount(values[0], v)) {
        error = "bad " + key + " line";
        return false;
      }
      if (key == "WIDTH")
        h.width = v, h.have_width = true;
      else if (key == "HEIGHT")
        h.height = v;
      else
        h.points = v, h.have_points = true;
    }
    else if (key == "DATA") {
      if (values.size() != 1) {
        error = "bad DATA line";
        return false;
      }
      h.data = values[0];
      h.start = pos;
      break;
    }
    else {
      error = "unknown header line '" + key + "'";
      return false;
    }
  }
  if (h.data.empty()) {
    error = "no DATA line: not a PCD file";
    return false;
  }
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
    error = "unknown DATA '" + h.data + "'";
    return false;
  }
  const std::size_t n = h.fields.size();
  if (n == 0 || sizes.size() != n || types.size() != n || (!counts.empty() && counts.size() != n)) {
    error = "FIELDS, SIZE, TYPE and COUNT do not match";
    return false;
  }
  std::size_t offset = 0;
  for (std::size_t i = 0; i < n; ++i) {
    PcdField& f = h.fields[i];
    if (!parseCount(sizes[i], f.size) || types[i].size() != 1 ||
        !scalarOf(types[i][0], f.size, f.scalar)) {
      error = "field '" + f.name + "' has SIZE " + sizes[i] + " and TYPE " + types[i];
      return false;
    }
    f.type = types[i][0];
    if (!counts.empty() && (!parseCount(counts[i], f.count) || f.count == 0 || f.count > 65536)) {
      error = "field '" + f.name + "' has COUNT " + counts[i];
      return false;
    }
    f.offset = offset;
    offset += f.size * f.count;
  }
  // WIDTH x HEIGHT is the layout, POINTS the total: they must agree.
  if (!h.have_width && !h.have_points) {
    error = "neither WIDTH nor POINTS";
    return false;
  }
  if (h.have_width && h.height > 0 && h.width > SIZE_MAX / h.height) {
    error = "WIDTH x HEIGHT is too large";
    return false;
  }
  const std::size_t layout = h.width * h.height;
  if (!h.have_points)
    h.points = layout;
  else if (h.have_width && layout != h.points) {
    error = "WIDTH x HEIGHT is " + std::to_string(layout) + " but POINTS is " +
            std::to_string(h.points);
    return false;
  }
  return true;
}

/** The field named \a name with one value per point, or null. */
const PcdField*
findField(const PcdHeader& h, const char* name)
{
  for (const PcdField& f : h.fields)
    if (f.name == name)
      return f.count == 1 ? &f : nullptr;
  return nullptr;
}

/** Reads the three fields \a xyz of every point into \a out (3 per point). */
bool
readAscii(const std::string& bytes,
          const PcdHeader& h,
          const PcdField* const xyz[3],
          std::vector<double>& out,
          std::string& error)
{
  std::size_t values = 0;
  for (const PcdField& f : h.fields)
    values += f.count;
  std::size_t index[3];
  for (int k = 0; k < 3; ++k) {
    index[k] = 0;
    for (const PcdField& f : h.fields) {
      if (&f == xyz[k])
        break;
      index[k] += f.count;
    }
  }
  std::size_t pos = h.start;
  std::string line;
  std::vector<std::string> tokens;
  while (out.size() / 3 < h.points && nextLine(bytes, pos, line)) {
    std::istringstream in(line);
    tokens.clear();
    for (std::string t; tokens.size() <= values && in >> t;)
      tokens.push_back(t);
    if (tokens.empty())
      continue;
    const std::size_t i = out.size() / 3;
    if (tokens.size() != values) {
      error = "point " + std::to_string(i) + " has " +
              (tokens.size() > values ? "more" : std::to_string(tokens.size())) + " values, " +
              std::to_string(values) + " expected";
      return false;
    }
    for (int k = 0; k < 3; ++k) {
      double v = 0.0;
      if (!parseScalar(tokens[index[k]], xyz[k]->scalar, v)) {
        error = "point " + std::to_string(i) + ": '" + tokens[index[k]] + "' is no " +
                std::string(1, xyz[k]->type) + std::to_string(xyz[k]->size) + " value";
        return false;
      }
      out.push_back(v);
    }
  }
  if (out.size() / 3 != h.points) {
    error = "the header says " + std::to_string(h.points) + " points, the data has " +
            std::to_string(out.size() / 3);
    return false;
  }
  return true;
}

std::size_t
pointBytes(const PcdHeader& h)
{
  const PcdField& last = h.fields.back();
  return last.offset + last.size * last.count;
}

bool
readBinary(const std::string& bytes,
           const PcdHeader& h,
           const PcdField* const xyz[3],
           std::vector<double>& out,
           std::string& error)
{
  const std::size_t stride = pointBytes(h), available = bytes.size() - h.start;
  if (h.points > available / stride) {
    error = "the header says " + std::to_string(h.points) + " points of " + std::to_string(stride) +
            " bytes, the data has " + std::to_string(available) + " bytes";
    return false;
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + h.start;
  out.resize(3 * h.points);
  for (std::size_t i = 0; i < h.points; ++i)
    for (int k = 0; k < 3; ++k)
      out[3 * i + k] = decodeScalar(data + i * stride + xyz[k]->offset, xyz[k]->scalar, false);
  return true;
}

/** binary_compressed: two 32-bit sizes, then LZF data that unpacks to the
 * fields one after the other, each for all points (structure of arrays). */
bool
readCompressed(const std::string& bytes,
               const PcdHeader& h,
               const PcdField* const xyz[3],
               std::vector<double>& out,
               std::string& error)
{
  const std::size_t available = bytes.size() - h.start;
  std::uint32_t packed = 0, unpacked = 0;
  if (available < 8) {
    error = "binary_compressed data has no sizes";
    return false;
  }
  std::memcpy(&packed, bytes.data() + h.start, 4);
  std::memcpy(&unpacked, bytes.data() + h.start + 4, 4);
  const std::size_t stride = pointBytes(h);
  // LZF turns 3 bytes into at most 264, so a larger claim is false (and
  // would be allocated before the data proves it wrong).
  if (packed > available - 8 || h.points > UINT32_MAX / stride || unpacked != h.points * stride ||
      unpacked / 88 > packed) {
    error = "binary_compressed sizes do not match the header";
    return false;
  }
  if (h.points == 0)
    return true;
  std::vector<unsigned char> data(unpacked);
  if (pcl::lzfDecompress(bytes.data() + h.start + 8, packed, data.data(), unpacked) != unpacked) {
    error = "binary_compressed data does not decompress";
    return false;
  }
  out.resize(3 * h.points);
  for (int k = 0; k < 3; ++k) {
    const unsigned char* column = data.data() + h.points * xyz[k]->offset;
    for (std::size_t i = 0; i < h.points; ++i)
      out[3 * i + k] = decodeScalar(column + i * xyz[k]->size, xyz[k]->scalar, false);
  }
  return true;
}

} // namespace

bool
parsePcd(const std::string& bytes, PointSet& points, std::string& error)
{
  points = PointSet();
  PcdHeader h;
  if (!readHeader(bytes, h, error))
    return false;
  const PcdField* const xyz[3] = {findField(h, "x"), findField(h, "y"), findField(h, "z")};
  if (!xyz[0] || !xyz[1] || !xyz[2]) {
    error = "no x, y and z fields (one value each)";
    return false;
  }
  if (pointBytes(h) > (std::size_t(1) << 24)) {
    error = "a point of " + std::to_string(pointBytes(h)) + " bytes is too large";
    return false;
  }
  points.precision = Precision::Float32;
  for (const PcdField* f : xyz)
    if (precisionOf(f->scalar) == Precision::Float64)
      points.precision = Precision::Float64;
  points.has_sensor_origin = h.have_viewpoint;
  for (int k = 0; k < 3; ++k)
    points.sensor_origin[k] = h.viewpoint[k];
  auto read = [&](const PcdField* const fields[3], std::vector<double>& out) {
    if (h.data == "ascii")
      return readAscii(bytes, h, fields, out, error);
    if (h.data == "binary")
      return readBinary(bytes, h, fields, out, error);
    return readCompressed(bytes, h, fields, out, error);
  };
  if (!read(xyz, points.xyz))
    return false;
  const PcdField* const vp[3] = {findField(h, "vp_x"), findField(h, "vp_y"), findField(h, "vp_z")};
  return !(vp[0] && vp[1] && vp[2]) || read(vp, points.viewpoints);
}

} // namespace pcl_gamma_samples
