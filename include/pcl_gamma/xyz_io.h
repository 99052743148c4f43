/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace pcl_gamma
{

/**
 * \brief Read a plain-text point file: one point per line, the first three
 * numbers of a line are x y z (further columns, e.g. normals, are ignored);
 * blank lines and lines starting with '#' are skipped.
 *
 * Numbers are read as strtod reads them, so "nan" and "inf" are read as such (the
 * caller decides what to do with them). Returns false and sets \a error on a
 * missing file or a malformed line; \a xyz then is empty.
 */
bool
readXyz(const std::string& path, std::vector<double>& xyz, std::string* error = nullptr);

/** \brief The same from a stream; \a name stands for the file in messages. */
bool
readXyz(std::istream& in,
        const std::string& name,
        std::vector<double>& xyz,
        std::string* error = nullptr);

/** \brief The same from the \a size bytes at \a text (a file read whole). */
bool
parseXyz(const char* text,
         std::size_t size,
         const std::string& name,
         std::vector<double>& xyz,
         std::string* error = nullptr);

/**
 * \brief Read a plain-text file of faces (ReconstructionOptions::
 * constraint_faces): one face per line, as 0-based point indices separated
 * by blanks; '#' starts a comment, blank lines are skipped. Returns false
 * and sets \a error (naming the line) on a missing file or a token that is
 * not a 0-based index. \a lines, when given, gets each face's line number
 * (from 1), for messages.
 */
bool
readFaces(const std::string& path,
          std::vector<std::vector<std::uint32_t>>& faces,
          std::string* error = nullptr,
          std::vector<std::size_t>* lines = nullptr);

/** \brief Write points as "x y z" lines with 17 significant digits, so that
 * reading the file back gives the same doubles. */
bool
writeXyz(const std::string& path, const std::vector<double>& xyz, std::string* error = nullptr);

} // namespace pcl_gamma
