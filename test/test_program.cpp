/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_reconstruct as a user runs it: the bundled samples, every output
// format, the stats file, and bad files and options (exit 1, a message, no
// output left behind).

#include "run_program.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace
{

using pcl_gamma_test::readAll;
const std::string kProgram = PCL_GAMMA_PROGRAM;
const std::string kData = PCL_GAMMA_TEST_DATA_DIR;

std::string
tmp(const std::string& name)
{
  return pcl_gamma_test::tmpPath(name);
}

int
run(const std::string& args, std::string* err = nullptr)
{
  return pcl_gamma_test::runProgram(args, err);
}

bool
exists(const std::string& path)
{
  return std::ifstream(path).good();
}

void
write(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

// The README's main job: no arguments, the bundled sample, exit 0.
TEST(Program, NoArgumentsReconstructsTheBundledSample)
{
  const std::string dir = tmp("cwd");
  std::system(("mkdir -p " + dir).c_str());
  const std::string cmd = "cd " + dir + " && " + kProgram + " > out.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 0);
  EXPECT_TRUE(exists(dir + "/bunny_mesh.ply"));
  std::ifstream in(dir + "/out.txt");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("790 triangles"), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("wrote bunny_mesh.ply"), std::string::npos) << s.str();
}

// Every output format is written, and the stats file is one JSON object with
// the documented fields.
TEST(Program, WritesEachFormatAndStats)
{
  for (const char* ext : {".ply", ".obj", ".vtk", ".stl"}) {
    const std::string out = tmp(std::string("lamppost") + ext);
    std::remove(out.c_str());
    EXPECT_EQ(run(kData + "/lamppost.pcd " + out), 0) << ext;
    EXPECT_TRUE(exists(out)) << ext;
  }
  const std::string stats = tmp("stats.json");
  ASSERT_EQ(run("--stats " + stats + " " + kData + "/bunny.pcd.xyz " + tmp("b.ply")), 0);
  std::ifstream in(stats);
  std::stringstream s;
  s << in.rdbuf();
  for (const char* field : {"\"points\":397",
                            "\"unique_points\":397",
                            "\"skipped_nonfinite\":0",
                            "\"duplicates_merged\":0",
                            "\"triangles\":790",
                            "\"complete\":true",
                            "\"missed\":0",
                            "\"missed_indices\":[]",
                            "\"c_used\":0",
                            "\"seconds\":{\"load\":",
                            "\"total\":"})
    EXPECT_NE(s.str().find(field), std::string::npos) << field << " in " << s.str();
}

// Bad input files: exit 1, a message naming the problem, no output file.
TEST(Program, BadFilesFailCleanly)
{
  const std::string out = tmp("bad.ply");
  struct Case
  {
    std::string input, expected;
  };
  write(tmp("empty.xyz"), "");
  write(tmp("garbage.xyz"), "this is not\na point cloud\n");
  write(tmp("garbage.pcd"), "not a pcd file at all\n");
  write(tmp("nan.pcd"),
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
        "COUNT 1 1 1\nWIDTH 4\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\n"
        "DATA ascii\nnan nan nan\nnan nan nan\nnan nan nan\nnan nan nan\n");
  write(tmp("cloud.unknown"), "0 0 0\n");
  const Case cases[] = {
      {tmp("does_not_exist.pcd"), "cannot open"},
      {tmp("empty.xyz"), "no points"},
      {tmp("garbage.xyz"), "expected three numbers"},
      {tmp("garbage.pcd"), "cannot read"},
      {tmp("nan.pcd"), "points"},
      {tmp("cloud.unknown"), "unknown input extension"},
      {"--dimension 3 " + kData + "/planar.xyz", "plane"},
  };
  for (const Case& c : cases) {
    std::remove(out.c_str());
    std::string err;
    EXPECT_EQ(run(c.input + " " + out, &err), 1) << c.input;
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.input << ": " << err;
    EXPECT_FALSE(exists(out)) << c.input;
  }
}

// Bad options and output names: exit 1 with a message.
TEST(Program, BadOptionsFailCleanly)
{
  std::string err;
  EXPECT_EQ(run("--frobnicate", &err), 1);
  EXPECT_NE(err.find("unknown option"), std::string::npos) << err;
  EXPECT_EQ(run("-c 0.5 " + kData + "/bunny.pcd " + tmp("x.ply"), &err), 1);
  EXPECT_NE(err.find("[-1, 0]"), std::string::npos) << err;
  EXPECT_EQ(run("-c", &err), 1);
  EXPECT_EQ(run(kData + "/bunny.pcd", &err), 1);
  EXPECT_NE(err.find("INPUT and OUTPUT"), std::string::npos) << err;
  const std::string out = tmp("mesh.unknown");
  EXPECT_EQ(run(kData + "/bunny.pcd " + out, &err), 1);
  EXPECT_NE(err.find("unknown output extension"), std::string::npos) << err;
  EXPECT_FALSE(exists(out));
  EXPECT_EQ(run("--augment-step 0 " + kData + "/bunny.pcd " + tmp("x.ply"), &err), 1);
  EXPECT_NE(err.find("(0, 1]"), std::string::npos) << err;
  EXPECT_EQ(run("--help", &err), 0);
  EXPECT_EQ(run("--rule frobnicate " + kData + "/bunny.pcd " + tmp("x.ply"), &err), 1);
  EXPECT_NE(err.find("gamma, cap, scaled_cap"), std::string::npos) << err;
  for (const char* bad : {"--threads -1", "--threads x", "-j 2.5", "--threads"}) {
    EXPECT_EQ(run(std::string(bad) + " " + kData + "/bunny.pcd " + tmp("x.ply"), &err), 1) << bad;
    EXPECT_NE(err.find("number of threads"), std::string::npos) << bad << ": " << err;
  }
}

// --threads / -j: the file written is the same for any number of threads.
TEST(Program, ThreadsDoNotChangeTheFile)
{
  const std::string input = kData + "/lamppost.pcd";
  ASSERT_EQ(run("--quiet --threads 1 " + input + " " + tmp("t1.ply")), 0);
  ASSERT_EQ(run("--quiet -j 2 " + input + " " + tmp("t2.ply")), 0);
  ASSERT_EQ(run("--quiet --threads 0 " + input + " " + tmp("t0.ply")), 0);
  const std::string one = readAll(tmp("t1.ply"));
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(readAll(tmp("t2.ply")), one);
  EXPECT_EQ(readAll(tmp("t0.ply")), one);
}

// The program starts itself again with glibc's malloc on huge pages
// (samples/huge_pages.h), unless the caller set GLIBC_TUNABLES: the stats
// say which, and the file is the same.
TEST(Program, HeapOnHugePagesUnlessTheCallerSetTunables)
{
#ifdef __GLIBC__
  const std::string input = kData + "/bunny.pcd.xyz";
  const std::string args = " --quiet --stats " + tmp("hp.json") + " " + input + " ";
  ASSERT_EQ(std::system(("env -u GLIBC_TUNABLES " + kProgram + args + tmp("hp1.ply")).c_str()), 0);
  EXPECT_NE(readAll(tmp("hp.json")).find("\"heap_huge_pages\":true"), std::string::npos);
  ASSERT_EQ(std::system(("env GLIBC_TUNABLES= " + kProgram + args + tmp("hp2.ply")).c_str()), 0);
  EXPECT_NE(readAll(tmp("hp.json")).find("\"heap_huge_pages\":false"), std::string::npos);
  const std::string one = readAll(tmp("hp1.ply"));
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(readAll(tmp("hp2.ply")), one);
#else
  GTEST_SKIP() << "glibc only";
#endif
}

// A point file that cannot be seeked (a named pipe) is read through the
// stream: the same mesh as from the file itself.
TEST(Program, ReadsAPipe)
{
  const std::string input = kData + "/bunny.pcd.xyz";
  ASSERT_EQ(run("--quiet " + input + " " + tmp("from_file.ply")), 0);
  const std::string pipe = tmp("points_pipe.xyz");
  std::remove(pipe.c_str());
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  ASSERT_EQ(std::system(("cat " + input + " > " + pipe + " &").c_str()), 0);
  std::string err;
  EXPECT_EQ(run("--quiet " + pipe + " " + tmp("from_pipe.ply"), &err), 0) << err;
  std::remove(pipe.c_str());
  const std::string from_file = readAll(tmp("from_file.ply"));
  EXPECT_GT(from_file.size(), 1000u);
  EXPECT_EQ(readAll(tmp("from_pipe.ply")), from_file);
}

// --rule picks the selection rule (default cap) and the stats say which.
TEST(Program, SelectionRules)
{
  const std::string stats = tmp("rule.json");
  ASSERT_EQ(run("--stats " + stats + " " + kData + "/bunny.pcd " + tmp("r.ply")), 0);
  EXPECT_NE(readAll(stats).find("\"rule\":\"cap\""), std::string::npos) << readAll(stats);
  for (const char* rule : {"gamma", "cap", "scaled_cap"}) {
    ASSERT_EQ(run(std::string("--no-refine --rule ") + rule + " --stats " + stats + " " + kData +
                  "/lamppost.pcd " + tmp("r.ply")),
              0)
        << rule;
    EXPECT_NE(readAll(stats).find(std::string("\"rule\":\"") + rule + "\""), std::string::npos);
    EXPECT_NE(readAll(stats).find("\"complete\":true"), std::string::npos) << rule;
  }
}

// The inflation is the default (the stats say so); --no-inflate carves from
// the hull instead.
TEST(Program, InflationOnAndOff)
{
  const std::string stats = tmp("inflate.json");
  ASSERT_EQ(run("--stats " + stats + " " + kData + "/lamppost.pcd " + tmp("i.ply")), 0);
  EXPECT_NE(readAll(stats).find("\"inflated\":true"), std::string::npos) << readAll(stats);
  ASSERT_EQ(run("--no-inflate --stats " + stats + " " + kData + "/lamppost.pcd " + tmp("i.ply")),
            0);
  EXPECT_NE(readAll(stats).find("\"inflated\":false"), std::string::npos) << readAll(stats);
  EXPECT_NE(readAll(stats).find("\"complete\":true"), std::string::npos) << readAll(stats);
}

// The unfolding flips are counted in the stats; --no-unfold turns them off.
TEST(Program, UnfoldingOnAndOff)
{
  const std::string stats = tmp("unfold.json");
  ASSERT_EQ(run("--stats " + stats + " " + kData + "/lamppost.pcd " + tmp("u.ply")), 0);
  const std::string on = readAll(stats);
  const std::size_t at = on.find("\"unfold_flips\":");
  ASSERT_NE(at, std::string::npos) << on;
  EXPECT_GT(std::stoul(on.substr(at + 15)), 0u) << on;
  ASSERT_EQ(run("--no-unfold --stats " + stats + " " + kData + "/lamppost.pcd " + tmp("u.ply")), 0);
  EXPECT_NE(readAll(stats).find("\"unfold_flips\":0"), std::string::npos) << readAll(stats);
  EXPECT_NE(readAll(stats).find("\"inflated\":true"), std::string::npos) << readAll(stats);
}

// A cloud on which the Delaunay carving locks: exit 0 with the augmentation
// (the stats say which c), exit 2 and the lock on stderr without it.
TEST(Program, AugmentationOnAndOff)
{
  const std::string in = kData + "/locking/volume_cube_500.xyz";
  const std::string stats = tmp("aug.json");
  // It locks under the paper's method (the default does not lock on it).
  ASSERT_EQ(run("--no-inflate --rule gamma --stats " + stats + " " + in + " " + tmp("aug.ply")), 0);
  const std::string on = readAll(stats);
  EXPECT_NE(on.find("\"complete\":true"), std::string::npos) << on;
  EXPECT_NE(on.find("\"c_used\":-0.1"), std::string::npos) << on;
  EXPECT_EQ(on.find("\"cells_removed_gamma\":0"), std::string::npos) << on;
  std::string err;
  EXPECT_EQ(run("--no-inflate --rule gamma --no-auto-augment --stats " + stats + " " + in + " " +
                    tmp("aug.ply"),
                &err),
            2);
  EXPECT_NE(err.find("left inside"), std::string::npos) << err;
  const std::string off = readAll(stats);
  EXPECT_NE(off.find("\"complete\":false"), std::string::npos) << off;
  EXPECT_NE(off.find("\"missed\":4"), std::string::npos) << off;
  EXPECT_NE(off.find("\"c_used\":0"), std::string::npos) << off;
}

// Issue 11: --viewpoint X,Y,Z and sensor, per-point vp_x/vp_y/vp_z fields
// used by default, --no-viewpoints; the stats count the lines of sight.
TEST(Program, Viewpoints)
{
  const std::string stats = tmp("vp.json");
  const std::string bunny = kData + "/bunny.pcd";
  ASSERT_EQ(run("--viewpoint 0,0.11,100 --stats " + stats + " " + bunny + " " + tmp("vp.ply")), 0);
  std::string j = readAll(stats);
  EXPECT_NE(j.find("\"lines_of_sight\":397"), std::string::npos) << j;
  EXPECT_NE(j.find("\"lines_crossing\":0"), std::string::npos) << j;
  // Without a viewpoint some lines cross (the stats count none: no lines).
  ASSERT_EQ(run("--stats " + stats + " " + bunny + " " + tmp("vp.ply")), 0);
  EXPECT_NE(readAll(stats).find("\"lines_of_sight\":0"), std::string::npos);

  std::string err;
  EXPECT_EQ(run("--viewpoint sensor " + bunny + " " + tmp("vp.ply"), &err), 1);
  EXPECT_NE(err.find("no VIEWPOINT line"), std::string::npos) << err;
  EXPECT_EQ(run("--viewpoint -0.02,0.1,0 " + bunny + " " + tmp("vp_bad.ply"), &err), 1);
  EXPECT_NE(err.find("inside the convex hull"), std::string::npos) << err;
  EXPECT_FALSE(exists(tmp("vp_bad.ply")));
  EXPECT_EQ(run("--viewpoint 1,2 " + bunny + " " + tmp("vp.ply"), &err), 1);
  EXPECT_NE(err.find("--viewpoint needs"), std::string::npos) << err;

  // A PCD with double coordinates and viewpoint fields, and a VIEWPOINT line.
  const std::string pcd = tmp("vp.pcd");
  {
    std::ofstream out(pcd);
    out << "VERSION 0.7\nFIELDS x y z vp_x vp_y vp_z\nSIZE 8 8 8 8 8 8\nTYPE F F F F F F\n"
           "COUNT 1 1 1 1 1 1\nWIDTH 8\nHEIGHT 1\nVIEWPOINT 5 5 5 1 0 0 0\nPOINTS 8\n"
           "DATA ascii\n";
    for (int i = 0; i < 8; ++i)
      out << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) + 0.001 * i
          << " 0.5 0.5 10\n";
  }
  ASSERT_EQ(run("--stats " + stats + " " + pcd + " " + tmp("vp.ply")), 0);
  j = readAll(stats);
  EXPECT_NE(j.find("\"lines_of_sight\":8"), std::string::npos) << j;
  ASSERT_EQ(run("--no-viewpoints --stats " + stats + " " + pcd + " " + tmp("vp.ply")), 0);
  EXPECT_NE(readAll(stats).find("\"lines_of_sight\":0"), std::string::npos);
  ASSERT_EQ(run("--viewpoint sensor --stats " + stats + " " + pcd + " " + tmp("vp.ply")), 0);
  EXPECT_NE(readAll(stats).find("\"lines_of_sight\":8"), std::string::npos);
}

} // namespace
