/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// What the program writes is what it computed on (DESIGN §4): for each
// output format and for double and float sources, the file's vertices, read
// back by this directory's own reader (mesh_file_reader.h), equal the input
// points bit for bit, and the Hamilton validator passes on the file's
// coordinates and triangles, not on the mesh in memory. The same in map
// frames (offsets 5e5 to 1e7) and at micrometre scale.

#include "hamilton_validator.h"
#include "line_crossings.h"
#include "mesh_file_reader.h"
#include "run_program.h"

#include <pcl_gamma/xyz_io.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace
{

using pcl_gamma_test::readAll;
using pcl_gamma_test::runProgram;
using pcl_gamma_test::tmpPath;

const std::string kData = PCL_GAMMA_TEST_DATA_DIR;
const std::string kShared = PCL_GAMMA_SHARED_DATA_DIR;

/** A closed, non-convex shape: n points on a bumpy sphere of radius about
 * \a scale around \a offset, each coordinate a full 53-bit double. */
std::vector<double>
bumpySphere(int n, const double offset[3], double scale)
{
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, s = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i, r = 1.0 + 0.15 * std::sin(3.0 * phi) * s;
    xyz.insert(xyz.end(),
               {offset[0] + scale * r * s * std::cos(phi),
                offset[1] + scale * r * s * std::sin(phi),
                offset[2] + scale * r * z});
  }
  return xyz;
}

std::vector<double>
roundedToFloat(std::vector<double> xyz)
{
  for (double& v : xyz)
    v = static_cast<float>(v);
  return xyz;
}

bool
sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::set<std::vector<double>>
pointSet(const std::vector<double>& xyz)
{
  std::set<std::vector<double>> s;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    s.insert({xyz[i], xyz[i + 1], xyz[i + 2]});
  return s;
}

std::size_t
distinctPoints(const std::vector<double>& xyz)
{
  return pointSet(xyz).size();
}

/** A PCD of float fields written by PCL itself (binary). */
void
writeFloatPcd(const std::string& path, const std::vector<double>& xyz)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    cloud.push_back(pcl::PointXYZ(float(xyz[i]), float(xyz[i + 1]), float(xyz[i + 2])));
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, cloud), 0);
}

/** A PCD of double fields (SIZE 8 TYPE F), written by PCL's writer. */
void
writeDoublePcd(const std::string& path, const std::vector<double>& xyz, bool compressed)
{
  pcl::PCLPointCloud2 cloud;
  const std::size_t n = xyz.size() / 3;
  for (const char* name : {"x", "y", "z"}) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = static_cast<pcl::uindex_t>(8 * cloud.fields.size());
    f.datatype = pcl::PCLPointField::FLOAT64;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  cloud.width = static_cast<pcl::uindex_t>(n);
  cloud.height = 1;
  cloud.point_step = 24;
  cloud.row_step = static_cast<pcl::uindex_t>(24 * n);
  cloud.is_dense = true;
  cloud.data.resize(24 * n);
  std::memcpy(cloud.data.data(), xyz.data(), 24 * n);
  pcl::PCDWriter writer;
  ASSERT_EQ(
      compressed ? writer.writeBinaryCompressed(path, cloud) : writer.writeBinary(path, cloud), 0);
}

/** Runs the program on \a input into \a output (with \a flags); the file read
 * back must hold exactly \a expected as its vertices, of \a type where the
 * format declares one, and be a Hamilton polyhedron on those coordinates. */
void
expectExactRoundTrip(const std::string& input,
                     const std::string& output,
                     const std::vector<double>& expected,
                     const std::string& type,
                     const std::string& flags = "")
{
  SCOPED_TRACE(input + " -> " + output + " " + flags);
  const std::string stats = tmpPath("roundtrip.json");
  std::string err;
  ASSERT_EQ(runProgram(flags + " --stats " + stats + " " + input + " " + output, &err), 0) << err;
  const std::string json = readAll(stats);
  EXPECT_NE(json.find("\"duplicates_merged\":0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"precision\":\"" + type + "\""), std::string::npos) << json;

  pcl_gamma_test::MeshFile file;
  std::string why;
  ASSERT_TRUE(pcl_gamma_test::readMeshFile(output, file, why)) << why;
  if (output.substr(output.size() - 4) != ".obj") { // OBJ declares no type
    EXPECT_EQ(file.coordinate_type, type);
  }
  EXPECT_EQ(file.xyz.size(), expected.size());
  EXPECT_TRUE(sameBits(file.xyz, expected)) << "the file's vertices are not the input points";
  std::vector<std::uint32_t> vertices(file.xyz.size() / 3);
  for (std::uint32_t i = 0; i < vertices.size(); ++i)
    vertices[i] = i;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(file.xyz, vertices, file.triangles, &why))
      << why;
}

const char* const kExactFormats[][2] = {
    {".ply", ""}, {".ply", "--ascii"}, {".obj", ""}, {".vtk", ""}};

// A double .xyz: every format but STL keeps the doubles.
TEST(ExactIo, DoubleXyzInEveryFormat)
{
  const double origin[3] = {0.0, 0.0, 0.0};
  const std::vector<double> xyz = bumpySphere(500, origin, 1.0);
  const std::string input = tmpPath("sphere.xyz");
  ASSERT_TRUE(pcl_gamma::writeXyz(input, xyz));
  for (const auto& f : kExactFormats)
    expectExactRoundTrip(input, tmpPath(std::string("sphere_d") + f[0]), xyz, "double", f[1]);
}

// STL stores float32: the program says so, and the file holds the floats.
TEST(ExactIo, StlOfDoublesWarnsAndHoldsTheFloats)
{
  const double origin[3] = {0.0, 0.0, 0.0};
  const std::vector<double> xyz = bumpySphere(500, origin, 1.0);
  const std::string input = tmpPath("sphere_stl.xyz"), output = tmpPath("sphere.stl");
  const std::string stats = tmpPath("stl.json");
  ASSERT_TRUE(pcl_gamma::writeXyz(input, xyz));
  std::string err;
  ASSERT_EQ(runProgram("--stats " + stats + " " + input + " " + output, &err), 0) << err;
  EXPECT_NE(err.find("STL stores float32"), std::string::npos) << err;
  const std::string json = readAll(stats);
  EXPECT_NE(json.find("\"written_precision\":\"float\""), std::string::npos) << json;
  std::size_t rounded = 0;
  for (const double v : xyz)
    rounded += static_cast<double>(static_cast<float>(v)) != v;
  EXPECT_GT(rounded, 1000u);
  EXPECT_NE(json.find("\"coordinates_rounded\":" + std::to_string(rounded)), std::string::npos)
      << json;
  pcl_gamma_test::MeshFile file;
  std::string why;
  ASSERT_TRUE(pcl_gamma_test::readMeshFile(output, file, why)) << why;
  // STL lists corners per triangle: compare the sets of points.
  EXPECT_EQ(pointSet(file.xyz), pointSet(roundedToFloat(xyz)));
  EXPECT_EQ(file.triangles.size(), 2 * 500u - 4);
  // --quiet silences the warning, as it does the others.
  ASSERT_EQ(runProgram("--quiet " + input + " " + output, &err), 0);
  EXPECT_EQ(err, "");
}

// A float PCD (written by PCL): every format, STL included, keeps the floats.
TEST(ExactIo, FloatPcdInEveryFormat)
{
  const double origin[3] = {0.0, 0.0, 0.0};
  const std::vector<double> xyz = roundedToFloat(bumpySphere(500, origin, 1.0));
  const std::string input = tmpPath("sphere_f.pcd");
  writeFloatPcd(input, xyz);
  for (const auto& f : kExactFormats)
    expectExactRoundTrip(input, tmpPath(std::string("sphere_f") + f[0]), xyz, "float", f[1]);
  std::string err;
  ASSERT_EQ(runProgram(input + " " + tmpPath("sphere_f.stl"), &err), 0) << err;
  EXPECT_EQ(err.find("STL stores float32"), std::string::npos) << err;
  pcl_gamma_test::MeshFile file;
  std::string why;
  ASSERT_TRUE(pcl_gamma_test::readMeshFile(tmpPath("sphere_f.stl"), file, why)) << why;
  EXPECT_EQ(distinctPoints(file.xyz), 500u);
}

// The bundled real scan (ASCII PCD, float fields): the written vertices are
// PCL's own reading of it.
TEST(ExactIo, BundledScanKeepsPclsFloats)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(kData + "/bunny.pcd", cloud), 0);
  std::vector<double> xyz;
  for (const auto& p : cloud)
    xyz.insert(xyz.end(), {double(p.x), double(p.y), double(p.z)});
  for (const char* ext : {".ply", ".obj", ".vtk"})
    expectExactRoundTrip(kData + "/bunny.pcd", tmpPath(std::string("bunny") + ext), xyz, "float");
}

// Issue 11: a pcl::PointWithViewpoint scan, written by PCL; the program uses
// its viewpoints by itself. The file it writes, read back here, is a
// Hamilton polyhedron that none of the lines of sight crosses.
TEST(ExactIo, ViewpointScanReadBack)
{
  pcl::PointCloud<pcl::PointXYZ> bunny;
  ASSERT_EQ(pcl::io::loadPCDFile(kData + "/bunny.pcd", bunny), 0);
  pcl::PointCloud<pcl::PointWithViewpoint> cloud;
  std::vector<double> viewpoints;
  for (const auto& p : bunny) {
    pcl::PointWithViewpoint q;
    q.x = p.x, q.y = p.y, q.z = p.z;
    q.vp_x = 0.0f, q.vp_y = 0.11f, q.vp_z = 100.0f; // the scan's direction, +z
    cloud.push_back(q);
    viewpoints.insert(viewpoints.end(), {double(q.vp_x), double(q.vp_y), double(q.vp_z)});
  }
  const std::string input = tmpPath("bunny_vp.pcd"), output = tmpPath("bunny_vp.ply");
  ASSERT_EQ(pcl::io::savePCDFileBinary(input, cloud), 0);
  const std::string stats = tmpPath("bunny_vp.json");
  std::string err;
  ASSERT_EQ(runProgram("--stats " + stats + " " + input + " " + output, &err), 0) << err;
  EXPECT_NE(readAll(stats).find("\"lines_of_sight\":397"), std::string::npos) << readAll(stats);
  pcl_gamma_test::MeshFile file;
  std::string why;
  ASSERT_TRUE(pcl_gamma_test::readMeshFile(output, file, why)) << why;
  ASSERT_EQ(file.xyz.size(), 3 * bunny.size()); // every point, in file order
  std::vector<std::uint32_t> vertices(bunny.size());
  for (std::uint32_t i = 0; i < vertices.size(); ++i)
    vertices[i] = i;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(file.xyz, vertices, file.triangles, &why))
      << why;
  EXPECT_TRUE(pcl_gamma_test::countCrossed(file.xyz, viewpoints, file.triangles).empty());
  // Without them (--no-viewpoints) some lines cross: the check can fail.
  ASSERT_EQ(runProgram("--no-viewpoints " + input + " " + output, &err), 0) << err;
  ASSERT_TRUE(pcl_gamma_test::readMeshFile(output, file, why)) << why;
  EXPECT_FALSE(pcl_gamma_test::countCrossed(file.xyz, viewpoints, file.triangles).empty());
}

// PCD with double fields is read as doubles (it used to come out as zeros).
TEST(ExactIo, DoublePcdKeepsItsDoubles)
{
  const double utm[3] = {512351.033320, 4123462.475170, 104.747320};
  const std::vector<double> xyz = bumpySphere(400, utm, 1.0);
  for (const bool compressed : {false, true}) {
    const std::string input = tmpPath(compressed ? "utm_c.pcd" : "utm_b.pcd");
    writeDoublePcd(input, xyz, compressed);
    expectExactRoundTrip(input, tmpPath("utm_pcd.ply"), xyz, "double");
  }
}

// Map frames and micrometre parts: no merged or moved point, no invalid file.
TEST(ExactIo, MapFramesAndMicrometres)
{
  const double frames[][4] = {// offset x, y, z, scale
                              {512351.033320, 4123462.475170, 104.747320, 1.0},
                              {5e5, 5e5, 5e5, 1.0},
                              {3e6, 5.5e6, 250.0, 2.0},
                              {1e7, 1e7, 1e3, 1.0},
                              {0.0, 0.0, 0.0, 1e-6},
                              {0.25, -0.5, 1.0, 1e-6}};
  for (const auto& f : frames) {
    const std::vector<double> xyz = bumpySphere(300, f, f[3]);
    ASSERT_EQ(distinctPoints(xyz), 300u);
    const std::string input = tmpPath("frame.xyz");
    ASSERT_TRUE(pcl_gamma::writeXyz(input, xyz));
    for (const auto& fmt : kExactFormats)
      expectExactRoundTrip(input, tmpPath(std::string("frame") + fmt[0]), xyz, "double", fmt[1]);
    // The same shape as a float PCD where a float can still tell the points apart.
    const std::vector<double> single = roundedToFloat(xyz);
    if (distinctPoints(single) == 300u && f[0] < 1e6) {
      writeFloatPcd(tmpPath("frame.pcd"), single);
      expectExactRoundTrip(tmpPath("frame.pcd"), tmpPath("frame_f.ply"), single, "float");
    }
  }
}

// PCL itself (what pcl_viewer uses) reads the binary PLY: all triangles, and
// for a double source double fields holding the same numbers.
TEST(ExactIo, PclReadsTheBinaryPly)
{
  const double utm[3] = {512351.033320, 4123462.475170, 104.747320};
  const std::vector<double> xyz = bumpySphere(300, utm, 1.0);
  const std::string input = tmpPath("pcl_reads.xyz"), output = tmpPath("pcl_reads.ply");
  ASSERT_TRUE(pcl_gamma::writeXyz(input, xyz));
  ASSERT_EQ(runProgram(input + " " + output), 0);
  pcl::PolygonMesh mesh;
  ASSERT_EQ(pcl::io::loadPLYFile(output, mesh), 0);
  EXPECT_EQ(mesh.polygons.size(), 2 * 300u - 4);
  ASSERT_EQ(std::size_t(mesh.cloud.width) * mesh.cloud.height, 300u);
  std::vector<double> read(xyz.size());
  for (const auto& f : mesh.cloud.fields) {
    if (f.name != "x" && f.name != "y" && f.name != "z")
      continue;
    ASSERT_EQ(f.datatype, pcl::PCLPointField::FLOAT64) << f.name;
    for (std::size_t i = 0; i < 300; ++i)
      std::memcpy(&read[3 * i + std::size_t(f.name[0] - 'x')],
                  &mesh.cloud.data[i * mesh.cloud.point_step + f.offset],
                  sizeof(double));
  }
  EXPECT_TRUE(sameBits(read, xyz));
}

// A finite 1e308 in .xyz is a point (it used to become inf through a float).
TEST(ExactIo, HugeFiniteValueIsKept)
{
  const double origin[3] = {0.0, 0.0, 0.0};
  std::vector<double> xyz = bumpySphere(200, origin, 1.0);
  xyz.insert(xyz.end(), {1e308, 0.0, 0.0});
  const std::string input = tmpPath("huge.xyz");
  ASSERT_TRUE(pcl_gamma::writeXyz(input, xyz));
  const std::string stats = tmpPath("huge.json");
  ASSERT_EQ(runProgram("--stats " + stats + " " + input + " " + tmpPath("huge_out.ply")), 0);
  const std::string json = readAll(stats);
  EXPECT_NE(json.find("\"points\":201"), std::string::npos) << json;
  EXPECT_NE(json.find("\"skipped_nonfinite\":0"), std::string::npos) << json;
  expectExactRoundTrip(input, tmpPath("huge_out.ply"), xyz, "double");
}

// Found by the whole-program fuzz target: coordinates from 1e-158 to 1e283
// in one cloud. The mesh was right; the validator's floating-point volume
// was not (it now falls back to exact integers).
TEST(ExactIo, MixedMagnitudesFromTheFuzzer)
{
  const std::string seed = readAll(std::string(PCL_GAMMA_TEST_DATA_DIR) +
                                   "/../fuzz/regressions/program/ply_mixed_magnitudes");
  ASSERT_GT(seed.size(), 1u);
  const std::string input = tmpPath("mixed.ply");
  std::ofstream(input, std::ios::binary) << seed.substr(1); // the first byte picks the format
  const std::string output = tmpPath("mixed_out.ply");
  ASSERT_EQ(runProgram(input + " " + output), 0);
  pcl_gamma_test::MeshFile file;
  std::string why;
  ASSERT_TRUE(pcl_gamma_test::readMeshFile(output, file, why)) << why;
  std::vector<std::uint32_t> vertices(file.xyz.size() / 3);
  for (std::uint32_t i = 0; i < vertices.size(); ++i)
    vertices[i] = i;
  EXPECT_EQ(vertices.size(), 60u);
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(file.xyz, vertices, file.triangles, &why))
      << why;
}

bool
haveShared(const std::string& file)
{
  return std::ifstream(kShared + "/" + file).good();
}

std::vector<double>
readXyzOrDie(const std::string& path)
{
  std::vector<double> xyz;
  std::string error;
  EXPECT_TRUE(pcl_gamma::readXyz(path, xyz, &error)) << error;
  return xyz;
}

// A georeferenced copy of a real closed model (the bunny, 3,485 points,
// moved into a UTM frame) in every exact format.
TEST(ExactIoShared, GeoreferencedBunny)
{
  if (!haveShared("bunny.off.xyz"))
    GTEST_SKIP() << "../shared/data is not beside the checkout";
  std::vector<double> xyz = readXyzOrDie(kShared + "/bunny.off.xyz");
  const double utm[3] = {512351.033320, 4123462.475170, 104.747320};
  for (std::size_t i = 0; i < xyz.size(); ++i)
    xyz[i] += utm[i % 3];
  ASSERT_EQ(distinctPoints(xyz), xyz.size() / 3);
  const std::string input = tmpPath("bunny_utm.xyz");
  ASSERT_TRUE(pcl_gamma::writeXyz(input, xyz));
  for (const auto& f : kExactFormats)
    expectExactRoundTrip(input, tmpPath(std::string("bunny_utm") + f[0]), xyz, "double", f[1]);
}

// A real OBJ (with texture coordinates) read directly: its vertices are the
// doubles of its text.
TEST(ExactIoShared, SpotObjDirectly)
{
  if (!haveShared("spot.obj"))
    GTEST_SKIP() << "../shared/data is not beside the checkout";
  const std::vector<double> xyz = readXyzOrDie(kShared + "/spot.obj.xyz");
  expectExactRoundTrip(kShared + "/spot.obj", tmpPath("spot.ply"), xyz, "double");
}

} // namespace
