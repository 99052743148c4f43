// Uses the installed pcl_gamma as a PCL user would: pcl::GammaConstriction
// through a pcl::MeshConstruction pointer on a small non-convex cloud, then
// writes the mesh. Exit 0 only when the result is complete and has 2N - 4
// triangles.
#include <pcl_gamma/gamma_constriction.h>

#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>

int
main(int argc, char** argv)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  // A bumpy sphere on a spiral of 500 points (deterministic).
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, s = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i, r = 1.0 + 0.15 * std::sin(3.0 * phi) * s;
    cloud->push_back(
        pcl::PointXYZ(float(r * s * std::cos(phi)), float(r * s * std::sin(phi)), float(r * z)));
  }
  pcl::MeshConstruction<pcl::PointXYZ>::Ptr method(new pcl::GammaConstriction<pcl::PointXYZ>);
  method->setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  method->reconstruct(mesh);
  const char* out = argc > 1 ? argv[1] : "downstream_mesh.ply";
  if (pcl::io::savePLYFile(out, mesh) != 0) {
    std::fprintf(stderr, "downstream: cannot write %s\n", out);
    return 1;
  }
  const auto& status = static_cast<pcl::GammaConstriction<pcl::PointXYZ>&>(*method).getStatus();
  std::printf("downstream: %zu triangles, %s, wrote %s\n",
              mesh.polygons.size(),
              status.complete() ? "complete" : status.message.c_str(),
              out);
  return status.complete() && mesh.polygons.size() == 2 * n - 4 ? 0 : 1;
}
