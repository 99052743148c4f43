cmake_minimum_required(VERSION 3.16)
# C is enabled only because Debian's VTK config (pulled in by PCL io) looks for MPI C.
project(pcl_gamma VERSION 0.1.0 LANGUAGES C CXX)

# Veltkamp's gamma-neighborhood graph constriction for PCL. See README.md.

option(PCL_GAMMA_BUILD_TESTS "Build the test suite" ON)
option(PCL_GAMMA_BUILD_SAMPLES "Build the command-line programs in samples/" ON)
option(PCL_GAMMA_BUILD_BENCH "Build the benchmark program in bench/" ON)
option(PCL_GAMMA_WERROR "Treat compiler warnings as errors" OFF)
option(PCL_GAMMA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCL_GAMMA_FUZZ "Build the libFuzzer targets in test/fuzz (clang; implies the sanitizers)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# The core needs only Boost (header-only Multiprecision, the exact fallback);
# the PCL layer (pcl::GammaConstriction) needs PCL's common and surface
# modules, the samples also io.
find_package(Boost 1.71 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.13 REQUIRED COMPONENTS common io surface)
find_package(Threads REQUIRED) # src/parallel.h

set(PCL_GAMMA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(PCL_GAMMA_WERROR)
  list(APPEND PCL_GAMMA_WARNINGS -Werror)
endif()
if(PCL_GAMMA_SANITIZE OR PCL_GAMMA_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PCL_GAMMA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PCL_GAMMA_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_library(pcl_gamma SHARED
  src/predicates.cpp
  src/face_sphere.cpp
  src/lens_predicate.cpp
  src/spatial_sort.cpp
  src/delaunay3d.cpp
  src/delaunay3d_conflict.cpp
  src/delaunay3d_order.cpp
  src/delaunay3d_queries.cpp
  src/delaunay2d.cpp
  src/delaunay2d_queries.cpp
  src/gamma_indicator.cpp
  src/selection_rule.cpp
  src/directed_edges.cpp
  src/hull_check.cpp
  src/constriction.cpp
  src/cell_labels.cpp
  src/inflation.cpp
  src/surface_flips.cpp
  src/sight_lines.cpp
  src/simplex_meet.cpp
  src/uniform_grid.cpp
  src/surface.cpp
  src/gamma_graph.cpp
  src/surface_checks.cpp
  src/augmentation.cpp
  src/constraint_faces.cpp
  src/constraint_insertion.cpp
  src/constraint_insertion2d.cpp
  src/constriction2d.cpp
  src/reconstruction2d.cpp
  src/reconstruction.cpp
  src/gamma_constriction.cpp
  src/xyz_io.cpp
)
add_library(pcl_gamma::pcl_gamma ALIAS pcl_gamma)
target_include_directories(pcl_gamma PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pcl_gamma PRIVATE Boost::headers Threads::Threads PUBLIC ${PCL_LIBRARIES})
target_include_directories(pcl_gamma SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_options(pcl_gamma PRIVATE ${PCL_GAMMA_WARNINGS})
# The filters' error bounds assume every operation is rounded on its own: a
# fused multiply-add would break them (Shewchuk 1997, section 2). The filters
# are inlined into the Delaunay code, so this holds for the whole library.
target_compile_options(pcl_gamma PRIVATE -ffp-contract=off)
set_target_properties(pcl_gamma PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET default)

if(PCL_GAMMA_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(PCL_GAMMA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PCL_GAMMA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(PCL_GAMMA_FUZZ)
  add_subdirectory(test/fuzz)
endif()

# Installation and the CMake package: find_package(pcl_gamma) then link
# pcl_gamma::pcl_gamma.
include(CMakePackageConfigHelpers)
install(TARGETS pcl_gamma EXPORT pcl_gammaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/pcl_gamma DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT pcl_gammaTargets NAMESPACE pcl_gamma::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_gamma)
configure_package_config_file(cmake/pcl_gammaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_gammaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_gamma)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcl_gammaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcl_gammaConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_gammaConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_gamma)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_gamma)
