# pcl_gamma_bench: timing and memory of Delaunay3D, optionally against CGAL,
# the fidelity bench (`compare`, against CGAL's advancing front) and the 2D
# bench (`planar`, against CGAL's Delaunay_triangulation_2 and PCL's ConcaveHull).
# See bench/README.md.

# CGAL is optional: without it the benchmark still builds and --vs-cgal says
# that it is unavailable. Only cgal_peer*.cpp include CGAL; they are a small static
# library so that CGAL's compile flags (-frounding-math) stay out of main.cpp.
find_package(CGAL QUIET)

add_library(pcl_gamma_bench_cgal_peer STATIC cgal_peer.cpp cgal_peer2d.cpp)
if(CGAL_FOUND)
  message(STATUS "pcl_gamma_bench: CGAL ${CGAL_VERSION} found, --vs-cgal and compare's afsr enabled")
  target_link_libraries(pcl_gamma_bench_cgal_peer PRIVATE CGAL::CGAL)
  target_compile_definitions(pcl_gamma_bench_cgal_peer PRIVATE PCL_GAMMA_BENCH_HAVE_CGAL=1)
  # CGAL's parallel Delaunay build needs TBB (Debian: libtbb-dev), also optional.
  find_package(TBB QUIET)
  if(TBB_FOUND)
    message(STATUS "pcl_gamma_bench: TBB found, delaunay --threads also runs CGAL's parallel build")
    target_link_libraries(pcl_gamma_bench_cgal_peer PRIVATE TBB::tbb TBB::tbbmalloc)
    target_compile_definitions(pcl_gamma_bench_cgal_peer PRIVATE PCL_GAMMA_BENCH_HAVE_TBB=1
      CGAL_LINKED_WITH_TBB=1)
  endif()
  # CGAL's headers are found under system include directories, so their own
  # warnings are not reported; our warnings apply to cgal_peer.cpp itself.
else()
  message(STATUS "pcl_gamma_bench: CGAL not found, --vs-cgal and compare's afsr disabled")
endif()
target_compile_options(pcl_gamma_bench_cgal_peer PRIVATE ${PCL_GAMMA_WARNINGS})

if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(STATUS "pcl_gamma_bench: CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}', not Release: "
    "its timings are not representative")
endif()

# `compare` judges meshes with the test suite's own Hamilton validator
# (test/hamilton_validator.cpp, which needs Boost.Multiprecision and the
# library's private headers), `planar` polygons with its polygon validator.
add_executable(pcl_gamma_bench main.cpp reconstruct.cpp distance.cpp mesh_distance.cpp
  compare.cpp sight_lines.cpp planar.cpp afsr.cpp small.cpp ${PROJECT_SOURCE_DIR}/test/hamilton_validator.cpp
  ${PROJECT_SOURCE_DIR}/test/polygon_validator.cpp)
target_include_directories(pcl_gamma_bench PRIVATE ${PROJECT_SOURCE_DIR}/test
  ${PROJECT_SOURCE_DIR}/samples
  ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pcl_gamma_bench PRIVATE pcl_gamma pcl_gamma_bench_cgal_peer Boost::headers)
target_compile_options(pcl_gamma_bench PRIVATE ${PCL_GAMMA_WARNINGS})
