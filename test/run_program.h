/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Running pcl_gamma_reconstruct (PCL_GAMMA_PROGRAM) as a user does, for the
// tests of the program and of its files.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace pcl_gamma_test
{

/** A file name of this test process alone (CTest runs tests in parallel). */
inline std::string
tmpPath(const std::string& name)
{
  return std::string(::testing::TempDir()) + "pcl_gamma_program_" + std::to_string(getpid()) + "_" +
         name;
}

inline std::string
readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/** Runs the program with \a args; returns its exit status, stderr in \a err. */
inline int
runProgram(const std::string& args, std::string* err = nullptr)
{
  const std::string errfile = tmpPath("stderr.txt");
  const std::string cmd =
      std::string(PCL_GAMMA_PROGRAM) + " " + args + " > /dev/null 2> " + errfile;
  const int rc = std::system(cmd.c_str());
  if (err)
    *err = readAll(errfile);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

} // namespace pcl_gamma_test
