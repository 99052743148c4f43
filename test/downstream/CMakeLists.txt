# A project outside the source tree, as a user would write it: it finds the
# installed package and links the exported target.
cmake_minimum_required(VERSION 3.16)
# C too: Debian's VTK config, pulled in by PCL, looks for MPI C.
project(pcl_gamma_downstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_gamma REQUIRED)
add_executable(downstream_example main.cpp)
target_link_libraries(downstream_example PRIVATE pcl_gamma::pcl_gamma)
