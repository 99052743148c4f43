# A project outside the source tree, as a user would write it: it finds the
# installed package and links the exported target.
cmake_minimum_required(VERSION 3.16)
# CXX only, as most projects are: the package config enables C itself where
# Debian's VTK (pulled in by PCL) needs it for MPI.
project(pcl_gamma_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_gamma REQUIRED)
add_executable(downstream_example main.cpp)
target_link_libraries(downstream_example PRIVATE pcl_gamma::pcl_gamma)
