/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */

// pcl_gamma_bench: timing and memory of the 3D Delaunay tetrahedrization, and
// a generator of test clouds. See bench/README.md and usage() below.

#include "cgal_peer.h"
#include "commands.h"
#include "huge_pages.h"
#include "measure.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/xyz_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sys/wait.h>
#include <unistd.h>
#endif

#ifdef __GLIBC__
#include <malloc.h>

#include <climits>
#if __GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33)
#define PCL_GAMMA_BENCH_HAVE_MALLINFO2 1
#endif
#endif

namespace
{

using pcl_gamma_bench::forkedRssGrowth;
using pcl_gamma_bench::jsonNumber;
using pcl_gamma_bench::median;
using pcl_gamma_bench::rssAnon;

const char* const kUsage =
    "usage:\n"
    "  pcl_gamma_bench delaunay FILE.xyz [--repeat N] [--threads T] [--vs-cgal] [--warm-heap]\n"
    "      Tetrahedrize the points of FILE.xyz and print one JSON line:\n"
    "      {\"tool\":\"pcl_gamma\",\"points\":P,\"cells\":C,\"seconds\":S,\n"
    "       \"bytes_per_point\":B,\"rss_bytes_per_point\":R}\n"
    "      seconds: the build only, median of N runs (default 1). cells: finite\n"
    "      tetrahedra. bytes_per_point: memoryBytes()/P (CGAL: its containers'\n"
    "      capacity). rss_bytes_per_point: growth of resident anonymous memory\n"
    "      across one build in a freshly forked child, per point.\n"
    "      --vs-cgal: also run CGAL's Delaunay_triangulation_3 (Epick, range\n"
    "      insertion) on the same points, alternating with ours, and print its\n"
    "      line and a line of ratios (ours / CGAL).\n"
    "      --warm-heap: keep freed memory in the heap (glibc: no mmap, no trim), so\n"
    "      that runs after the first reuse memory the process already touched and\n"
    "      do not pay first-touch page faults. Default: off (a cold build).\n"
    "      --threads T: our build on T threads (0: all; default 1), and with\n"
    "      --vs-cgal CGAL's parallel build (Parallel_tag, TBB) on as many.\n"
    "  pcl_gamma_bench small N CLOUDS [--repeat R]\n"
    "      reconstruct() with the default options on each of CLOUDS clouds of N\n"
    "      Gaussian points (std::mt19937, seed 1), one after another; one JSON\n"
    "      line with ms_per_cloud, the median over R passes (default 3).\n"
    "  pcl_gamma_bench gen KIND N SEED FILE.xyz\n"
    "      Write N points drawn with std::mt19937_64(SEED). KIND is one of\n"
    "      cube      uniform in [0,1]^3\n"
    "      sphere    unit sphere, radius 1 + 1e-4 * gaussian noise\n"
    "      cosphere  uniform directions x/|x|: co-spherical up to rounding\n"
    "      grid      integer grid k^3, k = round(cbrt(N)), in shuffled order\n"
    "      bumpy     r = 1 + 0.2 sin(5 theta) sin(5 phi) along uniform directions\n"
    "      clustered a few dense Gaussian clusters in [0,1]^3\n"
    "      twospheres two unit spheres joined by a thin neck (non-convex)\n"
    "  pcl_gamma_bench reconstruct FILE.xyz [--repeat N] [--out MESH.ply]\n"
    "                                       [--no-augment] [--step S]\n"
    "      Delaunay + constriction + (where it locks) the gamma(c) augmentation\n"
    "      with c = -S, -2S, ... (default S = 0.1); one JSON line: points,\n"
    "      triangles, complete, missed, missed_at_c0, c_used, cells_removed_gamma,\n"
    "      seconds per stage (medians), rss_bytes_per_point.\n"
    "  pcl_gamma_bench distance TRUTH.off|.obj POINTS.xyz [--continue T] [--samples K]\n"
    "                                  [--no-augment] [--step S]\n"
    "      Reconstruct POINTS (continuation threshold T, default off) and print the\n"
    "      sampled Hausdorff and mean distances to the mesh TRUTH as one JSON line.\n"
    "  pcl_gamma_bench compare POINTS.xyz TRUTH.off|.obj [--samples K]\n"
    "                  [--rules inflate,grown,gamma,cap,scaled_cap] [--refine] [--out-dir DIR]\n"
    "                  [--no-afsr] [--viewpoints FILE] [--constraints FILE]\n"
    "      The fidelity bench: reconstruct() with each rule and (with CGAL) the\n"
    "      advancing front on the same points; one JSON line per method: validity\n"
    "      (Hamilton validator, border/non-manifold edges, components, points\n"
    "      missed), distances to TRUTH, large faces, seconds. --out-dir: write\n"
    "      DIR/<stem>_<method>.ply. --viewpoints FILE: per point its viewpoint\n"
    "      (x y z lines); each mesh's lines of sight crossed are counted.\n"
    "      --constraints FILE: faces every method of ours must keep (one per\n"
    "      line, 0-based point indices; AFSR does not take them).\n"
    "  pcl_gamma_bench scan TRUTH.off|.obj VIEWS RAYS SEED OUT.xyz [--min-cos C]\n"
    "      A synthetic range scan: RAYS rays from each of VIEWS (1 or 6)\n"
    "      viewpoints, first hits kept (those at |cos| >= C to the normal);\n"
    "      OUT.xyz the points, OUT.xyz.vp their viewpoints.\n"
    "  pcl_gamma_bench planar FILE.xyz [--repeat N] [--vs-cgal] [--concave-hull]\n"
    "                  [--alpha-factor F] [--only delaunay,cgal,pipeline,concave-hull]\n"
    "      The 2D bench on planar points (x y, z ignored by the triangulations):\n"
    "      Delaunay2D build (seconds: median of N, triangles, bytes per point),\n"
    "      with --vs-cgal also CGAL's Delaunay_triangulation_2 and the ratios;\n"
    "      reconstruct() with Dimension::Two (seconds, status, points on the\n"
    "      polygon, simple by the test suite's validator); with --concave-hull\n"
    "      also pcl::ConcaveHull with alpha = F (default 3) times the mean\n"
    "      nearest-neighbour distance (seconds, polygons, points on them, simple).\n"
    "      Runs alternate between the tools; --only runs just the tools listed.\n"
    "  pcl_gamma_bench afsr POINTS.xyz [OUT.ply]\n"
    "      CGAL's advancing front as a whole program, the peer of\n"
    "      pcl_gamma_reconstruct: read, reconstruct, write a binary PLY; one\n"
    "      JSON line (seconds of the reconstruction, seconds_total).\n";

int
fail(const std::string& message)
{
  std::fprintf(stderr, "pcl_gamma_bench: %s\n", message.c_str());
  return 1;
}

// ---------------------------------------------------------------------------
// Random clouds. The distributions are written out here instead of using
// std::uniform_real_distribution and friends, whose algorithms the standard
// leaves to the library: the same (KIND, N, SEED) gives the same file with
// any standard library.

class Rng
{
public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /** \brief Uniform in [0, 1), 53 random bits. */
  double
  uniform()
  {
    return double(engine_() >> 11) * 0x1.0p-53;
  }

  /** \brief Standard normal (Marsaglia's polar method). */
  double
  gaussian()
  {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    }
    while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

  /** \brief Uniform integer in [0, n), n > 0, without modulo bias. */
  std::uint64_t
  below(std::uint64_t n)
  {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t r;
    do
      r = engine_();
    while (r >= limit);
    return r % n;
  }

  /** \brief Uniform direction: a normalised Gaussian vector (x/|x| in double). */
  void
  direction(double d[3])
  {
    double len2;
    do {
      for (int i = 0; i < 3; ++i)
        d[i] = gaussian();
      len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    }
    while (len2 < 1e-200);
    const double len = std::sqrt(len2);
    for (int i = 0; i < 3; ++i)
      d[i] /= len;
  }

private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

void
genCube(Rng& rng, std::size_t n, std::vector<double>& xyz)
{
  for (std::size_t i = 0; i < 3 * n; ++i)
    xyz.push_back(rng.uniform());
}

void
genSphere(Rng& rng, std::size_t n, bool noise, std::vector<double>& xyz)
{
  for (std::size_t i = 0; i < n; ++i) {
    double d[3];
    rng.direction(d);
    const double r = noise ? 1.0 + 1e-4 * rng.gaussian() : 1.0;
    for (double c : d)
      xyz.push_back(noise ? r * c : c);
  }
}

void
genBumpy(Rng& rng, std::size_t n, std::vector<double>& xyz)
{
  for (std::size_t i = 0; i < n; ++i) {
    double d[3];
    rng.direction(d);
    const double theta = std::acos(std::max(-1.0, std::min(1.0, d[2]))); // polar angle
    const double phi = std::atan2(d[1], d[0]);                           // azimuth
    const double r = 1.0 + 0.2 * std::sin(5.0 * theta) * std::sin(5.0 * phi);
    for (double c : d)
      xyz.push_back(r * c);
  }
}

/** \brief Writes k^3 points, k = round(cbrt(n)); returns k. */
std::size_t
genGrid(Rng& rng, std::size_t n, std::vector<double>& xyz)
{
  const std::size_t k = std::max<std::size_t>(1, std::size_t(std::llround(std::cbrt(double(n)))));
  const std::size_t count = k * k * k;
  std::vector<std::size_t> order(count);
  for (std::size_t i = 0; i < count; ++i)
    order[i] = i;
  for (std::size_t i = count; i > 1; --i) // Fisher-Yates
    std::swap(order[i - 1], order[rng.below(i)]);
  for (std::size_t id : order) {
    xyz.push_back(double(id % k));
    xyz.push_back(double(id / k % k));
    xyz.push_back(double(id / (k * k)));
  }
  return k;
}

void
genClustered(Rng& rng, std::size_t n, std::vector<double>& xyz)
{
  constexpr int kClusters = 6;
  double center[kClusters][3];
  double sigma[kClusters];
  for (int c = 0; c < kClusters; ++c) {
    for (double& x : center[c])
      x = 0.15 + 0.7 * rng.uniform();
    sigma[c] = 0.005 + 0.025 * rng.uniform();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = rng.below(kClusters);
    for (int j = 0; j < 3; ++j)
      xyz.push_back(center[c][j] + sigma[c] * rng.gaussian());
  }
}

/** \brief Two unit spheres (centres at x = +-1.2) joined by a neck of radius
 * 0.3 + 0.5 x^2 for |x| < 0.4; points of the spheres inside |x| < 0.4 are
 * left out. A non-convex closed surface with a thin part. */
void
genTwoSpheres(Rng& rng, std::size_t n, std::vector<double>& xyz)
{
  const double kTwoPi = 6.283185307179586;
  const std::size_t neck = n / 10;
  while (xyz.size() / 3 < n - neck) {
    const double z = 2.0 * rng.uniform() - 1.0, phi = kTwoPi * rng.uniform();
    const double s = std::sqrt(1.0 - z * z);
    const double x = (rng.uniform() < 0.5 ? -1.2 : 1.2) + s * std::cos(phi);
    if (std::fabs(x) >= 0.4)
      xyz.insert(xyz.end(), {x, s * std::sin(phi), z});
  }
  while (xyz.size() / 3 < n) {
    const double x = -0.4 + 0.8 * rng.uniform(), phi = kTwoPi * rng.uniform();
    const double r = 0.3 + 0.5 * x * x;
    xyz.insert(xyz.end(), {x, r * std::cos(phi), r * std::sin(phi)});
  }
}

bool
parseCount(const char* s, std::size_t& n)
{
  // Accepts "100000" and "1e5".
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !(v >= 1.0 && v <= 1e10) || v != std::floor(v))
    return false;
  n = std::size_t(v);
  return true;
}

int
runGen(int argc, char** argv)
{
  if (argc != 6)
    return fail(std::string("gen: expected KIND N SEED FILE.xyz\n") + kUsage);
  const std::string kind = argv[2];
  std::size_t n = 0;
  if (!parseCount(argv[3], n))
    return fail(std::string("gen: N must be a positive integer, got '") + argv[3] + "'");
  char* end = nullptr;
  const unsigned long long seed = std::strtoull(argv[4], &end, 10);
  if (end == argv[4] || *end != '\0' || argv[4][0] == '-')
    return fail(std::string("gen: SEED must be a non-negative integer, got '") + argv[4] + "'");
  const std::string path = argv[5];

  Rng rng(seed);
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  std::string note;
  if (kind == "cube")
    genCube(rng, n, xyz);
  else if (kind == "sphere")
    genSphere(rng, n, true, xyz);
  else if (kind == "cosphere")
    genSphere(rng, n, false, xyz);
  else if (kind == "grid") {
    const std::size_t k = genGrid(rng, n, xyz);
    note = " (grid " + std::to_string(k) + "^3)";
  }
  else if (kind == "bumpy")
    genBumpy(rng, n, xyz);
  else if (kind == "twospheres")
    genTwoSpheres(rng, n, xyz);
  else if (kind == "clustered")
    genClustered(rng, n, xyz);
  else
    return fail("gen: unknown KIND '" + kind +
                "' (cube, sphere, cosphere, grid, bumpy, clustered)");

  std::string error;
  if (!pcl_gamma::writeXyz(path, xyz, &error))
    return fail("gen: " + error);
  std::fprintf(stderr,
               "pcl_gamma_bench: wrote %zu points%s to %s\n",
               xyz.size() / 3,
               note.c_str(),
               path.c_str());
  return 0;
}

// ---------------------------------------------------------------------------
// Measurement.

/** \brief Measurements of one tool over the repeated runs. */
struct Runs
{
  std::vector<double> seconds;
  std::vector<double> bytes; // structure's own count, per run
  long long rss_growth = -1; // see forkedRssGrowth
  std::size_t cells = 0;     // finite cells of the last run
  bool cells_stable = true;  // same count in every run

  void
  add(double s, std::size_t c, std::size_t mem)
  {
    if (!seconds.empty() && c != cells)
      cells_stable = false;
    seconds.push_back(s);
    cells = c;
    bytes.push_back(double(mem));
  }
};

struct Summary
{
  double seconds;
  double bytes_per_point;
  double rss_bytes_per_point;
};

Summary
summarize(const Runs& r, std::size_t points)
{
  const double p = double(points);
  return {median(r.seconds),
          median(r.bytes) / p,
          r.rss_growth < 0 ? std::nan("") : double(r.rss_growth) / p};
}

void
printTool(const char* tool, std::size_t points, std::size_t cells, const Summary& s)
{
  std::printf("{\"tool\":\"%s\",\"points\":%zu,\"cells\":%zu,\"seconds\":%s,"
              "\"bytes_per_point\":%s,\"rss_bytes_per_point\":%s}\n",
              tool,
              points,
              cells,
              jsonNumber(s.seconds).c_str(),
              jsonNumber(s.bytes_per_point).c_str(),
              jsonNumber(s.rss_bytes_per_point).c_str());
}

using Clock = std::chrono::steady_clock;

double
secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int
runDelaunay(int argc, char** argv)
{
  std::string path;
  long repeat = 1;
  long threads = 1;
  bool vs_cgal = false;
  bool warm_heap = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--threads") {
      if (i + 1 >= argc)
        return fail("delaunay: --threads needs a value");
      char* end = nullptr;
      threads = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || threads < 0 || threads > 255)
        return fail(std::string("delaunay: --threads must be 0 (all) to 255, got '") + argv[i] +
                    "'");
    }
    else if (arg == "--repeat") {
      if (i + 1 >= argc)
        return fail("delaunay: --repeat needs a value");
      char* end = nullptr;
      repeat = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || repeat < 1 || repeat > 1000000)
        return fail(std::string("delaunay: --repeat must be a positive integer, got '") + argv[i] +
                    "'");
    }
    else if (arg == "--vs-cgal")
      vs_cgal = true;
    else if (arg == "--warm-heap")
      warm_heap = true;
    else if (!arg.empty() && arg[0] == '-')
      return fail("delaunay: unknown option '" + arg + "'\n" + kUsage);
    else if (path.empty())
      path = arg;
    else
      return fail("delaunay: more than one input file ('" + path + "', '" + arg + "')");
  }
  if (path.empty())
    return fail(std::string("delaunay: no input file\n") + kUsage);
  if (vs_cgal && !pcl_gamma_bench::cgalAvailable())
    return fail("delaunay: --vs-cgal: this pcl_gamma_bench was built without CGAL "
                "(find_package(CGAL) failed when bench/ was configured); install CGAL "
                "(Debian: libcgal-dev) and reconfigure");
  if (threads == 0)
    threads = long(std::max(1u, std::thread::hardware_concurrency()));
  if (vs_cgal && threads > 1 && !pcl_gamma_bench::cgalParallelAvailable())
    return fail("delaunay: --vs-cgal with --threads: this pcl_gamma_bench was built without "
                "TBB, which CGAL's parallel build needs (Debian: libtbb-dev); reconfigure");
  if (warm_heap && !pcl_gamma_bench::keepHeapWarm())
    return fail("delaunay: --warm-heap: not supported with this C library (needs glibc)");
#ifndef NDEBUG
  std::fprintf(stderr,
               "pcl_gamma_bench: warning: built without NDEBUG (not a Release "
               "build); the timings are not representative\n");
#endif

  std::vector<double> xyz;
  std::string error;
  if (!pcl_gamma::readXyz(path, xyz, &error))
    return fail("delaunay: " + error);
  const std::size_t n = xyz.size() / 3;
  if (n == 0)
    return fail("delaunay: '" + path + "' has no points");

  // Built outside the loop: the conversion to CGAL's Point_3 is input
  // preparation, like reading the file is for ours.
  std::unique_ptr<pcl_gamma_bench::CgalPeer> peer;
  if (vs_cgal)
    peer.reset(new pcl_gamma_bench::CgalPeer(xyz, unsigned(threads)));

  // Memory first, each tool in its own forked child (see forkedRssGrowth).
  Runs ours, cgal;
  ours.rss_growth = forkedRssGrowth([&]() {
    pcl_gamma::Delaunay3D dt;
    dt.build(xyz.data(), n, unsigned(threads));
    return rssAnon();
  });
  if (peer)
    cgal.rss_growth = forkedRssGrowth([&]() {
      peer->build();
      return rssAnon();
    });

  // Runs alternate (ours, CGAL, ours, CGAL, ...) so that both see the same
  // machine state on average. Each timed region is the build alone; the
  // structure is destroyed after it, outside the timed region.
  std::size_t cgal_vertices = 0;
  for (long r = 0; r < repeat; ++r) {
    {
      pcl_gamma::Delaunay3D dt;
      const Clock::time_point t0 = Clock::now();
      const bool ok = dt.build(xyz.data(), n, unsigned(threads));
      const double s = secondsSince(t0);
      if (!ok)
        return fail("delaunay: build failed on '" + path + "': " + dt.status().message);
      ours.add(s, dt.numFiniteCells(), dt.memoryBytes());
    }
    if (peer) {
      peer->clear();
      const Clock::time_point t0 = Clock::now();
      peer->build();
      const double s = secondsSince(t0);
      cgal.add(s, peer->numFiniteCells(), peer->memoryBytes());
      cgal_vertices = peer->numVertices();
      peer->clear();
    }
  }

  const Summary s_ours = summarize(ours, n);
  printTool("pcl_gamma", n, ours.cells, s_ours);
  if (!ours.cells_stable)
    std::fprintf(stderr,
                 "pcl_gamma_bench: warning: pcl_gamma's cell count changed between "
                 "runs (the last is printed)\n");
  if (peer) {
    const Summary s_cgal = summarize(cgal, n);
    printTool("cgal", n, cgal.cells, s_cgal);
    const bool equal = ours.cells == cgal.cells;
    std::printf("{\"ratio_seconds\":%s,\"ratio_bytes_per_point\":%s,"
                "\"ratio_rss_bytes_per_point\":%s,\"cells_equal\":%s}\n",
                jsonNumber(s_ours.seconds / s_cgal.seconds).c_str(),
                jsonNumber(s_ours.bytes_per_point / s_cgal.bytes_per_point).c_str(),
                jsonNumber(s_ours.rss_bytes_per_point / s_cgal.rss_bytes_per_point).c_str(),
                equal ? "true" : "false");
    if (!equal)
      std::fprintf(stderr,
                   "pcl_gamma_bench: warning: finite cells differ: pcl_gamma %zu, CGAL %zu "
                   "(%zu CGAL vertices). In general position they must be equal; with "
                   "co-spherical points (a grid) the Delaunay tetrahedrization is not unique "
                   "and the two symbolic perturbations may pick different ones\n",
                   ours.cells,
                   cgal.cells,
                   cgal_vertices);
  }
  std::fflush(stdout);
  return 0;
}

} // namespace

int
main(int argc, char** argv)
{
  // The same heap as the program's (huge pages), for ours and the peers.
  pcl_gamma_samples::startWithHugePages(argv);
  if (argc < 2)
    return fail(std::string("no command\n") + kUsage);
  const std::string command = argv[1];
  try {
    if (command == "delaunay")
      return runDelaunay(argc, argv);
    if (command == "gen")
      return runGen(argc, argv);
    if (command == "reconstruct")
      return pcl_gamma_bench::runReconstruct(argc, argv);
    if (command == "distance")
      return pcl_gamma_bench::runDistance(argc, argv);
    if (command == "compare")
      return pcl_gamma_bench::runCompare(argc, argv);
    if (command == "scan")
      return pcl_gamma_bench::runScan(argc, argv);
    if (command == "planar")
      return pcl_gamma_bench::runPlanar(argc, argv);
    if (command == "afsr")
      return pcl_gamma_bench::runAfsr(argc, argv);
    if (command == "small")
      return pcl_gamma_bench::runSmall(argc, argv);
    if (command == "--help" || command == "-h" || command == "help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  catch (const std::exception& e) {
    return fail(std::string("error: ") + e.what());
  }
  return fail("unknown command '" + command + "'\n" + kUsage);
}
