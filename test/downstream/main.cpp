// Uses the installed pcl_gamma: tetrahedrizes the 8 corners of a cube (all
// co-spherical, so the symbolic perturbation decides) and checks the result.
#include <pcl_gamma/delaunay3d.h>

#include <cstdio>
#include <vector>

int
main()
{
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i)
    xyz.insert(xyz.end(), {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  pcl_gamma::Delaunay3D dt;
  std::string why;
  if (!dt.build(xyz) || !dt.validate(&why)) {
    std::fprintf(stderr, "downstream: failed: %s %s\n", dt.status().message.c_str(), why.c_str());
    return 1;
  }
  std::printf(
      "downstream: %zu tetrahedra, %zu hull faces\n", dt.numFiniteCells(), dt.numHullFaces());
  return dt.numHullFaces() == 12 ? 0 : 1;
}
