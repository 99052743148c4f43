/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The point readers and mesh writers of samples/ on their own: every
// coordinate must come back as the same double (or float), bit for bit.
// PCL's writers make the binary inputs and PCL's readers are the reference
// for float files, so the readers are checked against code that is not
// theirs; the mesh files are parsed here by hand, not by our readers.

#include "mesh_files.h"
#include "point_files.h"

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace
{

using pcl_gamma_samples::PointSet;
using pcl_gamma_samples::Precision;
using Parser = bool (*)(const std::string&, PointSet&, std::string&);
using pcl_gamma_samples::parseObj;
using pcl_gamma_samples::parsePcd;
using pcl_gamma_samples::parsePly;
using pcl_gamma_samples::parseXyz;

const std::string kData = PCL_GAMMA_TEST_DATA_DIR;
const std::string kShared = PCL_GAMMA_SHARED_DATA_DIR;

// Numbers that 5 or 15 digits, a float, or a reader that flushes
// subnormals or drops the sign of zero would change (kDoubles: these tokens
// read by strtod, kFloats: by strtof).
const char* const kDoubleText = "512351.03332000002 4123462.4751700001 1e-300 -0.0 0.1 "
                                "0.33333333333333331 4.9e-324 -1.7976931348623157e308 7";
const char* const kFloatText =
    "0.1 -0 1e-40 3.40282347e38 512351.03 -4123462.5 0.333333343 7 -2e-20";

std::vector<double>
numbers(const char* text, bool as_float = false)
{
  std::vector<double> v;
  for (char* end = nullptr; *text != '\0'; text = end)
    v.push_back(as_float ? double(std::strtof(text, &end)) : std::strtod(text, &end));
  return v;
}

const std::vector<double> kDoubles = numbers(kDoubleText);
const std::vector<double> kFloats = numbers(kFloatText, true); // floats, widened

// ---------------------------------------------------------------- helpers

/** A file name of this test process alone (CTest runs tests in parallel);
 * the files go when the process ends. */
std::string
tmp(const std::string& name)
{
  static struct Files
  {
    std::set<std::string> paths;
    ~Files()
    {
      for (const std::string& p : paths)
        std::remove(p.c_str());
    }
  } files;
  const std::string path = std::string(::testing::TempDir()) + "pcl_gamma_point_files_" +
                           std::to_string(getpid()) + "_" + name;
  files.paths.insert(path);
  return path;
}

std::string
slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string
replaced(std::string s, const std::string& from, const std::string& to)
{
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

template <typename PointT>
std::vector<double>
xyzOf(const pcl::PointCloud<PointT>& cloud)
{
  std::vector<double> xyz;
  for (const PointT& p : cloud)
    xyz.insert(xyz.end(), {double(p.x), double(p.y), double(p.z)});
  return xyz;
}

/** Equal bit for bit (== would take -0.0 for 0.0 and fail on NaN). */
::testing::AssertionResult
sameBits(const std::vector<double>& got, const std::vector<double>& want)
{
  if (got.size() != want.size())
    return ::testing::AssertionFailure() << got.size() << " values, " << want.size() << " expected";
  for (std::size_t i = 0; i < got.size(); ++i)
    if (std::memcmp(&got[i], &want[i], sizeof(double)) != 0)
      return ::testing::AssertionFailure() << std::setprecision(17) << "value " << i << " is "
                                           << got[i] << ", " << want[i] << " expected";
  return ::testing::AssertionSuccess();
}

/** The points \a parse reads from \a bytes (a failure is reported). */
PointSet
parsed(Parser parse, const std::string& bytes)
{
  PointSet points;
  std::string error;
  EXPECT_TRUE(parse(bytes, points, error)) << error;
  return points;
}

/** \a parse refuses \a bytes and says why. */
::testing::AssertionResult
rejects(Parser parse, const std::string& bytes)
{
  PointSet points;
  std::string error;
  if (parse(bytes, points, error))
    return ::testing::AssertionFailure() << "accepted, with " << points.size() << " points";
  if (error.empty())
    return ::testing::AssertionFailure() << "refused without a message";
  return ::testing::AssertionSuccess();
}

std::string
randomBytes(std::size_t n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string s(n, '\0');
  for (char& c : s)
    c = static_cast<char>(byte(gen));
  return s;
}

/** The bytes of \a v in little- or big-endian order, whatever the host's. */
template <typename T>
std::string
bytesOf(T v, bool big_endian = false)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  const std::uint16_t probe = 1;
  const bool host_big = *reinterpret_cast<const char*>(&probe) == 0;
  if (big_endian != host_big)
    std::reverse(b, b + sizeof(T));
  return std::string(b, sizeof(T));
}

// PCL clouds of any fields, and PCL's PCD writer.

/** The types of PCD fields: store() writes \a v as the one of them whose
 * PCL type number is \a type. */
template <typename... T>
struct Types
{
  static void
  store(std::uint8_t type, double v, std::uint8_t* p)
  {
    const auto copy = [p](auto t) { std::memcpy(p, &t, sizeof t); };
    ((type == pcl::traits::asEnum_v<T> ? copy(static_cast<T>(v)) : void()), ...);
  }
};
using FieldTypes =
    Types<int8_t, uint8_t, int16_t, uint16_t, int32_t, uint32_t, int64_t, uint64_t, float, double>;

struct Field
{
  const char* name;
  std::uint8_t type;
  std::uint32_t count;
};

const std::vector<Field> kDoubleXyz = {{"x", pcl::PCLPointField::FLOAT64, 1},
                                       {"y", pcl::PCLPointField::FLOAT64, 1},
                                       {"z", pcl::PCLPointField::FLOAT64, 1}};

/** A cloud of \a fields in that order: x, y and z hold \a xyz, the others
 * small fillers. */
pcl::PCLPointCloud2
makeCloud(const std::vector<Field>& fields, const std::vector<double>& xyz)
{
  pcl::PCLPointCloud2 c;
  for (const Field& f : fields) {
    c.fields.push_back({f.name, c.point_step, f.type, f.count});
    c.point_step += f.count * static_cast<std::uint32_t>(pcl::getFieldSize(f.type));
  }
  c.width = static_cast<std::uint32_t>(xyz.size() / 3);
  c.height = 1;
  c.row_step = c.point_step * c.width;
  c.data.resize(c.row_step);
  for (std::size_t i = 0; i < c.width; ++i)
    for (const pcl::PCLPointField& f : c.fields) {
      const int k = f.name == "x" ? 0 : f.name == "y" ? 1 : f.name == "z" ? 2 : -1;
      const std::size_t size = pcl::getFieldSize(f.datatype);
      for (std::size_t j = 0; j < f.count; ++j)
        FieldTypes::store(f.datatype,
                          k >= 0 ? xyz[3 * i + k] : double((i + j) % 100),
                          &c.data[i * c.point_step + f.offset + j * size]);
    }
  return c;
}

// The three DATA encodings of a PCD file.
const char* const kAllData[] = {"ascii", "binary", "binary_compressed"};

/** Writes \a cloud to \a path with PCL's PCDWriter (ascii: 17 digits); the
 * file's bytes. */
template <typename Cloud>
std::string
pclPcd(const Cloud& cloud, const std::string& data, const std::string& path = tmp("pcl.pcd"))
{
  pcl::PCDWriter w;
  std::remove(path.c_str()); // PCL does not truncate a file it writes over
  int rc = 0;
  if (data != "ascii")
    rc = data == "binary" ? w.writeBinary(path, cloud) : w.writeBinaryCompressed(path, cloud);
  else if constexpr (std::is_same_v<Cloud, pcl::PCLPointCloud2>)
    rc = w.writeASCII(path, cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(), 17);
  else
    rc = w.writeASCII(path, cloud, 17);
  EXPECT_EQ(rc, 0) << data;
  return slurp(path);
}

/** readPoints(\a path) equals pcl::io::loadPCDFile<pcl::PointXYZ>(\a path). */
void
expectSameAsPcl(const std::string& path)
{
  PointSet p;
  std::string error;
  ASSERT_TRUE(pcl_gamma_samples::readPoints(path, p, error)) << error;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  EXPECT_EQ(p.precision, Precision::Float32);
  EXPECT_TRUE(sameBits(p.xyz, xyzOf(cloud)));
}

// A valid ascii PCD for the malformed-header cases to change one line of.
const std::string kPcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                         "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                         "1 2 3\n4 5 6\n";

// ------------------------------------------------------ PCD double fields

TEST(PcdReader, DoubleFieldsKeepTheirBits)
{
  for (const std::string d : kAllData) {
    SCOPED_TRACE(d);
    const std::string bytes = pclPcd(makeCloud(kDoubleXyz, kDoubles), d);
    ASSERT_NE(bytes.find("SIZE 8 8 8\nTYPE F F F"), std::string::npos) << bytes.substr(0, 200);
    const PointSet p = parsed(parsePcd, bytes);
    EXPECT_TRUE(sameBits(p.xyz, kDoubles));
    EXPECT_EQ(p.precision, Precision::Float64);
  }
}

// ---------------------------------------------------- PCD viewpoints (issue 11)

// pcl::PointWithViewpoint clouds written by PCL, and the same fields as
// doubles (as other tools write them): the viewpoints come out per point,
// and VIEWPOINT as the sensor origin.
TEST(PcdReader, ViewpointFieldsAndLine)
{
  pcl::PointCloud<pcl::PointWithViewpoint> cloud;
  for (int i = 0; i < 5; ++i) {
    pcl::PointWithViewpoint p;
    p.x = 0.1f * float(i), p.y = 1.0f, p.z = -2.0f;
    p.vp_x = 10.0f + float(i), p.vp_y = 0.5f, p.vp_z = 3.0f;
    cloud.push_back(p);
  }
  cloud.sensor_origin_ = Eigen::Vector4f(4.0f, 5.0f, 6.0f, 0.0f);
  for (const std::string d : kAllData) {
    SCOPED_TRACE(d);
    const PointSet p = parsed(parsePcd, pclPcd(cloud, d));
    ASSERT_EQ(p.size(), 5u);
    ASSERT_EQ(p.viewpoints.size(), 15u);
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(p.viewpoints[3 * i], double(cloud[i].vp_x));
      EXPECT_EQ(p.viewpoints[3 * i + 1], 0.5);
      EXPECT_EQ(p.viewpoints[3 * i + 2], 3.0);
    }
    EXPECT_TRUE(p.has_sensor_origin);
    EXPECT_EQ(p.sensor_origin[0], 4.0);
    EXPECT_EQ(p.sensor_origin[2], 6.0);
  }
  const std::vector<Field> doubles = {{"x", pcl::PCLPointField::FLOAT64, 1},
                                      {"y", pcl::PCLPointField::FLOAT64, 1},
                                      {"z", pcl::PCLPointField::FLOAT64, 1},
                                      {"vp_x", pcl::PCLPointField::FLOAT64, 1},
                                      {"vp_y", pcl::PCLPointField::FLOAT64, 1},
                                      {"vp_z", pcl::PCLPointField::FLOAT64, 1}};
  const PointSet q = parsed(parsePcd, pclPcd(makeCloud(doubles, kDoubles), "binary"));
  EXPECT_TRUE(sameBits(q.xyz, kDoubles));
  ASSERT_EQ(q.viewpoints.size(), q.xyz.size());
  EXPECT_EQ(q.viewpoints[0], 0.0); // makeCloud's filler: (i + j) % 100
  EXPECT_EQ(q.viewpoints[3], 1.0);
  // No viewpoint fields, no VIEWPOINT line: neither is claimed.
  const PointSet r = parsed(parsePcd,
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                            "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_TRUE(r.viewpoints.empty());
  EXPECT_FALSE(r.has_sensor_origin);
}

TEST(PlyReader, ViewpointProperties)
{
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                          "property float y\nproperty float z\nproperty double vp_x\n"
                          "property double vp_y\nproperty double vp_z\nend_header\n"
                          "1 2 3 0.1 0.2 0.3\n4 5 6 7 8 9\n";
  const PointSet p = parsed(parsePly, ply);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.viewpoints, (std::vector<double>{0.1, 0.2, 0.3, 7, 8, 9}));
}

// ------------------------------------------------------- PCD float fields

TEST(PcdReader, AsciiFloatsMatchPcl)
{
  expectSameAsPcl(kData + "/bunny.pcd");
}

TEST(PcdReader, BinaryFloatsMatchPcl)
{
  expectSameAsPcl(kData + "/curve_close.pcd");
}

TEST(PcdReader, CompressedFloatsMatchPcl)
{
  pcl::PointCloud<pcl::PointXYZ> bunny;
  ASSERT_EQ(pcl::io::loadPCDFile(kData + "/bunny.pcd", bunny), 0);
  const std::string path = tmp("bunny_compressed.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path, bunny), 0);
  expectSameAsPcl(path);
  EXPECT_TRUE(sameBits(parsed(parsePcd, slurp(path)).xyz, xyzOf(bunny)));
}

TEST(PcdReader, PointXYZRGBNormalFieldsAreSkipped)
{
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  for (std::size_t i = 0; i + 2 < kFloats.size(); i += 3) {
    pcl::PointXYZRGBNormal p;
    p.x = float(kFloats[i]), p.y = float(kFloats[i + 1]), p.z = float(kFloats[i + 2]);
    p.r = 10, p.g = 20, p.b = 30;
    p.normal_x = 0.6f, p.normal_y = 0.8f, p.normal_z = 0.0f, p.curvature = 0.25f;
    cloud.push_back(p);
  }
  for (const std::string d : kAllData) {
    SCOPED_TRACE(d);
    const std::string path = tmp("rgb_normal.pcd");
    const std::string bytes = pclPcd(cloud, d, path); // "_" fields for the padding
    ASSERT_NE(bytes.find("FIELDS x y z rgb normal_x"), std::string::npos);
    expectSameAsPcl(path);
    EXPECT_TRUE(sameBits(parsed(parsePcd, bytes).xyz, kFloats));
  }
}

TEST(PcdReader, CountedAndReorderedFieldsAreSkipped)
{
  // A 33-value histogram before the coordinates, which come as z, y, x.
  const std::vector<Field> fields = {{"fpfh", pcl::PCLPointField::FLOAT32, 33},
                                     {"z", pcl::PCLPointField::FLOAT32, 1},
                                     {"rgb", pcl::PCLPointField::UINT32, 1},
                                     {"y", pcl::PCLPointField::FLOAT32, 1},
                                     {"intensity", pcl::PCLPointField::FLOAT64, 1},
                                     {"x", pcl::PCLPointField::FLOAT32, 1},
                                     {"label", pcl::PCLPointField::UINT16, 2}};
  for (const std::string d : kAllData) {
    SCOPED_TRACE(d);
    const std::string path = tmp("fields.pcd");
    const std::string bytes = pclPcd(makeCloud(fields, kFloats), d, path);
    ASSERT_NE(bytes.find("FIELDS fpfh z rgb y intensity x label"), std::string::npos);
    expectSameAsPcl(path);
    EXPECT_TRUE(sameBits(parsed(parsePcd, bytes).xyz, kFloats));
  }
}

TEST(PcdReader, IntegerFieldsAreExact)
{
  // Each type's extremes (64 bits: the largest doubles below 2^63 and 2^64).
  const struct
  {
    std::uint8_t type;
    std::vector<double> xyz;
    Precision precision;
  } cases[] = {
      {pcl::PCLPointField::INT8, {-128, 127, 0}, Precision::Float32},
      {pcl::PCLPointField::UINT8, {0, 255, 1}, Precision::Float32},
      {pcl::PCLPointField::INT16, {-32768, 32767, -1}, Precision::Float32},
      {pcl::PCLPointField::UINT16, {0, 65535, 2}, Precision::Float32},
      {pcl::PCLPointField::INT32, {-2147483648.0, 2147483647, -3}, Precision::Float64},
      {pcl::PCLPointField::UINT32, {0, 4294967295.0, 16777217}, Precision::Float64},
      {pcl::PCLPointField::INT64,
       {-9223372036854775808.0, 9223372036854774784.0, -5},
       Precision::Float64},
      {pcl::PCLPointField::UINT64, {0, 18446744073709549568.0, 3}, Precision::Float64},
  };
  for (const auto& c : cases)
    for (const std::string d : kAllData) {
      SCOPED_TRACE(d + " type " + std::to_string(c.type));
      const std::vector<Field> fields = {{"x", c.type, 1}, {"y", c.type, 1}, {"z", c.type, 1}};
      std::vector<double> xyz; // 4 points: PCL fails to compress 3 bytes
      for (int i = 0; i < 4; ++i)
        xyz.insert(xyz.end(), c.xyz.begin(), c.xyz.end());
      const PointSet p = parsed(parsePcd, pclPcd(makeCloud(fields, xyz), d));
      EXPECT_TRUE(sameBits(p.xyz, xyz));
      EXPECT_EQ(p.precision, c.precision);
    }
}

// -------------------------------------------------------------------- PLY

/** A PLY value in the file's encoding: text, or bytes in its byte order. */
template <typename T>
std::string
plyValue(const std::string& format, T v)
{
  if (format != "ascii")
    return bytesOf(v, format == "binary_big_endian");
  std::ostringstream s;
  s << std::setprecision(17) << +v << ' '; // + prints a char as a number
  return s.str();
}

/** A PLY of \a xyz with a face element (lists) before the vertices, and
 * vertex properties around and between x, y and z, one of them a list. */
template <typename T>
std::string
samplePly(const std::string& format, const std::vector<T>& xyz)
{
  const std::string t = std::is_same_v<T, double> ? "double" : "float";
  std::string s = "ply\nformat " + format + " 1.0\ncomment faces first\nelement face 2\n" +
                  "property list uchar int vertex_indices\nelement vertex " +
                  std::to_string(xyz.size() / 3) + "\nproperty " + t +
                  " nx\nproperty uchar red\nproperty " + t +
                  " z\nproperty list uchar float extra\nproperty " + t +
                  " x\nproperty short intensity\nproperty " + t + " y\nend_header\n";
  const auto add = [&](auto... v) { ((s += plyValue(format, v)), ...); };
  const std::string row = format == "ascii" ? "\n" : "";
  add(std::uint8_t(3), 0, 1, 2);
  s += row;
  add(std::uint8_t(5), 2, 1, 0, 1, 2);
  s += row;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    add(T(9.5), std::uint8_t(200), xyz[i + 2], std::uint8_t(2), 1.5f, -2.5f, xyz[i]);
    add(std::int16_t(-7), xyz[i + 1]);
    s += row;
  }
  return s;
}

TEST(PlyReader, VerticesKeepTheirBits)
{
  const std::vector<float> floats(kFloats.begin(), kFloats.end());
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    const PointSet d = parsed(parsePly, samplePly(format, kDoubles));
    EXPECT_TRUE(sameBits(d.xyz, kDoubles));
    EXPECT_EQ(d.precision, Precision::Float64);
    const PointSet f = parsed(parsePly, samplePly(format, floats));
    EXPECT_TRUE(sameBits(f.xyz, kFloats));
    EXPECT_EQ(f.precision, Precision::Float32);
  }
}

TEST(PlyReader, PclBinaryFloatsReadBack)
{
  pcl::PointCloud<pcl::PointXYZ> bunny;
  ASSERT_EQ(pcl::io::loadPCDFile(kData + "/bunny.pcd", bunny), 0);
  const std::string path = tmp("bunny.ply");
  ASSERT_EQ(pcl::io::savePLYFileBinary(path, bunny), 0);
  PointSet p;
  std::string error;
  ASSERT_TRUE(pcl_gamma_samples::readPoints(path, p, error)) << error;
  EXPECT_TRUE(sameBits(p.xyz, xyzOf(bunny)));
  EXPECT_EQ(p.precision, Precision::Float32);
}

TEST(PlyReader, Bun000MatchesPcl)
{
  const std::string path = kShared + "/bun000.ply";
  if (!std::ifstream(path).good())
    GTEST_SKIP() << path << " is not there";
  PointSet p;
  std::string error;
  ASSERT_TRUE(pcl_gamma_samples::readPoints(path, p, error)) << error;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ASSERT_EQ(pcl::io::loadPLYFile(path, cloud), 0);
  // PCL puts the vertices into the file's 512 x 400 range grid, NaN where
  // a cell has none; its finite points are the vertices in file order.
  std::vector<double> finite = xyzOf(cloud);
  finite.erase(std::remove_if(finite.begin(), finite.end(), [](double v) { return std::isnan(v); }),
               finite.end());
  EXPECT_EQ(p.size(), 40256u);
  EXPECT_TRUE(sameBits(p.xyz, finite));
}

// -------------------------------------------------------------------- OBJ

TEST(ObjReader, ReadsVLinesOnly)
{
  const std::string text = "# comment\nmtllib x.mtl\nv 0.1 -2 3e-5\nvn 0 0 1\nvt 0.5 0.5\n"
                           "v 512351.03332000002 4123462.4751700001 -0.0 1.0\nf 1 2 1\n";
  const PointSet p = parsed(parseObj, text);
  EXPECT_TRUE(sameBits(p.xyz, {0.1, -2.0, 3e-5, 512351.03332000002, 4123462.4751700001, -0.0}));
}

TEST(ObjReader, MalformedVertexIsAnError)
{
  EXPECT_TRUE(rejects(parseObj, "v 1 2 3\nv 1 2\n"));
  EXPECT_TRUE(rejects(parseObj, "v 1 2 x\n"));
  EXPECT_TRUE(rejects(parseObj, "v 1 2 3y\n"));
}

TEST(ObjReader, SpotMatchesItsXyzCopy)
{
  const std::string path = kShared + "/spot.obj";
  if (!std::ifstream(path).good() || !std::ifstream(path + ".xyz").good())
    GTEST_SKIP() << path << " is not there";
  PointSet p;
  std::string error;
  ASSERT_TRUE(pcl_gamma_samples::readPoints(path, p, error)) << error;
  ASSERT_EQ(p.size(), 2930u);
  std::ifstream xyz(path + ".xyz");
  std::string line;
  ASSERT_TRUE(std::getline(xyz, line));
  char* s = &line[0];
  std::vector<double> first;
  for (int k = 0; k < 3; ++k)
    first.push_back(std::strtod(s, &s));
  EXPECT_TRUE(sameBits({p.xyz.begin(), p.xyz.begin() + 3}, first));
}

// ------------------------------------------------------------------- .xyz

TEST(XyzReader, ExtremeFiniteValuesAreKept)
{
  const PointSet p = parsed(parseXyz, "1e308 4.9e-324 -1e308\n");
  EXPECT_TRUE(sameBits(p.xyz, {1e308, 4.9e-324, -1e308}));
  EXPECT_NE(p.xyz.at(1), 0.0); // the smallest subnormal, not flushed to zero
}

TEST(XyzReader, NanIsReadAsNan)
{
  const PointSet p = parsed(parseXyz, "nan 1 2\n3 4 5\n");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(std::isnan(p.xyz[0]));
}

TEST(XyzReader, OverflowIsAnError)
{
  EXPECT_TRUE(rejects(parseXyz, "1 2 3\n1e400 0 0\n"));
}

TEST(ReadPoints, EmptyMissingOrUnknownFilesAreErrors)
{
  std::ofstream(tmp("empty.xyz")).flush(); // parseXyz takes it: no points
  for (const std::string& path : {tmp("empty.xyz"), tmp("missing.xyz"), kData + "/README.md"}) {
    PointSet p;
    std::string error;
    EXPECT_FALSE(pcl_gamma_samples::readPoints(path, p, error)) << path;
    EXPECT_NE(error, "") << path;
  }
}

// ------------------------------------------------------- malformed input

/** A PCD header of \a n points of double x y z, ending in "DATA \a data" and \a end. */
std::string
doublePcdHeader(std::size_t n, const std::string& data, const std::string& end = "\n")
{
  const std::string count = std::to_string(n);
  return "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + count +
         "\nHEIGHT 1\nPOINTS " + count + "\nDATA " + data + end;
}

// An element before the vertices with a list of a signed count type.
const std::string kCharList = "element face 1\nproperty list char int i\n";

std::string
floatPly(const std::string& format, const std::string& count, const std::string& before = "")
{
  return "ply\nformat " + format + " 1.0\n" + before + "element vertex " + count +
         "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
}

/** Where the data of \a pcd, a PCL-written file of kDoubles, ends: PCL
 * pads a binary file with zeros to whole pages. */
std::size_t
dataEnd(const std::string& pcd)
{
  const std::size_t start = pcd.find('\n', pcd.find("\nDATA ") + 1) + 1;
  if (pcd.find("\nDATA binary_compressed\n") == std::string::npos)
    return start + 8 * kDoubles.size();
  std::uint32_t packed = 0;
  std::memcpy(&packed, &pcd[start], 4);
  return start + 8 + packed;
}

TEST(MalformedInput, IsAnErrorWithAMessage)
{
  const std::string packed = pclPcd(makeCloud(kDoubleXyz, kDoubles), "binary_compressed");
  const struct
  {
    const char* name;
    Parser parse;
    std::string bytes;
  } cases[] = {
      {"pcd empty", parsePcd, ""},
      {"pcd random bytes", parsePcd, randomBytes(4096, 1)},
      {"pcd POINTS is not WIDTH x HEIGHT", parsePcd, replaced(kPcd, "POINTS 2", "POINTS 3")},
      {"pcd fewer points than the header",
       parsePcd,
       replaced(replaced(kPcd, "WIDTH 2", "WIDTH 3"), "POINTS 2", "POINTS 3")},
      {"pcd short line", parsePcd, replaced(kPcd, "4 5 6", "4 5")},
      {"pcd no z", parsePcd, replaced(kPcd, "FIELDS x y z", "FIELDS x y w")},
      {"pcd unknown DATA", parsePcd, replaced(kPcd, "DATA ascii", "DATA binary_lzf")},
      {"pcd TYPE F SIZE 2", parsePcd, replaced(kPcd, "SIZE 4 4 4", "SIZE 4 2 4")},
      {"pcd 1.2 GB said to unpack from 16 bytes",
       parsePcd,
       doublePcdHeader(50000000, "binary_compressed") + bytesOf(std::uint32_t(16)) +
           bytesOf(std::uint32_t(1200000000)) + std::string(16, '\0')},
      {"pcd unpacked size corrupted",
       parsePcd,
       std::string(packed).replace(
           packed.find("DATA binary_compressed\n") + 27, 4, bytesOf(~std::uint32_t(0)))},
      {"ply empty", parsePly, ""},
      {"ply random bytes", parsePly, randomBytes(4096, 2)},
      {"ply no z", parsePly, replaced(floatPly("ascii", "1"), "float z", "float w") + "1 2 3\n"},
      // Were -1 taken for 0, the vertex would follow.
      {"ply negative list count",
       parsePly,
       floatPly("binary_little_endian", "1", kCharList) + bytesOf(std::int8_t(-1)) + bytesOf(1.0f) +
           bytesOf(2.0f) + bytesOf(3.0f)},
      {"ply negative list count, ascii",
       parsePly,
       floatPly("ascii", "1", kCharList) + "-1\n1 2 3\n"},
      {"ply 4e9 vertices in 10 bytes",
       parsePly,
       floatPly("binary_little_endian", "4000000000") + std::string(10, '\0')},
      {"ply no end_header", parsePly, "ply\nformat ascii 1.0\nelement vertex 0\n"},
  };
  for (const auto& c : cases)
    EXPECT_TRUE(rejects(c.parse, c.bytes)) << c.name;
}

TEST(MalformedInput, PcdDataLineAtTheEndOfTheFileIsNoData)
{
  // "DATA binary" with no end of line: there are no bytes after the header,
  // so one point cannot be there (the reader must not read past the end).
  EXPECT_TRUE(rejects(parsePcd, doublePcdHeader(1, "binary", "")));
  EXPECT_TRUE(rejects(parsePcd, doublePcdHeader(1, "binary_compressed", "")));
  EXPECT_TRUE(rejects(parsePcd, doublePcdHeader(1, "ascii", "")));
}

TEST(MalformedInput, TheUnchangedInputsAreAccepted)
{
  // So that each case above fails for what it changed.
  EXPECT_EQ(parsed(parsePcd, kPcd).size(), 2u);
  EXPECT_EQ(parsed(parsePly, floatPly("ascii", "1") + "1 2 3\n").size(), 1u);
  EXPECT_EQ(parsed(parsePly, floatPly("ascii", "1", kCharList) + "0\n1 2 3\n").size(), 1u);
}

TEST(MalformedInput, EveryTruncatedBinaryFileIsAnError)
{
  const std::string ply = samplePly("binary_big_endian", kDoubles);
  for (std::size_t n = 0; n < ply.size(); ++n)
    ASSERT_TRUE(rejects(parsePly, ply.substr(0, n))) << n << " of " << ply.size() << " bytes";
  for (const std::string d : {"binary", "binary_compressed"}) {
    const std::string pcd = pclPcd(makeCloud(kDoubleXyz, kDoubles), d);
    for (std::size_t n = pcd.find('\n', pcd.find("\nDATA ") + 1) + 1; n < dataEnd(pcd); ++n)
      ASSERT_TRUE(rejects(parsePcd, pcd.substr(0, n))) << d << ", " << n << " bytes";
  }
}

// ---------------------------------------------------------------- writers

using pcl_gamma_samples::MeshData;
using pcl_gamma_samples::MeshFormat;

MeshData
sampleMesh(Precision precision)
{
  MeshData m;
  m.precision = precision;
  m.xyz = precision == Precision::Float64 ? kDoubles : kFloats;
  m.triangles = {{0, 1, 2}, {2, 1, 0}};
  return m;
}

std::string
written(MeshFormat format, const MeshData& m, bool ply_ascii = false)
{
  std::ostringstream out;
  pcl_gamma_samples::MeshWriteOptions options;
  options.ply_ascii = ply_ascii;
  EXPECT_TRUE(pcl_gamma_samples::writeMesh(out, format, m, options));
  return out.str();
}

/** Digits of a number's significand, leading zeros not counted. */
int
significantDigits(const std::string& token)
{
  int n = 0;
  for (const char c : token.substr(0, token.find_first_of("eE")))
    if (std::isdigit(static_cast<unsigned char>(c)) && (n > 0 || c != '0'))
      ++n;
  return n;
}

/** \a tokens, the numbers of \a m in a text file, read back bit for bit
 * (\a as_float: with strtof, else strtod), with at most max_digits10 digits
 * (9, 17) and no more than needed (mesh_files.h: the shortest decimal). */
void
expectExactText(const std::vector<std::string>& tokens, const MeshData& m, bool as_float)
{
  const auto read = [as_float](const char* t) {
    return as_float ? double(std::strtof(t, nullptr)) : std::strtod(t, nullptr);
  };
  std::vector<double> back;
  for (const std::string& t : tokens)
    back.push_back(read(t.c_str()));
  EXPECT_TRUE(sameBits(back, m.xyz));
  ASSERT_EQ(tokens.size(), m.xyz.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const int digits = significantDigits(tokens[i]);
    EXPECT_LE(digits, as_float ? 9 : 17) << tokens[i];
    std::ostringstream fewer; // %.(digits-1)g
    fewer << std::setprecision(digits - 1) << m.xyz[i];
    if (digits > 1) {
      EXPECT_NE(read(fewer.str().c_str()), m.xyz[i]) << tokens[i] << " could be " << fewer.str();
    }
  }
}

const Precision kBothPrecisions[] = {Precision::Float64, Precision::Float32};

TEST(MeshWriter, ObjNumbersReadBackExactly)
{
  for (const Precision precision : kBothPrecisions) {
    SCOPED_TRACE(pcl_gamma_samples::precisionName(precision));
    const MeshData m = sampleMesh(precision);
    std::istringstream in(written(MeshFormat::Obj, m));
    std::vector<std::string> tokens, faces;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("f ", 0) == 0)
        faces.push_back(line);
      std::istringstream fields(line);
      std::string key;
      fields >> key;
      for (std::string t; key == "v" && fields >> t;)
        tokens.push_back(t);
    }
    expectExactText(tokens, m, false); // OBJ has no types: a float as the double it is
    EXPECT_EQ(faces, (std::vector<std::string>{"f 1 2 3", "f 3 2 1"})); // 1-based
  }
}

TEST(MeshWriter, VtkNumbersReadBackExactly)
{
  for (const Precision precision : kBothPrecisions) {
    const char* type = pcl_gamma_samples::precisionName(precision);
    SCOPED_TRACE(type);
    const MeshData m = sampleMesh(precision);
    const std::string text = written(MeshFormat::Vtk, m);
    const std::string points = "POINTS 3 " + std::string(type) + "\n";
    const std::size_t begin = text.find(points), end = text.find("POLYGONS");
    ASSERT_NE(begin, std::string::npos) << text;
    ASSERT_NE(end, std::string::npos) << text;
    std::istringstream in(text.substr(begin + points.size(), end - begin - points.size()));
    std::vector<std::string> tokens;
    for (std::string t; in >> t;)
      tokens.push_back(t);
    expectExactText(tokens, m, precision == Precision::Float32);
    EXPECT_EQ(text.substr(end), "POLYGONS 2 8\n3 0 1 2\n3 2 1 0\n");
  }
}

TEST(MeshWriter, BinaryPlyHasTheExactBytes)
{
  for (const Precision precision : kBothPrecisions) {
    const std::string type = pcl_gamma_samples::precisionName(precision);
    SCOPED_TRACE(type);
    const MeshData m = sampleMesh(precision);
    const std::string bytes = written(MeshFormat::Ply, m);
    const std::size_t end = bytes.find("end_header\n");
    ASSERT_NE(end, std::string::npos);
    const std::string p = "property " + type;
    EXPECT_NE(bytes.find("format binary_little_endian 1.0\n"), std::string::npos);
    EXPECT_NE(bytes.find("element vertex 3\n" + p + " x\n" + p + " y\n" + p + " z\n" +
                         "element face 2\nproperty list uchar int vertex_indices\n"),
              std::string::npos)
        << bytes.substr(0, end);
    std::string want;
    for (const double v : m.xyz)
      want += precision == Precision::Float64 ? bytesOf(v) : bytesOf(static_cast<float>(v));
    for (const auto& t : m.triangles)
      want += bytesOf(std::uint8_t(3)) + bytesOf(std::int32_t(t[0])) + bytesOf(std::int32_t(t[1])) +
              bytesOf(std::int32_t(t[2]));
    EXPECT_TRUE(bytes.substr(end + 11) == want) << "the data after the header differs";
  }
}

TEST(MeshWriter, AsciiPlyRoundTripsThroughParsePly)
{
  for (const Precision precision : kBothPrecisions) {
    SCOPED_TRACE(pcl_gamma_samples::precisionName(precision));
    const MeshData m = sampleMesh(precision);
    const PointSet p = parsed(parsePly, written(MeshFormat::Ply, m, true));
    EXPECT_TRUE(sameBits(p.xyz, m.xyz));
    EXPECT_EQ(p.precision, precision);
  }
}

TEST(MeshWriter, StlIsFloat32)
{
  MeshData m;
  m.xyz = {0, 0, 0.1, 1, 0, 0.1, 0, 1, 0.1, 1e308, 0, 0};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};
  const std::string bytes = written(MeshFormat::Stl, m);
  ASSERT_EQ(bytes.size(), 84u + 50u * 2);
  EXPECT_EQ(bytes.substr(80, 4), bytesOf(std::uint32_t(2)));
  const auto floatAt = [&](std::size_t at) { return bytes.substr(at, 4); };
  // Triangle 0: its normal (0,0,1), then its corners as floats.
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(floatAt(84 + 4 * k), bytesOf(k == 2 ? 1.0f : 0.0f)) << k;
  for (std::size_t i = 0; i < 9; ++i)
    EXPECT_EQ(floatAt(84 + 12 + 4 * i), bytesOf(static_cast<float>(m.xyz[i]))) << i;
  EXPECT_EQ(bytes.substr(84 + 48, 2), std::string(2, '\0'));
  // Triangle 1's last corner: 1e308 is beyond a float.
  EXPECT_EQ(floatAt(134 + 12 + 4 * 6), bytesOf(HUGE_VALF));
}

TEST(MeshWriter, CountFloatRoundedCountsWhatAFloatCannotHold)
{
  using pcl_gamma_samples::countFloatRounded;
  EXPECT_EQ(countFloatRounded({0.5, -0.0, double(0.1f), 16777216.0, -3.0}), 0u);
  EXPECT_EQ(countFloatRounded({1e308}), 1u);
  EXPECT_EQ(countFloatRounded({1e308, 0.5, 0.1, 1e-310, 16777217.0, double(0.1f)}), 4u);
}

TEST(MeshWriter, SaveMeshPicksTheFormatByExtension)
{
  const MeshData m = sampleMesh(Precision::Float64);
  std::string error;
  ASSERT_TRUE(pcl_gamma_samples::saveMesh(tmp("mesh.OBJ"), m, {}, error)) << error;
  EXPECT_EQ(slurp(tmp("mesh.OBJ")), written(MeshFormat::Obj, m));
  EXPECT_FALSE(pcl_gamma_samples::saveMesh(tmp("mesh.off"), m, {}, error));
  EXPECT_NE(error, "");
  EXPECT_EQ(pcl_gamma_samples::writtenPrecision(MeshFormat::Stl, Precision::Float64),
            Precision::Float32);
}

} // namespace
