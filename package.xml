<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pcl_gamma</name>
  <version>0.1.0</version>
  <description>
    Surface reconstruction for the Point Cloud Library by Veltkamp's
    gamma-neighborhood graph constriction: a closed genus-0 triangle mesh
    (2D: a simple polygon) through every input point, built on an exact 3D
    Delaunay tetrahedrization.
  </description>

  <maintainer email="dev@pcl-gamma.invalid">pcl_gamma developers</maintainer>

  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>libpcl-all-dev</depend>
  <depend>eigen</depend>
  <depend>boost</depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
